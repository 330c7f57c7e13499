// Arithmetic identities and Euclidean algorithms of polynomial/polynomial.h.
#include "polynomial/polynomial.h"

#include <gtest/gtest.h>

namespace dob {
namespace {

Polynomial P(std::vector<Rational> ascending) { return Polynomial(std::move(ascending)); }

TEST(PolynomialTest, NoLeadingZeros) {
  EXPECT_EQ(P({1, 2, 0, 0}).degree(), 1);
  EXPECT_TRUE(P({0, 0}).is_zero());
  EXPECT_EQ(P({0, 0}).degree(), -1);
  EXPECT_EQ(P({1, 1}) - P({0, 1}), P({1}));
  EXPECT_EQ((P({1, 1}) - P({1, 1})).degree(), -1);
}

TEST(PolynomialTest, ArithmeticIdentities) {
  Polynomial a = P({-1, 1}), b = P({1, 1});  // x - 1, x + 1
  EXPECT_EQ(a * b, P({-1, 0, 1}));
  Polynomial c = P({Rational(1, 5), -3, Rational(7, 2)});
  EXPECT_EQ((a + b) * c, a * c + b * c);
  EXPECT_EQ(Power(b, 3), P({1, 3, 3, 1}));
  EXPECT_EQ(c.Evaluate(2), Rational(1, 5) - 6 + 14);
  EXPECT_EQ(P({5, 3, 4}).Derivative(), P({3, 8}));
  EXPECT_EQ(P({2, -31, 9}).ToString("g"), "9*g^2 - 31*g + 2");
}

TEST(PolynomialTest, DivisionAndGcd) {
  Polynomial f = P({-1, 0, 0, 1});  // x^3 - 1
  Polynomial g = P({-1, 1});        // x - 1
  PolynomialDivision d = DivideWithRemainder(f, g);
  EXPECT_EQ(d.quotient, P({1, 1, 1}));
  EXPECT_TRUE(d.remainder.is_zero());
  PolynomialDivision e = DivideWithRemainder(P({1, 0, 1}), g);  // x^2+1 = (x+1)(x-1) + 2
  EXPECT_EQ(e.quotient, P({1, 1}));
  EXPECT_EQ(e.remainder, P({2}));
  // gcd((x-1)(x+2), (x-1)(x+3)) = x - 1, monic
  EXPECT_EQ(Gcd(P({-1, 1}) * P({2, 1}) * Rational(3), P({-1, 1}) * P({3, 1})), P({-1, 1}));
  EXPECT_EQ(Gcd(P({2, 1}), P({3, 1})), P({1}));
}

// Gcd settles coprime pairs with a certificate modulo 2^61 − 1 and computes the rest; both
// against Euclid over Q written out here, on random products with and without shared factors,
// and on a leading coefficient the prime divides (no certificate possible: the full path).
TEST(PolynomialTest, GcdAgreesWithEuclidOverQ) {
  const auto euclid = [](Polynomial x, Polynomial y) {
    while (!y.is_zero()) {
      Polynomial r = DivideWithRemainder(x, y).remainder;
      x = std::move(y);
      y = std::move(r);
    }
    return x * Rational(1 / x.leading());
  };
  unsigned state = 12345;
  const auto next = [&state](int bound) {
    state = state * 1103515245u + 12345u;
    return static_cast<int>((state >> 8) % static_cast<unsigned>(2 * bound + 1)) - bound;
  };
  const auto factor = [&] { return P({Rational(next(9)), Rational(next(3) == 0 ? 1 : next(3))}); };
  int shared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Polynomial common = trial % 3 == 0 ? factor() : P({1});
    Polynomial a = common, b = common;
    for (int i = 0; i < 1 + trial % 4; ++i) a *= factor();
    for (int i = 0; i < 1 + trial % 3; ++i) b *= factor();
    if (a.degree() < 1 || b.degree() < 1) continue;
    const Polynomial expected = euclid(a, b);
    EXPECT_EQ(Gcd(a, b), expected) << a.ToString() << " | " << b.ToString();
    shared += expected.degree() >= 1 ? 1 : 0;
  }
  EXPECT_GT(shared, 100);
  const Rational p61 = Rational(Integer("2305843009213693951"));
  EXPECT_EQ(Gcd(P({1, p61}), P({5, 1})), P({1}));
  EXPECT_EQ(Gcd(P({1, p61}) * P({5, 1}), P({5, 1}) * P({2, 3})), P({5, 1}));
}

TEST(PolynomialTest, SquareFreeAndPrimitive) {
  Polynomial p = P({-1, 1}) * P({-1, 1}) * P({2, 1});  // (x-1)^2 (x+2)
  EXPECT_EQ(SquareFreePart(p), P({-1, 1}) * P({2, 1}));
  // 4(2x^2 - 31x + 9)/3 → 2x^2 - 31x + 9 (ascending 9, -31, 2)
  std::vector<Integer> c = PrimitiveIntegerCoefficients(P({12, Rational(-124, 3), Rational(8, 3)}));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], 9);
  EXPECT_EQ(c[1], -31);
  EXPECT_EQ(c[2], 2);
  EXPECT_EQ(PrimitivePart(P({1, -2})), P({-1, 2}));  // positive leading coefficient
}

}  // namespace
}  // namespace dob
