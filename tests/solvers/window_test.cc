// The window's composition (solvers/window.h): the box's set met with each constraint's own set,
// the recommended interval, the summary and the conflicts of an empty window, against the paper's
// g_lower (tests/solvers/reference.h), closed forms (‖S‖∞ = 1 for a first-order DOb's inner
// loop) and the hand-checked bound of docs/window.md §2.
#include "solvers/window.h"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "tests/core/test_problems.h"
#include "tests/solvers/reference.h"

namespace dob {
namespace {

Polynomial Descending(std::vector<Rational> c) {
  std::reverse(c.begin(), c.end());
  return Polynomial(std::move(c));
}

WindowConstraint Unmodelled(Polynomial numerator, Polynomial denominator, std::vector<Loop> loops) {
  return {UnmodelledDynamics{{std::move(numerator), std::move(denominator)}}, std::move(loops)};
}

// ‖W_S·T‖∞ < 1, W_S = (2s + 120)/(s + 600): the inner loop's bound is the hand check's 593.954…
// (docs/window.md §2), the box's set starts at the paper's outer g_lower 24.0173.
TEST(AnalyzeWindowTest, BoxAndUnmodelledDynamics) {
  WindowProblem w{testing::PaperProblem(), {Unmodelled(Descending({2, 120}), Descending({1, 600}), {Loop::kInner})}};
  StatusOr<WindowResult> r = AnalyzeWindow(w, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->exact);
  EXPECT_FALSE(r->joint);
  // The box's set is (0, 0.0166…) ∪ (24.0173…, ∞) (the paper's outer cubic), cut at 593.954….
  ASSERT_EQ(r->window.intervals.size(), 2u);
  ASSERT_TRUE(r->window.intervals[0].to.has_value());
  EXPECT_NEAR(r->window.intervals[0].to->value.ToDouble(), testing::PaperOuterLow(), 1e-9);
  const G0Interval& only = r->window.intervals[1];
  EXPECT_NEAR(only.from.value.ToDouble(), testing::PaperOuterGLower(), 1e-12 * testing::PaperOuterGLower());
  ASSERT_TRUE(only.to.has_value());
  const double upper = std::sqrt((393600 + std::sqrt(393600.0 * 393600.0 - 4 * 1.44e10)) / 2);
  EXPECT_NEAR(only.to->value.ToDouble(), upper, 1e-9 * upper);
  ASSERT_NE(r->Recommended(), nullptr);
  EXPECT_NEAR(r->Recommended()->to->value.ToDouble(), upper, 1e-9 * upper);
  ASSERT_EQ(r->constraints.size(), 1u);
  EXPECT_EQ(r->constraints[0].field, "unstructured");
  EXPECT_EQ(r->constraints[0].loop, Loop::kInner);
  EXPECT_EQ(r->Summary().rfind("use g0 in (24.0173, 593.954) rad/s; each constraint holds for its own uncertainty", 0), 0u)
      << r->Summary();
}

// Performance W_P = (0.5s + 100)/(s + 0.5) (low-frequency gain 200) needs a high bandwidth; a
// weight of high-frequency gain 50, W = 50s/(s + 600), allows only small ones (about 600/50). On
// the inner loop the two conflict: the window is empty and the summary names both.
TEST(AnalyzeWindowTest, EmptyWindowNamesTheConflict) {
  WindowProblem w{testing::PaperProblem(),
                  {{NominalPerformance{{Descending({MakeRational(1, 2), 100}), Descending({1, MakeRational(1, 2)})}},
                    {Loop::kInner}},
                   Unmodelled(Descending({50, 0}), Descending({1, 600}), {Loop::kInner})}};
  StatusOr<WindowResult> r = AnalyzeWindow(w, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->constraints.size(), 2u);
  const StableSetInG0& performance = r->constraints[0].set;
  const StableSetInG0& unmodelled = r->constraints[1].set;
  ASSERT_EQ(performance.intervals.size(), 1u);
  ASSERT_EQ(unmodelled.intervals.size(), 1u);
  EXPECT_FALSE(performance.intervals[0].to.has_value());
  ASSERT_TRUE(unmodelled.intervals[0].to.has_value());
  EXPECT_LT(unmodelled.intervals[0].to->value.ToDouble(), performance.intervals[0].from.value.ToDouble());
  EXPECT_TRUE(r->window.empty());
  EXPECT_EQ(r->Recommended(), nullptr);
  const std::string summary = r->Summary();
  EXPECT_EQ(summary.rfind("no g0 meets every constraint: robust stability against the box needs g0 < 0.0166263 or g0 > "
                          "24.0173; nominal performance, ‖W_P·S‖∞ < 1 (inner loop) needs g0 > ",
                          0),
            0u)
      << summary;
  EXPECT_NE(summary.find("; unmodelled dynamics, ‖W·T‖∞ < 1 (inner loop) needs g0 < "), std::string::npos) << summary;
}

// A first-order DOb's inner S = s/(s + g0) has ‖S‖∞ = 1 (approached as ω → ∞) for every g0, and
// the nominal inner loop is stable for every g0 (Nn = s + 9 Hurwitz): ‖S‖∞ < 2 holds everywhere,
// ‖S‖∞ < 1 nowhere.
TEST(AnalyzeWindowTest, SensitivityPeakClosedForm) {
  const auto window = [](const Rational& limit) {
    WindowProblem w{testing::PaperProblem(), {{SensitivityPeak{limit}, {Loop::kInner}}}};
    StatusOr<WindowResult> r = AnalyzeWindow(w, {});
    EXPECT_TRUE(r.ok()) << r.status().message();
    return std::move(r).value();
  };
  const WindowResult two = window(2);
  ASSERT_EQ(two.constraints[0].set.intervals.size(), 1u);
  EXPECT_EQ(two.constraints[0].set.intervals[0].from.value.ToDouble(), 0.0);
  EXPECT_FALSE(two.constraints[0].set.intervals[0].to.has_value());
  EXPECT_NE(two.Summary().find("(no constraint bounds g0 from above)"), std::string::npos) << two.Summary();
  const WindowResult one = window(1);
  EXPECT_TRUE(one.constraints[0].set.empty());
  EXPECT_TRUE(one.window.empty());
  EXPECT_NE(one.Summary().find("sensitivity peak, ‖S‖∞ < 1 (inner loop) holds for no g0"), std::string::npos) << one.Summary();
}

// Robust performance on request (the inner loop; its set agrees with a dense grid in
// tests/solvers/exact/gain_bound_set_test.cc): it cuts the window to (24.0173…, 232.264…).
TEST(AnalyzeWindowTest, RobustPerformanceOnRequest) {
  const Weight wp{Descending({MakeRational(1, 2), 10}), Descending({1, MakeRational(1, 2)})};
  WindowProblem w{testing::PaperProblem(),
                  {Unmodelled(Descending({2, 120}), Descending({1, 600}), {Loop::kInner, Loop::kOuter}),
                   {NominalPerformance{wp, /*robust=*/true}, {Loop::kInner}}}};
  StatusOr<WindowResult> r = AnalyzeWindow(w, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->constraints.size(), 4u);  // W·T on both loops, W_P·S and the robust bound on the inner one
  const ConstraintSet& robust = r->constraints[3];
  EXPECT_EQ(robust.field, "robust_performance");
  EXPECT_EQ(robust.loop, Loop::kInner);
  ASSERT_EQ(robust.set.intervals.size(), 1u);
  EXPECT_EQ(r->Summary().rfind("use g0 in (24.0173, 232.264) rad/s", 0), 0u) << r->Summary();
  // Without the unstructured weight on the loop, robust performance cannot be asked for.
  WindowProblem missing{testing::PaperProblem(),
                        {Unmodelled(Descending({2, 120}), Descending({1, 600}), {Loop::kInner}),
                         {NominalPerformance{wp, true}, {Loop::kOuter}}}};
  const Status refused = AnalyzeWindow(missing, {}).status();
  EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(refused.field(), "performance.robust");
}

// Sensor noise with W_n = 1/10, first-order DOb. Inner loop: U = Q/Gn = g0(s² + 8s + 20)/((s + g0)(s + 9))
// tends to g0 as ω → ∞, so g0 < 10 is needed; below it the grid here finds sup |U| < 10. Outer
// loop: the PID's derivative makes U = (C + Q/Gn)/(1 + Gn·C) improper, so no g0 bounds the effort.
TEST(AnalyzeWindowTest, SensorNoise) {
  WindowProblem w{testing::PaperProblem(),
                  {{SensorNoise{{Polynomial::Constant(MakeRational(1, 10)), Polynomial::Constant(1)}},
                    {Loop::kInner, Loop::kOuter}}}};
  StatusOr<WindowResult> r = AnalyzeWindow(w, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->constraints.size(), 2u);
  const StableSetInG0& inner = r->constraints[0].set;
  ASSERT_EQ(inner.intervals.size(), 1u);
  ASSERT_TRUE(inner.intervals[0].to.has_value());
  EXPECT_EQ(inner.intervals[0].to->value.ToDouble(), 10.0);
  EXPECT_EQ(inner.intervals[0].to->conditions.at(0).kind, BoundaryCondition::Kind::kGainAtInfinity);
  for (double g0 : {1.0, 5.0, 9.9}) {
    double peak = 0;
    for (int i = 0; i <= 20000; ++i) {
      const double omega = std::pow(10.0, -3.0 + 9.0 * i / 20000.0);
      const std::complex<double> s(0, omega);
      peak = std::max(peak, std::abs(g0 * (s * s + 8.0 * s + 20.0) / ((s + g0) * (s + 9.0))));
    }
    EXPECT_LT(peak, 10) << g0;
  }
  EXPECT_TRUE(r->constraints[1].set.empty());
  EXPECT_NE(r->constraints[1].note.find("improper"), std::string::npos) << r->constraints[1].note;
}

TEST(AnalyzeWindowTest, RefusesMeaninglessConstraints) {
  const auto refusal = [](WindowConstraint c) {
    return AnalyzeWindow({testing::PaperProblem(), {std::move(c)}}, {}).status();
  };
  const Status improper = refusal(Unmodelled(Descending({1, 0, 0}), Descending({1, 600}), {Loop::kInner}));
  EXPECT_EQ(improper.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(improper.field(), "unstructured.weight");
  const Status unstable = refusal(Unmodelled(Descending({2, 120}), Descending({1, -600}), {Loop::kInner}));
  EXPECT_EQ(unstable.field(), "unstructured.weight.denominator");
  EXPECT_NE(unstable.message().find("not Hurwitz"), std::string::npos);
  const Status common = refusal(Unmodelled(Descending({1, 600}), Descending({1, 600}), {Loop::kInner}));
  EXPECT_EQ(common.field(), "unstructured.weight");
  EXPECT_NE(common.message().find("share the factor"), std::string::npos);
  EXPECT_EQ(refusal({SensitivityPeak{0}, {Loop::kInner}}).field(), "sensitivity_peak.limit");
  EXPECT_EQ(refusal({SensitivityPeak{2}, {}}).field(), "sensitivity_peak.loops");
  EXPECT_EQ(refusal({SensitivityPeak{2}, {Loop::kOuter, Loop::kOuter}}).field(), "sensitivity_peak.loops[0]");
  AnalysisOptions numeric;
  numeric.method = Method::kNumeric;
  EXPECT_EQ(AnalyzeWindow({testing::PaperProblem(), {}}, numeric).status().code(), StatusCode::kUnsupported);
}

}  // namespace
}  // namespace dob
