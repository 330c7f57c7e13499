// Tests of polynomial/bivariate.h: interpolation in κ, the content, and the elimination of κ
// (resultant and first subresultant of p and ∂p/∂κ) against the closed forms of the quadratic
// and the depressed cubic; every function under a deadline.
#include "polynomial/bivariate.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "tests/deadline_bounds.h"

namespace dob {
namespace {

// a and b equal up to a non-zero rational factor (the elimination scales p to integers).
bool Proportional(const Polynomial& a, const Polynomial& b) {
  if (a.is_zero() || b.is_zero()) return a.is_zero() && b.is_zero();
  return a * b.leading() == b * a.leading();
}

const Polynomial kG = Polynomial::X();

// a κ² + b κ + c: Res(p, ∂p/∂κ) = −a(b² − 4ac) (the 3×3 Sylvester determinant by hand), and the
// first subresultant is ∂p/∂κ = 2aκ + b itself, so its root −b/(2a) is the double root.
TEST(EliminateYTest, QuadraticClosedForms) {
  const Polynomial a = kG + Polynomial::Constant(1), b = kG * kG - Polynomial::Constant(3),
                   c = kG * Rational(2) - Polynomial::Constant(Rational(1, 2));
  StatusOr<EliminationOfY> e = EliminateY(BivariatePolynomial({c, b, a}));
  ASSERT_TRUE(e.ok()) << e.status().message();
  EXPECT_TRUE(Proportional(e->resultant, a * (b * b - a * c * Rational(4)))) << e->resultant;
  EXPECT_TRUE(Proportional(e->s1, a)) << e->s1;
  EXPECT_TRUE(Proportional(e->s0, b)) << e->s0;
  EXPECT_EQ(e->s0 * (a * Rational(2)), e->s1 * b);  // one factor for both: κ* = −s0/s1 = −b/(2a)
}

// κ³ + pκ + q: the discriminant is −4p³ − 27q² (and the leading coefficient is 1), and the
// remainder of p by ∂p/∂κ = 3κ² + p is (2p/3)κ + q: the double root is −3q/(2p).
TEST(EliminateYTest, DepressedCubicClosedForms) {
  const Polynomial p = kG - Polynomial::Constant(2), q = kG * kG + Polynomial::Constant(1);
  StatusOr<EliminationOfY> e = EliminateY(BivariatePolynomial({q, p, Polynomial(), Polynomial::Constant(1)}));
  ASSERT_TRUE(e.ok()) << e.status().message();
  EXPECT_TRUE(Proportional(e->resultant, p * p * p * Rational(4) + q * q * Rational(27))) << e->resultant;
  EXPECT_EQ(e->s0 * (p * Rational(2)), e->s1 * (q * Rational(3)));
  EXPECT_TRUE(Proportional(e->s1, p)) << e->s1;
}

// A square (κ − g)²: the resultant vanishes identically (a repeated factor for every g); the
// square-free part is κ − g up to a factor.
TEST(EliminateYTest, RepeatedFactor) {
  const BivariatePolynomial square({kG * kG, kG * Rational(-2), Polynomial::Constant(1)});
  StatusOr<EliminationOfY> e = EliminateY(square);
  ASSERT_TRUE(e.ok());
  EXPECT_TRUE(e->resultant.is_zero());
  StatusOr<BivariatePolynomial> part = SquareFreePartInY(square);
  ASSERT_TRUE(part.ok());
  ASSERT_EQ(part->degree_in_y(), 1);
  EXPECT_EQ(part->coefficients()[0] * part->coefficients()[1].leading(), -kG * part->coefficients()[1]);
  EXPECT_EQ(EliminateY(BivariatePolynomial({kG, kG})).status().code(), StatusCode::kInternal);  // κ-degree 1
}

// Interpolation through κ = 0, 1, 2 recovers g·κ² + κ + 1; the content of (g + 1)·(κ + g) is g + 1.
TEST(BivariateTest, InterpolationAndContent) {
  const BivariatePolynomial p({Polynomial::Constant(1), Polynomial::Constant(1), kG});
  std::vector<Polynomial> values;
  for (int k = 0; k < 3; ++k) values.push_back(p.AtY(Rational(k)));
  StatusOr<BivariatePolynomial> back = BivariatePolynomial::InterpolateInY(values);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, p);
  const Polynomial f = kG + Polynomial::Constant(1);
  StatusOr<ContentAndPrimitivePart> split = ContentAndPrimitivePartInY(BivariatePolynomial({f * kG, f}));
  ASSERT_TRUE(split.ok());
  EXPECT_EQ(split->content, f);
  EXPECT_EQ(split->primitive, BivariatePolynomial({kG, Polynomial::Constant(1)}));
}

// A dense κ-degree-12 polynomial with degree 20 in g and 100-bit coefficients takes seconds to
// eliminate (thousands of 23×23 determinants): a 50 ms deadline, or a client that leaves after
// 50 ms, stops it within the slack.
BivariatePolynomial Dense() {
  gmp_randclass random(gmp_randinit_default);
  random.seed(7);
  std::vector<Polynomial> c;
  for (int k = 0; k <= 12; ++k) {
    std::vector<Rational> a;
    for (int i = 0; i <= 20; ++i) a.emplace_back(Integer(random.get_z_bits(100)) - (Integer(1) << 99));
    c.emplace_back(std::move(a));
  }
  return BivariatePolynomial(std::move(c));
}

TEST(EliminateYTest, StopsAtTheDeadline) {
  const BivariatePolynomial p = Dense();
  auto start = std::chrono::steady_clock::now();
  StatusOr<EliminationOfY> e = EliminateY(p, Deadline::In(std::chrono::milliseconds(50)));
  EXPECT_EQ(e.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_LT(testing::MillisecondsSince(start), 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));

  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  std::thread client([cancelled] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancelled->store(true);
  });
  start = std::chrono::steady_clock::now();
  e = EliminateY(p, Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled));
  const double ms = testing::MillisecondsSince(start);
  client.join();
  EXPECT_EQ(e.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(e.status().message().find("client went away"), std::string::npos) << e.status().message();
  EXPECT_LT(ms, 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

// A deadline already passed stops every function at its first look.
TEST(BivariateTest, PassedDeadline) {
  const Deadline passed = Deadline::In(std::chrono::milliseconds(0));
  const BivariatePolynomial p({Polynomial::Constant(1), kG, Polynomial::Constant(1)});
  EXPECT_EQ(EliminateY(p, passed).status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_EQ(SquareFreePartInY(p, passed).status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_EQ(ContentAndPrimitivePartInY(p, passed).status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_EQ(BivariatePolynomial::InterpolateInY({kG, kG, kG}, passed).status().code(), StatusCode::kDeadlineExceeded);
}

// (x + y)(x − y) = x² − y², and the sum and difference, coefficient by coefficient (by hand).
TEST(BivariateRingTest, ProductSumDifference) {
  const BivariatePolynomial x = BivariatePolynomial::InX(Polynomial::X());
  const BivariatePolynomial y = BivariatePolynomial::InY(Polynomial::X());
  const BivariatePolynomial product = (x + y) * (x - y);
  ASSERT_EQ(product.degree_in_y(), 2);
  EXPECT_EQ(product.coefficients()[0], Polynomial({0, 0, 1}));  // x²
  EXPECT_TRUE(product.coefficients()[1].is_zero());
  EXPECT_EQ(product.coefficients()[2], Polynomial::Constant(-1));  // −y²
  EXPECT_TRUE((x - x).is_zero());                                   // trailing zeros trimmed
  EXPECT_TRUE((x * BivariatePolynomial()).is_zero());
  EXPECT_EQ(product.AtX(3).Evaluate(2), Rational(9 - 4));
}

}  // namespace
}  // namespace dob
