// Adaptive sampling of a plane curve t ↦ (x(t), y(t)) for plots: Mikhailov curves p(jω),
// Tsypkin–Polyak Z(ω) curves, a margin against g0. NUMERIC plot data (doubles), never evidence.
//
// Where the points go: a coarse grid (a quarter of the budget, linear or geometric in t) first;
// then the segment with the largest score is bisected (at the midpoint in t, or in log t) until the
// budget is spent. The score of a segment between consecutive samples is
//   min((chord / extent) · max(turning angle at its ends, 0.05 rad), 64·Δt/T)   — shape,
//   + Δt/T  when x or y changes sign between its ends (a quadrant change),
//   + 1e-3·Δt/T  (so that every segment is eventually refined),
// where the turning angle at a sample is the angle between its two chords and T is the whole t
// range (in log t when log_spacing). The shape term is, up to a constant, how far the polyline may
// stray from the curve: a sharp corner is refined until its chords are short, not forever, and a
// long chord is split even where the curve is straight. The quadrant term places the axis
// crossings that the Mikhailov criterion counts to about 1e-3·T with a few hundred points.
//
// Scale: extent is the diagonal of the box between the 5th and 95th percentiles of the coarse
// samples' x and y, so that one spike does not flatten the rest. A sample farther than 10 extents
// outside that box is out of view: a segment with one end out of view (or not finite) scores Δt/T
// (this locates where the curve leaves the view, like a crossing), one with both ends out of view
// only the uniform term. Near a pole the curve's visible arc length is long, so it still draws many
// points there. For a curve spanning decades in size (|p(jω)| grows like ω^n) sample a compressed
// curve, e.g. p/(1 + |p|), so that the part near the origin is not starved.
#pragma once

#include <functional>
#include <utility>
#include <vector>

namespace dob {

struct CurvePoint {
  double t = 0;
  double x = 0;
  double y = 0;
};

// Samples f over [t_lo, t_hi] with at most `budget` evaluations of f; returns the finite samples
// sorted by increasing t, both endpoints included when f is finite there.
//
// Inputs: budget ≥ 2; t_lo < t_hi, both finite; log_spacing requires t_lo > 0 (geometric grid and
// midpoints √(t_a·t_b)). f must be callable with any t in [t_lo, t_hi] and must not throw.
// Non-finite values: a sample where x or y is not finite is dropped from the result (and counted in
// *dropped when given); the segments next to it are refined like a quadrant change, which locates
// the edge of the region where f is finite. So the result can hold fewer than `budget` points,
// never more; with a finite f it holds exactly `budget` unless the segments get too narrow.
// Failure: invalid inputs (as above) give an empty result. Segments narrower than about 1e-13·T
// are not split, so a budget far beyond what the curve needs may be left partly unspent.
// Cost: `budget` evaluations of f plus O(budget·log budget) for the priority queue.
std::vector<CurvePoint> SampleCurve(const std::function<std::pair<double, double>(double)>& f, double t_lo,
                                    double t_hi, int budget, bool log_spacing, int* dropped = nullptr);

}  // namespace dob
