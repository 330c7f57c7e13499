// Tests of solvers/numeric/plots.h on the paper's interval case: the curves' shapes follow from the
// theory (Mikhailov's quadrant order for a Hurwitz member, Z(ω) outside the unit square above
// g_lower, ρ crossing 1 at g_lower and capped by 41/39 and 46/39 — docs/ARCHITECTURE.md §3), never from the
// program's own numbers.
#include "solvers/numeric/plots.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/solvers/reference.h"
#include "tests/solvers/test_support.h"

namespace dob {
namespace {

int Quadrant(double x, double y) { return x > 0 ? (y >= 0 ? 1 : 4) : (y > 0 ? 2 : 3); }

// The quadrants a sampled curve visits, in order, without repeats (points on an axis skipped).
std::vector<int> QuadrantSequence(const PlotCurve& c) {
  std::vector<int> seq;
  for (const auto& p : c.points) {
    if (p.x == 0 || p.y == 0) continue;
    const int q = Quadrant(p.x, p.y);
    if (seq.empty() || seq.back() != q) seq.push_back(q);
  }
  return seq;
}

PlotData PaperPlots(const std::vector<double>& at_g0, int budget = 160) {
  const AnalysisResult r = testing::AnalyzeOk(testing::PaperProblem());
  PlotOptions o;
  o.point_budget = budget;
  o.at_g0 = at_g0;
  EXPECT_TRUE(o.Validate().ok());
  return MakePlots(r, o).value();
}

TEST(PlotsTest, CurvesWithinTheBudgetAndSorted) {
  const PlotData p = PaperPlots({40}, 60);
  // Two loops × (g_lower, 40): four Mikhailov and four Z curves; one margin curve per loop.
  EXPECT_EQ(p.mikhailov.size(), 4u);
  EXPECT_EQ(p.z.size(), 4u);
  EXPECT_EQ(p.margin.size(), 2u);
  for (const auto* list : {&p.mikhailov, &p.z, &p.margin}) {
    for (const PlotCurve& c : *list) {
      EXPECT_LE(static_cast<int>(c.points.size()), 60) << c.kind;
      EXPECT_GE(c.points.size(), 10u) << c.kind;
      for (size_t i = 1; i < c.points.size(); ++i) EXPECT_LT(c.points[i - 1].t, c.points[i].t) << c.kind;
    }
  }
}

// Above g_lower the limiting Kharitonov polynomial is Hurwitz of degree n, so its Mikhailov
// curve starts on the positive real axis and turns counterclockwise through n quadrants in
// order 1, 2, 3, 4, 1, … (Theorem 3.1). Inner n = 3 (1, 2, 3), outer n = 4 (1, 2, 3, 4).
TEST(PlotsTest, MikhailovCurveAboveTheBoundTurnsThroughNQuadrants) {
  const PlotData p = PaperPlots({40});
  int checked = 0;
  for (const PlotCurve& c : p.mikhailov) {
    if (c.g0 != 40) continue;
    const std::vector<int> seq = QuadrantSequence(c);
    const int n = c.loop == Loop::kInner ? 3 : 4;
    std::vector<int> expected;
    for (int k = 0; k < n; ++k) expected.push_back(k % 4 + 1);
    EXPECT_EQ(seq, expected) << LoopName(c.loop);
    EXPECT_GT(c.points.front().x, 0);  // p(0) > 0
    EXPECT_EQ(c.points.front().t, 0);
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

// At g_lower the limiting polynomial has a root pair on the axis: its curve passes through 0
// (drawn exactly there: the zeros of Re and Im are forced sample points).
TEST(PlotsTest, MikhailovCurveAtTheBoundTouchesTheOrigin) {
  const PlotData p = PaperPlots({});
  ASSERT_EQ(p.mikhailov.size(), 2u);
  for (const PlotCurve& c : p.mikhailov) {
    double closest = 1;
    for (const auto& q : c.points) closest = std::min(closest, std::hypot(q.x, q.y));
    EXPECT_LT(closest, 1e-2) << LoopName(c.loop);
  }
}

// Tsypkin–Polyak (Theorem 3.5): above g_lower the margin is > 1, so Z(ω) stays outside the
// square max(|x|, |y|) ≤ 1; at g_lower it touches the square's boundary (ρ = 1).
TEST(PlotsTest, TsypkinPolyakCurveLeavesTheUnitSquareAboveTheBound) {
  const PlotData p = PaperPlots({40});
  for (const PlotCurve& c : p.z) {
    EXPECT_EQ(c.kind, "tsypkin_polyak");
    double least = INFINITY;
    for (const auto& q : c.points) least = std::min(least, std::max(std::abs(q.x), std::abs(q.y)));
    if (c.g0 == 40) {
      EXPECT_GT(least, 1) << LoopName(c.loop);
    } else {
      EXPECT_NEAR(least, 1, 0.05) << LoopName(c.loop);  // sampled near the touching ω
    }
  }
}

// ρ(g0) crosses 1 at g_lower and saturates at the degree-drop caps 41/39 (inner) and 46/39
// (outer) for large g0.
TEST(PlotsTest, MarginCurveCrossesOneAtTheBoundAndSaturates) {
  const PlotData p = PaperPlots({});
  ASSERT_EQ(p.margin.size(), 2u);
  for (const PlotCurve& c : p.margin) {
    const double bound = c.loop == Loop::kInner ? testing::PaperInnerGLower() : testing::PaperOuterGLower();
    const double cap = c.loop == Loop::kInner ? 41.0 / 39 : 46.0 / 39;
    for (size_t i = 1; i < c.points.size(); ++i) {
      const auto& a = c.points[i - 1];
      const auto& b = c.points[i];
      if (b.t > bound && a.t < bound) {
        EXPECT_LT(a.y, 1);
        EXPECT_GT(b.y, 1);
      }
      if (a.t > 10 * bound) {
        EXPECT_NEAR(a.y, cap, 1e-9);
      }
      EXPECT_EQ(a.x, a.t);
    }
  }
}

TEST(PlotsTest, BudgetIsValidated) {
  PlotOptions o;
  o.point_budget = 4;
  EXPECT_EQ(o.Validate().code(), StatusCode::kInvalidArgument);
  o.point_budget = 3000;
  EXPECT_EQ(o.Validate().field(), "plots.points");
}

}  // namespace
}  // namespace dob
