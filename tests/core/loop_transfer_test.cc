// core/loop_transfer.h against closed forms: S + T = 1 in both loops (an identity of the
// definitions), the DOb filter's denominator for the binomial and a given filter, and the outer
// loop's S, T and noise-to-control U (and the inner U) at one rational point computed from Q, Gn
// and C directly.
#include "core/loop_transfer.h"

#include <gtest/gtest.h>

#include "tests/core/test_problems.h"

namespace dob {
namespace {

Rational At(const BivariatePolynomial& p, const Rational& g0, const Rational& s) { return p.AtX(g0).Evaluate(s); }

// (s + g0)² = s² + 2g0·s + g0²; with c1 = 3: s² + 3g0·s + g0².
TEST(LoopTransferTest, DobDenominator) {
  DobFilter binomial;
  binomial.order = 2;
  const BivariatePolynomial b = DobDenominator(binomial);
  EXPECT_EQ(At(b, 5, 7), Rational(144));  // (7 + 5)²
  DobFilter given;
  given.order = 2;
  given.denominator = {3};
  EXPECT_EQ(At(DobDenominator(given), 5, 7), Rational(49 + 105 + 25));
}

TEST(LoopTransferTest, SensitivitiesAddUpToOne) {
  for (int order : {1, 2, 3}) {
    DobProblem p = testing::PaperProblem();
    p.dob.order = order;
    for (Loop loop : {Loop::kInner, Loop::kOuter}) {
      const LoopTransfers t = NominalLoopTransfers(p, loop);
      ASSERT_EQ(t.sensitivity.denominator, t.complementary_sensitivity.denominator);
      EXPECT_EQ(t.sensitivity.numerator + t.complementary_sensitivity.numerator, t.sensitivity.denominator)
          << order << LoopName(loop);
    }
  }
}

// Outer loop T = (Q + Gn·C)/(1 + Gn·C) at g0 = 3, s = 2, order 1 (Q = 3/5), for the paper's
// nominal model Gn = (s + 9)/(s² + 8s + 20) = 11/40 at s = 2 and C = 10 + 30/s + s/2 = 26 at s = 2.
TEST(LoopTransferTest, OuterComplementarySensitivityAtAPoint) {
  const DobProblem p = testing::PaperProblem();
  const LoopTransfers t = NominalLoopTransfers(p, Loop::kOuter);
  const Rational q = MakeRational(3, 5), gc = MakeRational(11, 40) * 26;
  const Rational expected = (q + gc) / (1 + gc);
  EXPECT_EQ(At(t.complementary_sensitivity.numerator, 3, 2) / At(t.complementary_sensitivity.denominator, 3, 2), expected);
  EXPECT_EQ(At(t.sensitivity.numerator, 3, 2) / At(t.sensitivity.denominator, 3, 2), (1 - q) / (1 + gc));
  // Noise to control: (C + Q/Gn)/(1 + Gn·C), with Gn = 11/40 and C = 26 at s = 2.
  const Rational q_over_gn = q / MakeRational(11, 40);
  EXPECT_EQ(At(t.noise_to_control.numerator, 3, 2) / At(t.noise_to_control.denominator, 3, 2), (26 + q_over_gn) / (1 + gc));
  // And the inner loop's: Q/Gn.
  const LoopTransfers inner = NominalLoopTransfers(p, Loop::kInner);
  EXPECT_EQ(At(inner.noise_to_control.numerator, 3, 2) / At(inner.noise_to_control.denominator, 3, 2), q_over_gn);
}

}  // namespace
}  // namespace dob
