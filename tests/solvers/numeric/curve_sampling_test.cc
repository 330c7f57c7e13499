// Adaptive curve sampling (solvers/numeric/curve_sampling.h): the budget, the order and the endpoints are
// contracts; where the points go is checked on curves whose geometry is known in closed form (a
// circle, a corner at a chosen t, an axis crossing at a chosen t, a function undefined below a
// chosen t).
#include "solvers/numeric/curve_sampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dob {
namespace {

using Curve = std::function<std::pair<double, double>(double)>;

void ExpectSortedWithin(const std::vector<CurvePoint>& p, double lo, double hi) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p[i].t, lo);
    EXPECT_LE(p[i].t, hi);
    if (i > 0) {
      EXPECT_LT(p[i - 1].t, p[i].t) << i;
    }
  }
}

std::size_t CountIn(const std::vector<CurvePoint>& p, double lo, double hi) {
  return static_cast<std::size_t>(
      std::count_if(p.begin(), p.end(), [&](const CurvePoint& q) { return q.t >= lo && q.t <= hi; }));
}

TEST(CurveSamplingTest, BudgetOrderAndEndpoints) {
  const Curve parabola = [](double t) { return std::make_pair(t, t * t); };
  for (int budget : {2, 3, 4, 5, 7, 10, 57, 200, 1000}) {
    const std::vector<CurvePoint> p = SampleCurve(parabola, -1, 2, budget, false);
    EXPECT_EQ(static_cast<int>(p.size()), budget) << "a smooth finite curve uses the whole budget";
    ASSERT_GE(p.size(), 2u);
    EXPECT_EQ(p.front().t, -1);
    EXPECT_EQ(p.back().t, 2);
    ExpectSortedWithin(p, -1, 2);
    for (const CurvePoint& q : p) {
      EXPECT_EQ(q.x, q.t);
      EXPECT_EQ(q.y, q.t * q.t);
    }
  }
}

TEST(CurveSamplingTest, EvaluationsNeverExceedTheBudget) {
  int calls = 0;
  const Curve counted = [&](double t) {
    ++calls;
    return std::make_pair(std::cos(3 * t), std::sin(5 * t));
  };
  const std::vector<CurvePoint> p = SampleCurve(counted, 0, 10, 150, false);
  EXPECT_EQ(calls, 150);
  EXPECT_EQ(p.size(), 150u);
}

TEST(CurveSamplingTest, CircleIsSampledRoughlyUniformly) {
  // Unit speed, constant curvature: the gaps in t stay within a factor of two of each other
  // (bisection makes them halves of the coarse spacing), apart from the few finer ones that
  // place the four axis crossings.
  const Curve circle = [](double t) { return std::make_pair(std::cos(t), std::sin(t)); };
  const int budget = 200;
  const std::vector<CurvePoint> p = SampleCurve(circle, 0, 2 * M_PI, budget, false);
  ASSERT_EQ(static_cast<int>(p.size()), budget);
  std::vector<double> gaps;
  for (std::size_t i = 1; i < p.size(); ++i) gaps.push_back(p[i].t - p[i - 1].t);
  const double mean = 2 * M_PI / (budget - 1);
  EXPECT_LE(*std::max_element(gaps.begin(), gaps.end()), 2.1 * mean);
  const auto near_mean = std::count_if(gaps.begin(), gaps.end(), [&](double g) { return g >= 0.4 * mean; });
  EXPECT_GE(near_mean, static_cast<long>(0.85 * static_cast<double>(gaps.size())));
  for (int octant = 0; octant < 8; ++octant) {
    const std::size_t n = CountIn(p, octant * M_PI / 4, (octant + 1) * M_PI / 4);
    EXPECT_GE(n, 0.7 * budget / 8) << octant;
    EXPECT_LE(n, 1.4 * budget / 8) << octant;
  }

  // Off the axes (no quadrant changes) the spacing is uniform up to the factor two of bisection.
  const Curve shifted = [](double t) { return std::make_pair(3 + std::cos(t), 3 + std::sin(t)); };
  const std::vector<CurvePoint> q = SampleCurve(shifted, 0, 2 * M_PI, budget, false);
  double lo = 1e9, hi = 0;
  for (std::size_t i = 1; i < q.size(); ++i) {
    lo = std::min(lo, q[i].t - q[i - 1].t);
    hi = std::max(hi, q[i].t - q[i - 1].t);
  }
  EXPECT_LE(hi, 2.0001 * lo);
}

TEST(CurveSamplingTest, SharpCornerAttractsPoints) {
  // A right-angle corner at t = 0.37 (kept off the axes and off the coarse grid); elsewhere straight.
  const Curve corner = [](double t) { return std::make_pair(2 + t, 2 + std::fabs(t - 0.37)); };
  const std::vector<CurvePoint> p = SampleCurve(corner, -1, 1, 200, false);
  ASSERT_EQ(p.size(), 200u);
  // Equal windows in t: around the corner, and on a straight stretch.
  const std::size_t at_corner = CountIn(p, 0.36, 0.38);
  const std::size_t straight = CountIn(p, -0.61, -0.59);
  EXPECT_GE(at_corner, 3 * std::max<std::size_t>(straight, 1)) << at_corner << " vs " << straight;
  EXPECT_GT(CountIn(p, 0.32, 0.42), CountIn(p, -0.65, -0.55));
  // The corner itself is bracketed closely.
  double below = -1, above = 1;
  for (const CurvePoint& q : p) {
    if (q.t <= 0.37) below = std::max(below, q.t);
    if (q.t >= 0.37) above = std::min(above, q.t);
  }
  EXPECT_LT(above - below, 1e-3);
}

// The samples on either side of the first sign change of x; a sample with x == 0 exactly counts
// as both ends (the crossing is then hit, not bracketed).
std::pair<double, double> CrossingBracket(const std::vector<CurvePoint>& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].x == 0) return {p[i].t, p[i].t};
    if (i > 0 && (p[i - 1].x > 0) != (p[i].x > 0)) return {p[i - 1].t, p[i].t};
  }
  return {-INFINITY, INFINITY};
}

TEST(CurveSamplingTest, QuadrantChangeIsBracketedClosely) {
  // (1 − t², t): x changes sign at t = 1. On [0, 2.1] no bisection point is exactly 1.
  const Curve f = [](double t) { return std::make_pair(1 - t * t, t); };
  for (double hi : {2.0, 2.1, 3.7}) {
    const std::vector<CurvePoint> p = SampleCurve(f, 0, hi, 200, false);
    ASSERT_EQ(p.size(), 200u);
    const auto [before, after] = CrossingBracket(p);
    EXPECT_LE(before, 1) << hi;
    EXPECT_GE(after, 1) << hi;
    EXPECT_LT(after - before, 1e-2) << hi;
  }
}

TEST(CurveSamplingTest, LogSpacingOverDecades) {
  // A straight line at unit speed in log t, off the axes: the samples are geometric, endpoints exact.
  const Curve f = [](double t) { return std::make_pair(5 + std::log10(t), 10 + std::log10(t)); };
  const std::vector<CurvePoint> p = SampleCurve(f, 1e-3, 1e4, 120, true);
  ASSERT_EQ(p.size(), 120u);
  EXPECT_EQ(p.front().t, 1e-3);
  EXPECT_EQ(p.back().t, 1e4);
  ExpectSortedWithin(p, 1e-3, 1e4);
  double lo = 1e9, hi = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double ratio = std::log(p[i].t / p[i - 1].t);
    lo = std::min(lo, ratio);
    hi = std::max(hi, ratio);
  }
  EXPECT_LE(hi, 2.0001 * lo);
  EXPECT_LE(hi, 2 * std::log(1e7) / 119);
}

TEST(CurveSamplingTest, NonFiniteValuesAreDroppedAndTheirEdgeLocated) {
  // Undefined (NaN) below t = 0.3, and a pole at t = 0.8 that the grid may hit.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Curve f = [&](double t) {
    if (t < 0.3) return std::make_pair(nan, nan);
    return std::make_pair(t, 1 / (t - 0.8));
  };
  int dropped = -1;
  const std::vector<CurvePoint> p = SampleCurve(f, 0, 1, 100, false, &dropped);
  EXPECT_GT(dropped, 0);
  EXPECT_EQ(static_cast<int>(p.size()) + dropped, 100);
  for (const CurvePoint& q : p) {
    EXPECT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
    EXPECT_GE(q.t, 0.3);
  }
  ASSERT_FALSE(p.empty());
  EXPECT_LT(p.front().t - 0.3, 1e-2) << "the edge of the finite region is located";
  EXPECT_EQ(p.back().t, 1);
  ExpectSortedWithin(p, 0.3, 1);
}

TEST(CurveSamplingTest, NothingFiniteGivesNothing) {
  const Curve f = [](double) { return std::make_pair(INFINITY, 0.0); };
  int dropped = 0;
  EXPECT_TRUE(SampleCurve(f, 0, 1, 50, false, &dropped).empty());
  EXPECT_GT(dropped, 0);
  EXPECT_LE(dropped, 50);
}

TEST(CurveSamplingTest, ConstantCurveStillSpendsTheBudgetEvenly) {
  const Curve f = [](double) { return std::make_pair(1.0, -1.0); };
  const std::vector<CurvePoint> p = SampleCurve(f, 0, 1, 33, false);
  ASSERT_EQ(p.size(), 33u);
  ExpectSortedWithin(p, 0, 1);
}

TEST(CurveSamplingTest, InvalidInputsGiveAnEmptyResult) {
  const Curve f = [](double t) { return std::make_pair(t, t); };
  EXPECT_TRUE(SampleCurve(f, 0, 1, 1, false).empty());
  EXPECT_TRUE(SampleCurve(f, 0, 1, 0, false).empty());
  EXPECT_TRUE(SampleCurve(f, 1, 1, 10, false).empty());
  EXPECT_TRUE(SampleCurve(f, 2, 1, 10, false).empty());
  EXPECT_TRUE(SampleCurve(f, 0, 1, 10, true).empty());   // log spacing needs t_lo > 0
  EXPECT_TRUE(SampleCurve(f, -1, 1, 10, true).empty());
  EXPECT_TRUE(SampleCurve(f, std::nan(""), 1, 10, false).empty());
  EXPECT_TRUE(SampleCurve(f, 0, INFINITY, 10, false).empty());
  EXPECT_TRUE(SampleCurve(nullptr, 0, 1, 10, false).empty());
}

TEST(CurveSamplingTest, MikhailovCurveCrossingsAreBracketed) {
  // p(s) = (s+1)(s+2)(s+3): Re p(jω) = 6 − 6ω² vanishes at ω = 1, Im p(jω) = 11ω − ω³ at √11.
  // Sampled as a dashboard would, on a log ω grid.
  const Curve f = [](double w) { return std::make_pair(6 - 6 * w * w, 11 * w - w * w * w); };
  const std::vector<CurvePoint> p = SampleCurve(f, 1e-2, 1e2, 300, true);
  ASSERT_EQ(p.size(), 300u);
  auto bracket = [&](double root, bool use_x) {
    for (std::size_t i = 1; i < p.size(); ++i) {
      const double a = use_x ? p[i - 1].x : p[i - 1].y, b = use_x ? p[i].x : p[i].y;
      if ((a > 0) != (b > 0)) {
        EXPECT_LE(p[i - 1].t, root);
        EXPECT_GE(p[i].t, root);
        return p[i].t / p[i - 1].t;
      }
    }
    ADD_FAILURE() << "no sign change near " << root;
    return 0.0;
  };
  EXPECT_LT(bracket(1, true), 1.01);
  EXPECT_LT(bracket(std::sqrt(11.0), false), 1.01);
}

}  // namespace
}  // namespace dob
