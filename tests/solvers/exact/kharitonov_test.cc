// The Kharitonov sign pattern of eq. 3.15 and the interval hull bounds.
#include "solvers/exact/kharitonov.h"

#include <gtest/gtest.h>

namespace dob {
namespace {

// eq. 3.15, ascending powers, q0..q7 (period 4):
//   p-- = q0⁻ q1⁻ q2⁺ q3⁺ q4⁻ q5⁻ q6⁺ q7⁺
//   p-+ = q0⁻ q1⁺ q2⁺ q3⁻ q4⁻ q5⁺ q6⁺ q7⁻
//   p+- = q0⁺ q1⁻ q2⁻ q3⁺ q4⁺ q5⁻ q6⁻ q7⁺
//   p++ = q0⁺ q1⁺ q2⁻ q3⁻ q4⁺ q5⁺ q6⁻ q7⁻
TEST(KharitonovTest, SignPatternOfEq315) {
  const char* rows[4] = {"--++--++", "-++--++-", "+--++--+", "++--++--"};
  for (int l = 0; l < 4; ++l) {
    for (int k = 0; k < 8; ++k) {
      EXPECT_EQ(TakesUpperBound(kKharitonovLabels[static_cast<std::size_t>(l)], k), rows[l][k] == '+') << l << " " << k;
    }
  }
  EXPECT_STREQ(KharitonovLabelName(KharitonovLabel::kMinusPlus), "-+");
}

TEST(KharitonovTest, PolynomialsFromBounds) {
  std::vector<Rational> lo = {1, 2, 3, 4, 5}, hi = {10, 20, 30, 40, 50};
  EXPECT_EQ(KharitonovPolynomial(lo, hi, KharitonovLabel::kMinusMinus), (std::vector<Rational>{1, 2, 30, 40, 5}));
  EXPECT_EQ(KharitonovPolynomial(lo, hi, KharitonovLabel::kPlusPlus), (std::vector<Rational>{10, 20, 3, 4, 50}));
}

TEST(KharitonovTest, HullBoundsFollowMultiplierSign) {
  // a_0 = 5 + (g0 − 2)·q, q ∈ [1, 3]: for g0 > 2 lo = 5 + (g0−2)·1, for g0 < 2 lo = 5 + (g0−2)·3.
  std::vector<AffineCoefficient> form(1);
  form[0].constant = Polynomial({5});
  form[0].terms.push_back({0, Polynomial({-2, 1})});
  std::vector<UncertainParameter> q = {{"q", "", 1, 3}};
  CoefficientBoundsInG0 above = IntervalHullBounds(form, q, 4);
  EXPECT_EQ(above.lo[0], Polynomial({3, 1}));
  EXPECT_EQ(above.hi[0], Polynomial({-1, 3}));
  CoefficientBoundsInG0 below = IntervalHullBounds(form, q, 1);
  EXPECT_EQ(below.lo[0], Polynomial({-1, 3}));
  CoefficientBounds at = IntervalHullAt(form, q, 1);
  EXPECT_EQ(at.lo[0], 2);  // 5 + (−1)·3
  EXPECT_EQ(at.hi[0], 4);  // 5 + (−1)·1
  // Multipliers with no negative coefficient (2·g0², told positive without evaluation) and a
  // negative one (−g0): a_1 = 7 + 2g0²·q − g0·r, q ∈ [1, 3], r ∈ [2, 5], any g0 > 0.
  std::vector<AffineCoefficient> two(1);
  two[0].constant = Polynomial({7});
  two[0].terms.push_back({0, Polynomial({0, 0, 2})});
  two[0].terms.push_back({1, Polynomial({0, -1})});
  const std::vector<UncertainParameter> qr = {{"q", "", 1, 3}, {"r", "", 2, 5}};
  for (const Rational& g : {Rational(1, 7), Rational(3)}) {
    CoefficientBoundsInG0 b = IntervalHullBounds(two, qr, g);
    EXPECT_EQ(b.lo[0], Polynomial({7, -5, 2})) << g;
    EXPECT_EQ(b.hi[0], Polynomial({7, -2, 6})) << g;
  }
}

}  // namespace
}  // namespace dob
