// Tests of solvers/src/detail/linear_substitution.h against hand-expanded compositions, known algebraic
// numbers (√2 and its images) and simplest fractions found by hand (Stern–Brocot).
#include "detail/linear_substitution.h"

#include <gtest/gtest.h>

#include <cmath>

#include "polynomial/expression.h"
#include "polynomial/real_roots.h"

namespace dob {
namespace {

Polynomial P(std::vector<Rational> ascending) { return Polynomial(std::move(ascending)); }

MultiPolynomial Expr(const std::string& text) {
  StatusOr<MultiPolynomial> p = ParseExpression(text, {"s", "g", "q"});
  EXPECT_TRUE(p.ok()) << p.status().message();
  return p.ok() ? *p : MultiPolynomial(3);
}

// √2 as the root of x² − 2 in (1, 2).
AlgebraicNumber Sqrt2() { return AlgebraicNumber(P({-2, 0, 1}), 1, 2); }

TEST(ComposeLinearTest, ExpandsByHand) {
  // (3 + 2x)² + 1 = 4x² + 12x + 10.
  EXPECT_EQ(ComposeLinear(P({1, 0, 1}), 3, 2), P({10, 12, 4}));
  // A constant stays; the zero polynomial stays zero.
  EXPECT_EQ(ComposeLinear(P({7}), 3, 2), P({7}));
  EXPECT_TRUE(ComposeLinear(Polynomial(), 3, 2).is_zero());
  // p(−x) flips the odd coefficients: x³ − x + 5 → −x³ + x + 5.
  EXPECT_EQ(ComposeLinear(P({5, -1, 0, 1}), 0, -1), P({5, 1, 0, -1}));
}

TEST(SubstituteLinearTest, ReplacesOneVariableOnly) {
  // g·q + g² with g ← 1 − g: (1 − g)q + (1 − g)² = q − g·q + 1 − 2g + g².
  EXPECT_EQ(SubstituteLinear(Expr("g*q + g^2"), 1, 1, -1), Expr("q - g*q + 1 - 2*g + g^2"));
  // A polynomial without the variable is unchanged.
  EXPECT_EQ(SubstituteLinear(Expr("3*q^2 + 1/2"), 1, 5, 2), Expr("3*q^2 + 1/2"));
  // g ← 2 + g in g³: 8 + 12g + 6g² + g³.
  EXPECT_EQ(SubstituteLinear(Expr("g^3"), 1, 2, 1), Expr("8 + 12*g + 6*g^2 + g^3"));
}

TEST(LinearImageTest, ShiftsAndNegatesAlgebraicNumbers) {
  // 3 + √2 is a root of (x − 3)² − 2 = x² − 6x + 7.
  AlgebraicNumber shifted = LinearImage(Sqrt2(), 3, 1);
  EXPECT_EQ(shifted.defining_polynomial(), P({7, -6, 1}));
  EXPECT_NEAR(shifted.ToDouble(), 3 + std::sqrt(2.0), 1e-15);
  // −√2: the same defining polynomial x² − 2, isolated in (−2, −1).
  AlgebraicNumber negated = LinearImage(Sqrt2(), 0, -1);
  EXPECT_EQ(negated.defining_polynomial(), P({-2, 0, 1}));
  EXPECT_LT(negated.upper(), 0);
  EXPECT_NEAR(negated.ToDouble(), -std::sqrt(2.0), 1e-15);
  // 5 − √2 is a root of (5 − x)² − 2 = x² − 10x + 23, between 3 and 4.
  AlgebraicNumber reflected = LinearImage(Sqrt2(), 5, -1);
  EXPECT_EQ(reflected.defining_polynomial(), P({23, -10, 1}));
  EXPECT_EQ(Compare(reflected, AlgebraicNumber(Rational(3))), 1);
  EXPECT_EQ(Compare(reflected, AlgebraicNumber(Rational(4))), -1);
  // A non-unit scale: 1/2 + √2/3 solves (3(x − 1/2))² = 2, i.e. 9x² − 9x + 1/4 → 36x² − 36x + 1.
  AlgebraicNumber scaled = LinearImage(Sqrt2(), MakeRational(1, 2), MakeRational(1, 3));
  EXPECT_EQ(scaled.defining_polynomial(), P({1, -36, 36}));
  EXPECT_NEAR(scaled.ToDouble(), 0.5 + std::sqrt(2.0) / 3, 1e-15);
  // Rationals stay rational.
  AlgebraicNumber r = LinearImage(AlgebraicNumber(MakeRational(1, 4)), 2, -1);
  ASSERT_TRUE(r.is_rational());
  EXPECT_EQ(r.lower(), MakeRational(7, 4));
}

Rational Simplest(std::optional<Rational> lo, std::optional<Rational> hi) {
  return SimplestRationalBetween(lo ? &*lo : nullptr, hi ? &*hi : nullptr);
}

TEST(SimplestRationalBetweenTest, SmallestDenominatorThenSmallestValue) {
  EXPECT_EQ(Simplest(0, 1), MakeRational(1, 2));
  EXPECT_EQ(Simplest(1, MakeRational(3, 2)), MakeRational(4, 3));
  EXPECT_EQ(Simplest(3, 4), MakeRational(7, 2));
  EXPECT_EQ(Simplest(MakeRational(23, 10), MakeRational(24, 10)), MakeRational(7, 3));
  EXPECT_EQ(Simplest(MakeRational(-1, 3), MakeRational(1, 2)), 0);
  EXPECT_EQ(Simplest(MakeRational(1, 2), 7), 1);
  EXPECT_EQ(Simplest(MakeRational(5, 2), std::nullopt), 3);
  EXPECT_EQ(Simplest(std::nullopt, 0), -1);
  EXPECT_EQ(Simplest(std::nullopt, MakeRational(-5, 2)), -3);
  EXPECT_EQ(Simplest(std::nullopt, std::nullopt), 0);
  EXPECT_EQ(Simplest(MakeRational(-24, 10), MakeRational(-23, 10)), MakeRational(-7, 3));
  // Between 1/3 and 1/2 (exclusive) the simplest is 2/5.
  EXPECT_EQ(Simplest(MakeRational(1, 3), MakeRational(1, 2)), MakeRational(2, 5));
}

}  // namespace
}  // namespace dob
