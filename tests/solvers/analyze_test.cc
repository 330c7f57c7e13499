// End-to-end analyses through Analyze(): the paper's interval case against docs/ARCHITECTURE.md §7, and
// small cases whose answers are derived by hand in the comments.
#include "solvers/analyze.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>

#include "polynomial/real_roots.h"
#include "tests/core/test_problems.h"
#include "tests/solvers/reference.h"
#include "tests/solvers/test_support.h"

namespace dob {
namespace {

using testing::Exact;
using testing::Range;

using testing::AnalyzeOk;

void ExpectRelNear(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "actual " << actual << " expected " << expected;
}

TEST(AnalyzePaperIntervalTest, BothLoopsAgainstClosedForms) {
  AnalysisResult r = AnalyzeOk(testing::PaperProblem());
  ASSERT_TRUE(r.inner.g_lower && r.outer.g_lower && r.g_lower);
  ExpectRelNear(r.inner.g_lower->value.ToDouble(), testing::PaperInnerGLower(), 1e-12);   // 16 rad/s in the paper
  ExpectRelNear(r.outer.g_lower->value.ToDouble(), testing::PaperOuterGLower(), 1e-12);   // 25 rad/s in the paper
  ExpectRelNear(r.g_lower->value.ToDouble(), testing::PaperOuterGLower(), 1e-12);
  EXPECT_EQ(r.inner.structure, FamilyStructure::kInterval);
  EXPECT_TRUE(r.inner.found.exact);
  EXPECT_FALSE(r.inner.found.conservative);
  // Defining polynomials: 2g² − 31g + 9 (ascending 9, −31, 2) and 1647g³ − 35527g² − 96846g + 1620.
  EXPECT_EQ(r.inner.g_lower->value.defining_polynomial(), Polynomial({9, -31, 2}));
  EXPECT_EQ(r.outer.g_lower->value.defining_polynomial(), Polynomial({1620, -96846, -35527, 1647}));
}

TEST(AnalyzePaperIntervalTest, StableSetsIncludeTheSmallWindows) {
  AnalysisResult r = AnalyzeOk(testing::PaperProblem());
  // inner: (0, (31−√889)/4) ∪ ((31+√889)/4, ∞)
  ASSERT_EQ(r.inner.found.set.intervals.size(), 2u);
  EXPECT_EQ(Compare(r.inner.found.set.intervals[0].from.value, AlgebraicNumber(Rational(0))), 0);
  ExpectRelNear(r.inner.found.set.intervals[0].to->value.ToDouble(), testing::PaperInnerLow(), 1e-12);
  EXPECT_FALSE(r.inner.found.set.intervals[1].to.has_value());
  // outer: (0, 0.01662625975…) ∪ (24.0173…, ∞)
  ASSERT_EQ(r.outer.found.set.intervals.size(), 2u);
  ExpectRelNear(r.outer.found.set.intervals[0].to->value.ToDouble(), testing::PaperOuterLow(), 1e-12);
  // The design's set is the intersection: (0, 0.0166…) ∪ (24.0173…, ∞).
  ASSERT_EQ(r.set.intervals.size(), 2u);
  ExpectRelNear(r.set.intervals[0].to->value.ToDouble(), testing::PaperOuterLow(), 1e-12);
  // Membership, exactly, on both sides of each endpoint.
  EXPECT_TRUE(r.inner.found.set.Contains(Rational(29, 100)));
  EXPECT_FALSE(r.inner.found.set.Contains(MakeRational(30, 100)));
  EXPECT_FALSE(r.inner.found.set.Contains(MakeRational(152040, 10000)));
  EXPECT_TRUE(r.inner.found.set.Contains(Rational(152041, 10000)));
}

TEST(AnalyzePaperIntervalTest, EvidenceNamesTheLimitingPolynomial) {
  AnalysisResult r = AnalyzeOk(testing::PaperProblem());
  // Inner: Δ2 of the (+−) polynomial, (3+g)(12+8g) − 8·20g = 4(2g² − 31g + 9), sets the bound.
  ASSERT_FALSE(r.inner.g_lower->conditions.empty());
  const BoundaryCondition& c = r.inner.g_lower->conditions.front();
  EXPECT_EQ(c.polynomial, KharitonovLabel::kPlusMinus);
  EXPECT_EQ(c.kind, BoundaryCondition::Kind::kHurwitzDeterminant);
  EXPECT_EQ(c.order, 2);
  EXPECT_EQ(c.loop, Loop::kInner);
  ASSERT_FALSE(r.g_lower->conditions.empty());
  EXPECT_EQ(r.g_lower->conditions.front().loop, Loop::kOuter);
  EXPECT_EQ(r.g_lower->conditions.front().order, 3);
}

// The crossing frequency at the affine outer bound: the limiting vertex member p at g_lower has
// roots ±jω, so its even and odd parts vanish at ω: Σ (−1)^k a_2k ω^2k = 0 and
// Σ (−1)^k a_{2k+1} ω^2k = 0 — checked here in long double, independently of the eigenvalues
// that produced ω.
TEST(AnalyzePaperAffineTest, CrossingFrequencyIsAnImaginaryAxisRoot) {
  AnalysisResult r = AnalyzeOk(testing::PaperProblem(true));
  ASSERT_TRUE(r.outer.g_lower.has_value());
  const BoundaryCondition& c = r.outer.g_lower->conditions.front();
  ASSERT_EQ(c.source, BoundaryCondition::Source::kVertex);
  ASSERT_TRUE(c.omega.has_value());
  std::vector<Rational> point;
  for (const auto& p : r.outer.family.parameters) {
    for (const auto& [name, value] : c.fixed) {
      if (name == p.name) point.push_back(value);
    }
  }
  ASSERT_EQ(point.size(), r.outer.family.parameters.size());
  const std::vector<Rational> a = MemberAt(r.outer.family, Rational(r.outer.g_lower->value.ToDouble()), point);
  const long double w2 = static_cast<long double>(*c.omega) * *c.omega;
  long double even = 0, odd = 0, even_scale = 0, odd_scale = 0, power = 1;
  for (std::size_t k = 0; k < a.size(); k += 2, power *= -w2) {
    even += static_cast<long double>(a[k].get_d()) * power;
    even_scale += std::abs(static_cast<long double>(a[k].get_d()) * power);
    if (k + 1 < a.size()) {
      odd += static_cast<long double>(a[k + 1].get_d()) * power;
      odd_scale += std::abs(static_cast<long double>(a[k + 1].get_d()) * power);
    }
  }
  EXPECT_LT(std::abs(even), 1e-6 * even_scale);
  EXPECT_LT(std::abs(odd), 1e-6 * odd_scale);
}

// G = 1/(s + a), a ∈ [−2, 1], Gn = 1/(s + 1/2), P controller kp = 1, first-order DOb.
// Inner: P_i = (s + a)s + (s + 1/2)g0 = s² + (a + g0)s + g0/2 → robustly Hurwitz iff g0 > 2.
// Outer: P_o = P_i + (s + g0) = s² + (a + g0 + 1)s + (3/2)g0 → iff g0 > 1. Design: g0 > 2.
TEST(AnalyzeHandDerivedTest, FirstOrderPlantHasRationalBounds) {
  DobProblem p;
  p.plant.numerator.ascending = {Exact(1)};
  p.plant.denominator.ascending = {Range(-2, 1), Exact(1)};
  p.nominal = {Polynomial({1}), Polynomial({Rational(1, 2), 1})};
  p.controller = Controller::Pid(1, 0, 0);
  AnalysisResult r = AnalyzeOk(p);
  ASSERT_TRUE(r.inner.g_lower && r.outer.g_lower && r.g_lower);
  EXPECT_TRUE(r.inner.g_lower->value.is_rational());
  EXPECT_EQ(r.inner.g_lower->value.lower(), 2);
  EXPECT_EQ(r.outer.g_lower->value.lower(), 1);
  EXPECT_EQ(r.g_lower->value.lower(), 2);
  ASSERT_EQ(r.inner.found.set.intervals.size(), 1u);  // exactly (2, ∞)
  EXPECT_FALSE(r.inner.found.set.Contains(2));
  EXPECT_TRUE(r.inner.found.set.Contains(Rational(20001, 10000)));
  // The binding condition is the s¹ coefficient of the (−−) and (+−)… polynomials: Δ1 = a1 for n = 2.
  EXPECT_EQ(r.inner.g_lower->conditions.front().kind, BoundaryCondition::Kind::kHurwitzDeterminant);
}

// PID with ki = 0 must be analysed as the PD C = kp + kd·s (Cd = 1). For the paper plant:
// P_o/Nn = (α2 + 1/2)s³ + (α1 + 1.5g0 + 14.5)s² + (α0 + 22.5g0 + 90)s + 110g0. Its binding
// Kharitonov condition (+−): (17.5 + 1.5g)(102 + 22.5g) − 8.5·110g = 33.75g² − 388.25g + 1785
// has a negative discriminant, so the outer loop is robustly stable for every g0 > 0. Treating
// the PD as (kd s² + kp s)/s would add a root at s = 0 and no g0 would be stable.
TEST(AnalyzeHandDerivedTest, PidWithoutIntegralIsPd) {
  DobProblem p = testing::PaperProblem();
  p.controller = Controller::Pid(10, 0, Rational(1, 2));
  AnalysisResult r = AnalyzeOk(p);
  ASSERT_TRUE(r.outer.g_lower);
  EXPECT_EQ(Compare(r.outer.g_lower->value, AlgebraicNumber(Rational(0))), 0);
  ASSERT_EQ(r.outer.found.set.intervals.size(), 1u);
  ExpectRelNear(r.g_lower->value.ToDouble(), testing::PaperInnerGLower(), 1e-12);  // the inner loop binds
  // The same controller written unreduced as (0.5 s² + 10 s)/s gives the same answer.
  p.controller = {Polynomial({0, 10, Rational(1, 2)}), Polynomial({0, 1})};
  AnalysisResult unreduced = AnalyzeOk(p);
  ASSERT_TRUE(unreduced.outer.g_lower);
  EXPECT_EQ(Compare(unreduced.outer.g_lower->value, AlgebraicNumber(Rational(0))), 0);
  EXPECT_FALSE(unreduced.warnings.empty());
}

// Unstable nominal plant: G = 1/(s + a), a ∈ [−6, −1], Gn = 1/(s − 2), P controller kp = 3.
// Inner: s² + (a + g0)s − 2g0 has a negative constant term for every g0 > 0: never stable.
// Outer: P_i + 3(s + g0) = s² + (a + g0 + 3)s + g0 → robustly Hurwitz iff g0 > 3.
TEST(AnalyzeHandDerivedTest, UnstableNominalNeedsRequireOuter) {
  DobProblem p;
  p.plant.numerator.ascending = {Exact(1)};
  p.plant.denominator.ascending = {Range(-6, -1), Exact(1)};
  p.nominal = {Polynomial({1}), Polynomial({-2, 1})};
  p.controller = Controller::Pid(3, 0, 0);
  AnalysisResult both = AnalyzeOk(p);
  EXPECT_FALSE(both.inner.g_lower.has_value());
  EXPECT_TRUE(both.inner.found.set.empty());
  EXPECT_FALSE(both.g_lower.has_value());  // default require: inner and outer
  ASSERT_FALSE(both.inner.notes.empty());
  EXPECT_NE(both.inner.notes[0].find("require"), std::string::npos) << both.inner.notes[0];
  // The hint reaches the summary too, where a reader of one line sees it.
  ASSERT_EQ(both.hints.size(), 1u);
  EXPECT_NE(both.Summary().find("hint: use \"require\": [\"outer\"]"), std::string::npos) << both.Summary();
  EXPECT_TRUE(both.decided);  // an exact "no bandwidth works", not an undecided one
  p.require = {Loop::kOuter};
  AnalysisResult outer = AnalyzeOk(p);
  ASSERT_TRUE(outer.g_lower.has_value());
  EXPECT_TRUE(outer.hints.empty());  // the inner loop is not required: nothing to advise
  EXPECT_EQ(outer.g_lower->value.lower(), 3);
  EXPECT_TRUE(outer.g_lower->value.is_rational());
}

// A numeric scan that finds no bound looks only up to its end (1e7): not decided, pointing at the
// exact method; the exact analysis of the same problem decides it (no bandwidth works).
TEST(AnalyzeVerdictTest, NumericScanWithoutBoundIsUndecided) {
  DobProblem p;
  p.plant.numerator.ascending = {Exact(1)};
  p.plant.denominator.ascending = {Range(-6, -1), Exact(1)};
  p.nominal = {Polynomial({1}), Polynomial({-2, 1})};
  p.controller = Controller::Pid(3, 0, 0);
  const AnalysisResult numeric = AnalyzeOk(p, Method::kNumeric);
  EXPECT_FALSE(numeric.decided);
  EXPECT_FALSE(numeric.inner.decided);
  EXPECT_NE(numeric.undecided_reason.find("up to g0 = 1e+07"), std::string::npos) << numeric.undecided_reason;
  EXPECT_NE(numeric.undecided_reason.find("\"method\": \"auto\""), std::string::npos) << numeric.undecided_reason;
  EXPECT_EQ(numeric.standing(), SetStanding::kNumeric);
  const AnalysisResult exact = AnalyzeOk(p);
  EXPECT_TRUE(exact.decided);
  EXPECT_FALSE(exact.g_lower.has_value());
}

// A coarse numeric bound (tolerance 5 %) lands above the exact 24.0173; at g0 = 24.05, between
// the two, the numeric set says "outside" but no member is unstable (the exact set holds 24.05):
// the verdict is "not decided", never "not robustly stable".
TEST(AnalyzeVerdictTest, NumericOutsideWithoutAWitnessIsUndecided) {
  AnalysisOptions options;
  options.method = Method::kNumeric;
  options.numeric.relative_tolerance = 0.05;
  options.at_g0 = {Rational(2405, 100)};
  StatusOr<AnalysisResult> r = Analyze(testing::PaperProblem(), options);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->numeric && r->numeric->g_lower);
  ASSERT_GT(*r->numeric->g_lower, 24.05);  // the premise of the case
  EXPECT_TRUE(AnalyzeOk(testing::PaperProblem()).set.Contains(Rational(2405, 100)));
  const AnalysisAtG0& at = r->at_g0[0];
  EXPECT_FALSE(at.outer.witness.has_value());
  EXPECT_FALSE(at.outer.robustly_stable.has_value());
  EXPECT_NE(at.outer.reason.find("not decided"), std::string::npos) << at.outer.reason;
  EXPECT_FALSE(at.robustly_stable.has_value());
}

// A non-minimum-phase nominal numerator makes the loop internally unstable for every g0: a verdict.
TEST(AnalyzeVerdictTest, NonMinimumPhaseNominalNumerator) {
  DobProblem p = testing::PaperProblem();
  p.nominal.numerator = Polynomial({-9, 1});
  p.plant.numerator.ascending = {Exact(-9), Exact(1)};
  AnalysisResult r = AnalyzeOk(p);
  EXPECT_FALSE(r.g_lower.has_value());
  EXPECT_TRUE(r.inner.found.set.empty());
  EXPECT_TRUE(r.outer.found.set.empty());
  ASSERT_FALSE(r.inner.notes.empty());
  EXPECT_NE(r.inner.notes[0].find("internally unstable"), std::string::npos);
}

// N = Nn with a root in the closed right half plane: the shared factor every member carries is Nn
// itself, and the evidence says it is not Hurwitz (s − 2, s² − s + 1, s² + 1, 2s² + s − 1; the
// last is (2s − 1)(s + 1)). Each verdict: both sets empty.
TEST(AnalyzeVerdictTest, SharedRightHalfPlaneFactorIsNotHurwitz) {
  for (const Polynomial& nn : {Polynomial({-2, 1}), Polynomial({1, -1, 1}), Polynomial({1, 0, 1}), Polynomial({-1, 1, 2})}) {
    DobProblem p = testing::PaperProblem();
    p.nominal.numerator = nn;
    p.plant.numerator.ascending.clear();
    for (int k = 0; k <= nn.degree(); ++k) p.plant.numerator.ascending.push_back(Exact(nn.coefficient(k)));
    if (nn.degree() == 2) {  // keep the nominal model proper
      p.nominal.denominator = Polynomial({20, 8, 1, 1});
      p.plant.denominator.ascending.push_back(Exact(1));
    }
    AnalysisResult r = AnalyzeOk(p);
    for (const LoopAnalysis* l : {&r.inner, &r.outer}) {
      EXPECT_GE(l->common_factor.degree(), nn.degree()) << nn.ToString("s");
      EXPECT_FALSE(l->common_factor_hurwitz) << nn.ToString("s") << ", " << LoopName(l->loop) << " loop";
      EXPECT_TRUE(l->found.set.empty());
    }
    EXPECT_FALSE(r.g_lower.has_value());
  }
}

// The leading coefficient range [0, 1] touches zero: degree drop, not robustly stable anywhere.
TEST(AnalyzeVerdictTest, DegreeDrop) {
  DobProblem p;
  p.plant.numerator.ascending = {Exact(1)};
  p.plant.denominator.ascending = {Exact(2), Exact(3), Range(0, 1)};
  p.nominal = {Polynomial({1}), Polynomial({2, 3, 1})};
  p.controller = Controller::Pid(1, 1, 0);
  p.dob.order = 2;
  AnalysisResult r = AnalyzeOk(p, Method::kKharitonov);
  EXPECT_TRUE(r.inner.found.set.empty());
  EXPECT_FALSE(r.g_lower.has_value());
  bool said = false;
  for (const auto& n : r.inner.notes) said = said || n.find("degree drop") != std::string::npos;
  EXPECT_TRUE(said);
}

// auto on an affine family is the Edge theorem; a parameter count above the edge limit is a
// limit, named, not a silent hour of work.
TEST(AnalyzeStatusTest, AffineUsesEdgeWithinItsLimit) {
  AnalysisResult r = AnalyzeOk(testing::PaperProblem(true));
  EXPECT_EQ(r.inner.found.method, Method::kEdge);
  AnalysisOptions options;
  options.limits.max_edge_parameters = 4;
  StatusOr<AnalysisResult> limited = Analyze(testing::PaperProblem(true), options);
  ASSERT_FALSE(limited.ok());
  EXPECT_EQ(limited.status().code(), StatusCode::kLimitExceeded);
}

// A deadline already passed is not invalid input: the analysis stops at its first check.
TEST(AnalyzeStatusTest, PassedDeadlineIsDeadlineExceeded) {
  AnalysisOptions options;
  options.deadline = Deadline::In(std::chrono::milliseconds(0));
  EXPECT_EQ(Analyze(testing::PaperProblem(), options).status().code(), StatusCode::kDeadlineExceeded);
}

// A cancelled deadline (the client went away) stops the analysis like a passed one.
TEST(AnalyzeStatusTest, CancelledDeadlineStopsTheAnalysis) {
  auto cancelled = std::make_shared<std::atomic<bool>>(true);
  AnalysisOptions options;
  options.deadline = Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled);
  StatusOr<AnalysisResult> r = Analyze(testing::PaperProblem(), options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(r.status().message().find("client went away"), std::string::npos) << r.status().message();
  cancelled->store(false);
  EXPECT_TRUE(Analyze(testing::PaperProblem(), options).ok());
}

// A degree-37 family (12 parameters) needs Hurwitz determinants of order 36: far more than 1 ms
// (about 0.3 s here), so the 1 ms budget runs out between stages.
TEST(AnalyzeStatusTest, DeadlineExceededIsAStatus) {
  DobProblem p;
  Polynomial d = Power(Polynomial({1, 1}), 36);  // (s + 1)^36
  p.plant.numerator.ascending = {Exact(1)};
  for (int k = 0; k <= 36; ++k) {
    Rational c = d.coefficient(k);
    p.plant.denominator.ascending.push_back(k < 12 ? Range(c, c + Rational(1, 10)) : Exact(c));
  }
  p.nominal = {Polynomial({1}), d};
  p.controller = Controller::Pid(1, 0, 0);
  AnalysisOptions options;
  options.deadline = Deadline::In(std::chrono::milliseconds(1));
  StatusOr<AnalysisResult> r = Analyze(p, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
}

}  // namespace
}  // namespace dob
