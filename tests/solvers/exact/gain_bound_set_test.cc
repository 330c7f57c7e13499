// The exact set of g0 where sup_ω |F(jω; g0)| < 1, against independent references: the hand
// check (its closed-form quadratic in x = ω² and the quartic discriminant, worked out by hand), a
// dense frequency grid with bisection in g0 written here in double precision, and trivial
// transfer functions.
#include "solvers/exact/gain_bound_set.h"

#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

#include "core/loop_transfer.h"
#include "polynomial/real_roots.h"

namespace dob {
namespace {

// Polynomial in s from descending rational coefficients.
Polynomial Descending(std::vector<Rational> c) {
  std::reverse(c.begin(), c.end());
  return Polynomial(std::move(c));
}

// §3.2.1 of the dissertation: Gn = (s+9)/(s²+8s+20), PID 10 + 30/s + 0.5s, W_S = (2s+120)/(s+600).
DobProblem Section321(int order) {
  DobProblem p;
  p.nominal.numerator = Descending({1, 9});
  p.nominal.denominator = Descending({1, 8, 20});
  for (const Rational& c : p.nominal.denominator.coefficients()) p.plant.denominator.ascending.push_back({c, c});
  for (const Rational& c : p.nominal.numerator.coefficients()) p.plant.numerator.ascending.push_back({c, c});
  p.controller = Controller::Pid(10, 30, MakeRational(1, 2));
  p.dob.order = order;
  return p;
}

const Polynomial kWsNumerator = Descending({2, 120});
const Polynomial kWsDenominator = Descending({1, 600});

BoundaryCondition Evidence(const char* name) {
  BoundaryCondition c;
  c.constraint = std::make_shared<const std::string>(name);
  return c;
}

// --- an independent reference: sup_ω |F(jω; g0)| on a dense log grid, in double ---

std::complex<double> At(const BivariatePolynomial& p, double g0, double omega) {
  std::complex<double> value = 0, power = 1;
  for (const Polynomial& c : p.coefficients()) {
    double coefficient = 0, g_power = 1;
    for (const Rational& a : c.coefficients()) {
      coefficient += ToDouble(a) * g_power;
      g_power *= g0;
    }
    value += coefficient * power;
    power *= std::complex<double>(0, omega);
  }
  return value;
}

double PeakGain(const TransferInG0& f, double g0) {
  double peak = 0;
  for (int i = 0; i <= 10000; ++i) {
    const double omega = std::pow(10.0, -3.0 + 10.0 * i / 10000.0);  // 1e-3 … 1e7 rad/s
    peak = std::max(peak, std::abs(At(f.numerator, g0, omega) / At(f.denominator, g0, omega)));
  }
  return peak;
}

// The g0 in [lo, hi] where PeakGain crosses 1, by bisection (PeakGain − 1 changes sign once there).
double CrossingByGrid(const TransferInG0& f, double lo, double hi) {
  const bool low_inside = PeakGain(f, lo) < 1;
  for (int i = 0; i < 24; ++i) {  // a factor 4 bracket to 1e-7
    const double mid = std::sqrt(lo * hi);
    ((PeakGain(f, mid) < 1) == low_inside ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

// --- the hand check of the issue: order 1, inner loop, ‖W_S·T‖∞ < 1 with T = Q ---

// |W_S Q|² < 1 is P(x) = x² + (360000 − 3g0²)x + 345600 g0² > 0 for x ≥ 0 (by hand: (x + 600²)(x + g0²)
// − g0²(4x + 120²)). Its discriminant in x is 9(g0⁴ − 393600 g0² + 1.44·10¹⁰), with roots
// g0 ≈ 202.03 and g0 ≈ 593.954. Below 202.03 the two x-roots are real but negative (their sum
// 3g0² − 360000 < 0), between the two they are complex, above 593.954 real and positive (sum > 0 as
// g0² > 120000). So the set is (0, 593.954…): 202.03 is a meeting of two negative roots, not an end.
TEST(GainBelowOneSetTest, HandCheckOrderOneInnerLoop) {
  const TransferInG0 f = Weighted(kWsNumerator, kWsDenominator,
                                  NominalLoopTransfers(Section321(1), Loop::kInner).complementary_sensitivity);
  StatusOr<GainBoundSetResult> r = GainBelowOneSet(f, Evidence("‖W·T‖∞ < 1"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->exact);
  ASSERT_EQ(r->set.intervals.size(), 1u);
  const G0Interval& only = r->set.intervals[0];
  EXPECT_EQ(only.from.value.ToDouble(), 0.0);
  ASSERT_TRUE(only.to.has_value());
  const double upper = std::sqrt((393600 + std::sqrt(393600.0 * 393600.0 - 4 * 1.44e10)) / 2);  // ≈ 593.954
  EXPECT_NEAR(only.to->value.ToDouble(), upper, 1e-9 * upper);
  // The end is a root of the quartic discriminant, exactly.
  const Polynomial quartic({Rational(Integer("14400000000")), 0, -393600, 0, 1});
  EXPECT_EQ(SignAt(quartic, only.to->value), 0);
  // Just inside and just outside, by the closed form: P has a positive root iff its discriminant
  // is ≥ 0 and 3g0² > 360000.
  const auto has_positive_root = [](const Rational& g) {
    const Rational b = 360000 - 3 * g * g, c = 345600 * g * g;
    return b * b - 4 * c >= 0 && b < 0;
  };
  for (const Rational& g : {Rational(593), MakeRational(59395, 100)}) {
    EXPECT_TRUE(r->set.Contains(g)) << g;
    EXPECT_FALSE(has_positive_root(g)) << g;
  }
  for (const Rational& g : {MakeRational(59396, 100), Rational(595), Rational(10000)}) {
    EXPECT_FALSE(r->set.Contains(g)) << g;
    EXPECT_TRUE(has_positive_root(g)) << g;
  }
  // 202.03, the other root of the quartic, lies inside: no end there.
  for (const Rational& g : {Rational(202), MakeRational(20203, 100), Rational(203)}) EXPECT_TRUE(r->set.Contains(g)) << g;
  // The evidence: the peak touches 1 at ω = √x*, x* = −b/2 = (3g0² − 360000)/2 at the double root.
  ASSERT_EQ(only.to->conditions.size(), 1u);
  const BoundaryCondition& c = only.to->conditions[0];
  EXPECT_EQ(c.source, BoundaryCondition::Source::kGainBound);
  EXPECT_EQ(c.kind, BoundaryCondition::Kind::kGainPeak);
  ASSERT_TRUE(c.omega.has_value());
  EXPECT_NEAR(*c.omega, std::sqrt((3 * upper * upper - 360000) / 2), 1e-6 * *c.omega);
  EXPECT_NE(c.Describe().find("‖W·T‖∞ < 1: the gain's peak reaches 1 at ω ≈"), std::string::npos) << c.Describe();
  // And the grid agrees.
  EXPECT_NEAR(CrossingByGrid(f, 400, 800), upper, 1e-3 * upper);
}

// Higher orders and the outer loop's T against the dense grid: each set is (0, b).
TEST(GainBelowOneSetTest, UpperBoundsAgreeWithADenseGrid) {
  for (int order : {1, 2, 3}) {
    for (Loop loop : {Loop::kInner, Loop::kOuter}) {
      const TransferInG0 f = Weighted(kWsNumerator, kWsDenominator,
                                      NominalLoopTransfers(Section321(order), loop).complementary_sensitivity);
      StatusOr<GainBoundSetResult> r = GainBelowOneSet(f, Evidence("‖W·T‖∞ < 1"));
      ASSERT_TRUE(r.ok()) << r.status().message();
      ASSERT_EQ(r->set.intervals.size(), 1u) << order << LoopName(loop);
      const G0Interval& only = r->set.intervals[0];
      EXPECT_EQ(only.from.value.ToDouble(), 0.0);
      ASSERT_TRUE(only.to.has_value());
      const double end = only.to->value.ToDouble();
      EXPECT_NEAR(CrossingByGrid(f, end / 2, end * 2), end, 1e-3 * end) << "order " << order << ", " << LoopName(loop);
    }
  }
}

// Nominal performance ‖W_P·S‖∞ < 1 with W_P = (0.5s + 10)/(s + 0.5) bounds g0 from below.
TEST(GainBelowOneSetTest, PerformanceBoundsFromBelowAsTheGridSays) {
  const Polynomial wp_numerator = Descending({MakeRational(1, 2), 10}), wp_denominator = Descending({1, MakeRational(1, 2)});
  for (int order : {1, 2}) {
    const TransferInG0 f =
        Weighted(wp_numerator, wp_denominator, NominalLoopTransfers(Section321(order), Loop::kInner).sensitivity);
    StatusOr<GainBoundSetResult> r = GainBelowOneSet(f, Evidence("‖W_P·S‖∞ < 1"));
    ASSERT_TRUE(r.ok()) << r.status().message();
    ASSERT_EQ(r->set.intervals.size(), 1u);
    const G0Interval& only = r->set.intervals[0];
    EXPECT_FALSE(only.to.has_value());
    const double end = only.from.value.ToDouble();
    ASSERT_GT(end, 0);
    EXPECT_NEAR(CrossingByGrid(f, end / 2, end * 2), end, 1e-3 * end) << order;
    EXPECT_FALSE(r->set.Contains(Rational(end / 1.01)));
    EXPECT_TRUE(r->set.Contains(Rational(end * 1.01)));
  }
}

double PeakSum(const TransferInG0& a, const TransferInG0& b, double g0) {
  double peak = 0;
  for (int i = 0; i <= 10000; ++i) {
    const double omega = std::pow(10.0, -3.0 + 10.0 * i / 10000.0);
    peak = std::max(peak, std::abs(At(a.numerator, g0, omega) / At(a.denominator, g0, omega)) +
                              std::abs(At(b.numerator, g0, omega) / At(b.denominator, g0, omega)));
  }
  return peak;
}

// Robust performance ‖|W_P·S| + |W_S·T|‖∞ < 1 on §3.2.1 (order 1): the inner loop's set is one
// bounded interval whose ends the grid finds by bisection. The outer loop's set is empty: as
// ω → ∞, Q → 0 and Gn·C → 1·0.5 = 1/2, so S → 2/3 and T → 1/3, and the sum tends to
// |W_P(∞)|·2/3 + |W_S(∞)|·1/3 = 0.5·2/3 + 2·1/3 = 1 for every g0 (by hand): the supremum is 1, not
// below it. The grid sees the sum approach 1 at every g0 it tries.
TEST(SumOfGainsBelowOneSetTest, RobustPerformanceAgreesWithADenseGrid) {
  const Polynomial wp_numerator = Descending({MakeRational(1, 2), 10}), wp_denominator = Descending({1, MakeRational(1, 2)});
  const auto transfers = [&](Loop loop) {
    const LoopTransfers t = NominalLoopTransfers(Section321(1), loop);
    return std::make_pair(Weighted(wp_numerator, wp_denominator, t.sensitivity),
                          Weighted(kWsNumerator, kWsDenominator, t.complementary_sensitivity));
  };
  const auto [a, b] = transfers(Loop::kInner);
  StatusOr<GainBoundSetResult> inner = SumOfGainsBelowOneSet(a, b, Evidence("robust performance"));
  ASSERT_TRUE(inner.ok()) << inner.status().message();
  ASSERT_EQ(inner->set.intervals.size(), 1u);
  const G0Interval& only = inner->set.intervals[0];
  ASSERT_TRUE(only.to.has_value());
  const double lo = only.from.value.ToDouble(), hi = only.to->value.ToDouble();
  ASSERT_GT(lo, 0);
  const auto crossing = [&](double from, double to) {
    const bool from_inside = PeakSum(a, b, from) < 1;
    for (int i = 0; i < 24; ++i) {
      const double mid = std::sqrt(from * to);
      ((PeakSum(a, b, mid) < 1) == from_inside ? from : to) = mid;
    }
    return std::sqrt(from * to);
  };
  EXPECT_NEAR(crossing(lo / 2, std::sqrt(lo * hi)), lo, 1e-3 * lo);
  EXPECT_NEAR(crossing(std::sqrt(lo * hi), hi * 2), hi, 1e-3 * hi);
  const auto [c, d] = transfers(Loop::kOuter);
  StatusOr<GainBoundSetResult> outer = SumOfGainsBelowOneSet(c, d, Evidence("robust performance"));
  ASSERT_TRUE(outer.ok()) << outer.status().message();
  EXPECT_TRUE(outer->set.empty());
  for (double g : {0.1, 1.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 10000.0}) EXPECT_GT(PeakSum(c, d, g), 1 - 1e-3) << g;
  ASSERT_EQ(outer->set.intervals.size(), 0u);
}

// Closed forms: |F| ≡ 1 (never below 1), |F| ≡ 1/2 (always), a proper F whose gain is 1 at
// ω → ∞ for every g0 (s/(s + g0)), an improper F (no g0, with a note) and a zero denominator
// (refused).
TEST(GainBelowOneSetTest, TrivialTransferFunctions) {
  const auto constant = [](const Rational& c) { return BivariatePolynomial::InY(Polynomial::Constant(c)); };
  StatusOr<GainBoundSetResult> one = GainBelowOneSet({constant(1), constant(1)}, Evidence("F"));
  ASSERT_TRUE(one.ok());
  EXPECT_TRUE(one->set.empty());
  StatusOr<GainBoundSetResult> half = GainBelowOneSet({constant(1), constant(2)}, Evidence("F"));
  ASSERT_TRUE(half.ok());
  ASSERT_EQ(half->set.intervals.size(), 1u);
  EXPECT_FALSE(half->set.intervals[0].to.has_value());
  EXPECT_EQ(half->set.intervals[0].from.value.ToDouble(), 0.0);
  const BivariatePolynomial s = BivariatePolynomial::InY(Polynomial::X());
  const BivariatePolynomial s_plus_g0 = s + BivariatePolynomial::InX(Polynomial::X());
  StatusOr<GainBoundSetResult> high_pass = GainBelowOneSet({s, s_plus_g0}, Evidence("F"));
  ASSERT_TRUE(high_pass.ok());
  EXPECT_TRUE(high_pass->set.empty());
  // An improper F has no finite bound: an answer (no g0, and why), not a failure.
  StatusOr<GainBoundSetResult> improper = GainBelowOneSet({s_plus_g0, constant(1)}, Evidence("F"));
  ASSERT_TRUE(improper.ok()) << improper.status().message();
  EXPECT_TRUE(improper->set.empty());
  EXPECT_NE(improper->note.find("improper"), std::string::npos) << improper->note;
  EXPECT_EQ(GainBelowOneSet({s, BivariatePolynomial()}, Evidence("F")).status().code(), StatusCode::kInvalidArgument);
}

// |p(jω)|² for p = s² + g0·s + 1: (1 − ω²)² + g0²ω², i.e. x² + (g0² − 2)x + 1 (by hand).
TEST(SquaredMagnitudeOnAxisTest, SecondOrder) {
  const BivariatePolynomial p({Polynomial::Constant(1), Polynomial::X(), Polynomial::Constant(1)});
  const BivariatePolynomial m = SquaredMagnitudeOnAxis(p);
  ASSERT_EQ(m.degree_in_y(), 2);
  EXPECT_EQ(m.coefficients()[0], Polynomial::Constant(1));
  EXPECT_EQ(m.coefficients()[1], Polynomial({-2, 0, 1}));
  EXPECT_EQ(m.coefficients()[2], Polynomial::Constant(1));
}

}  // namespace
}  // namespace dob
