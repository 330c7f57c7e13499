// Sparse multivariate arithmetic of polynomial/multi_polynomial.h.
#include "polynomial/multi_polynomial.h"

#include <gtest/gtest.h>

namespace dob {
namespace {

TEST(MultiPolynomialTest, ProductAndCoefficients) {
  // (s + g)(s + 2q) = s^2 + (g + 2q)s + 2gq in variables (s, g, q)
  MultiPolynomial s = MultiPolynomial::Variable(3, 0), g = MultiPolynomial::Variable(3, 1), q = MultiPolynomial::Variable(3, 2);
  MultiPolynomial p = (s + g) * (s + q * Rational(2));
  std::vector<MultiPolynomial> c = p.CoefficientsIn(0);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[2], MultiPolynomial::Constant(3, 1));
  EXPECT_EQ(c[1], g + q * Rational(2));
  EXPECT_EQ(c[0], g * q * Rational(2));
  EXPECT_EQ(p.DegreeIn(0), 2);
  EXPECT_EQ(p.DegreeIn(2), 1);
  EXPECT_EQ(c[1].ToString({"s", "g0", "q"}), "g0 + 2*q");
  EXPECT_TRUE((p - p).is_zero());
}

// A constant factor on either side scales the other polynomial; 1 leaves it as it is. Checked
// term by term, and against the general product ((c + s)·p − s·p: neither factor constant).
TEST(MultiPolynomialTest, ProductWithAConstant) {
  MultiPolynomial s = MultiPolynomial::Variable(3, 0), g = MultiPolynomial::Variable(3, 1), q = MultiPolynomial::Variable(3, 2);
  const MultiPolynomial p = s * s * g + q * Rational(-3) + g * Rational(1, 2) + MultiPolynomial::Constant(3, 7);
  for (const Rational& c : {Rational(1), Rational(-5, 3), Rational(2)}) {
    const MultiPolynomial k = MultiPolynomial::Constant(3, c);
    MultiPolynomial expected(3);
    for (const auto& [e, a] : p.terms()) expected.AddTerm(e, a * c);
    EXPECT_EQ(k * p, expected) << c;
    EXPECT_EQ(p * k, expected) << c;
    EXPECT_EQ(k * p, (k + s) * p - s * p) << c;
  }
  EXPECT_EQ(MultiPolynomial::Constant(3, 4) * MultiPolynomial::Constant(3, Rational(1, 8)), MultiPolynomial::Constant(3, Rational(1, 2)));
  EXPECT_TRUE((MultiPolynomial::Constant(3, 2) * MultiPolynomial(3)).is_zero());
}

// Coefficients in each variable, from an rvalue (the terms move over) and from a const
// polynomial: the leading variable and the others (whose keys arrive out of order).
TEST(MultiPolynomialTest, CoefficientsOfAnRvalue) {
  MultiPolynomial s = MultiPolynomial::Variable(3, 0), g = MultiPolynomial::Variable(3, 1), q = MultiPolynomial::Variable(3, 2);
  const MultiPolynomial p = (s * s + g * q * Rational(-2, 3) + s * g * g + q + MultiPolynomial::Constant(3, 5)) * (s + q + g);
  for (int v = 0; v < 3; ++v) {
    // Independently: each term c·x^e goes to coefficient e[v], with e[v] set to 0.
    std::vector<MultiPolynomial> expected(static_cast<std::size_t>(p.DegreeIn(v) + 1), MultiPolynomial(3));
    for (const auto& [e, c] : p.terms()) {
      MultiPolynomial::Exponents rest = e;
      rest[static_cast<std::size_t>(v)] = 0;
      expected[static_cast<std::size_t>(e[static_cast<std::size_t>(v)])].AddTerm(rest, c);
    }
    MultiPolynomial copy = p;
    const std::vector<MultiPolynomial> moved = std::move(copy).CoefficientsIn(v);
    EXPECT_EQ(moved, expected) << v;
    EXPECT_EQ(p.CoefficientsIn(v), expected) << v;
  }
  EXPECT_TRUE(MultiPolynomial(3).CoefficientsIn(0).empty());
}

TEST(MultiPolynomialTest, CollectAndSubstitute) {
  MultiPolynomial s = MultiPolynomial::Variable(2, 0), g = MultiPolynomial::Variable(2, 1);
  MultiPolynomial p = s * s * g + s * Rational(3) + g;  // g·(s^2 + 1) + 3s
  auto groups = p.CollectIn(0);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups.at({0, 1}), Polynomial({1, 0, 1}));
  EXPECT_EQ(groups.at({0, 0}), Polynomial({0, 3}));
  Rational two = 2;
  MultiPolynomial at = p.Substitute({nullptr, &two});  // 2s^2 + 3s + 2
  EXPECT_EQ(at.ToUnivariate(0), Polynomial({2, 3, 2}));
}

}  // namespace
}  // namespace dob
