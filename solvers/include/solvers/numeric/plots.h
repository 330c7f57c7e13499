// Plot data for dashboards (issue 4; dissertation Fig. 3-7 and 3-8): Mikhailov curves of the
// limiting polynomials, Tsypkin–Polyak Z(ω) / zero-exclusion radius curves, the margin ρ against
// g0. NUMERIC (doubles), drawn for looking at, never evidence; the verdicts are elsewhere.
//
// Every curve is sampled adaptively (curve_sampling.h: dense where it turns or changes quadrant)
// within `point_budget` points, and is plain columns t, x, y:
// - mikhailov: t = ω, (x, y) = p(jω)/(1 + |p(jω)|) — compressed so the part near the origin,
//   where the quadrants are counted, is visible; the argument (and so every quadrant) is p's. One
//   curve per loop at g_lower for the member that limits it (the Kharitonov polynomial, vertex or
//   edge point named by the boundary's first condition; the midpoint member for numeric
//   results), and one per loop at each requested g0 for the same member. ω = 0 comes first.
// - z: interval loops: t = ω, (x, y) = Z(ω) = (U/S, V/T) (eq. 3.31; robustly stable iff the curve
//   stays out of the square |x|, |y| ≤ 1 and turns through n quadrants); affine loops: t = ω,
//   (x, y) = (ω, r*(ω)) (the zero-exclusion radius, > 1 for every ω iff robustly stable). At
//   g_lower and at each requested g0.
// - margin: t = x = g0, y = ρ(g0) over [min/10, max·10] of g_lower and the requested g0 (default
//   [0.01, 10⁴]); unbounded values are left out.
#pragma once

#include <string>
#include <vector>

#include "solvers/analyze.h"
#include "solvers/numeric/curve_sampling.h"

namespace dob {

struct PlotOptions {
  int point_budget = 160;     // per curve, 8 … 2000 (Validate)
  std::vector<double> at_g0;  // requested bandwidths (> 0), at most 10 are drawn
  Status Validate() const;
};

struct PlotCurve {
  Loop loop = Loop::kInner;
  std::string kind;    // "mikhailov", "tsypkin_polyak", "zero_exclusion_radius", "margin"
  std::string member;  // what is drawn, in words ("Kharitonov polynomial +-", "vertex (alpha0 = 12, …)")
  double g0 = 0;       // the bandwidth (0 for margin curves)
  std::vector<CurvePoint> points;
};

struct PlotData {
  std::vector<PlotCurve> mikhailov, z, margin;
};

// Plots for an analysis. Loops whose family is neither interval nor affine, or that are unstable
// for every g0 (a shared unstable factor), get no z or margin curve. Cost: about
// point_budget·(curves) polynomial evaluations plus point_budget margin evaluations per loop —
// up to a second at degree 40 and 2,000 points, so `deadline` (the request's) is looked at before
// every evaluation: DeadlineExceeded within one evaluation of its passing, no partial plots.
StatusOr<PlotData> MakePlots(const AnalysisResult& result, const PlotOptions& options,
                             const Deadline& deadline = Deadline::Never());

}  // namespace dob
