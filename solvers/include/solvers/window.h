// The bandwidth window (docs/window.md): the DOb bandwidths g0 that are robustly stable against
// the parametric box (Analyze, the g-lower answer) and meet every frequency-domain constraint.
//
// Each constraint is decided exactly for each loop it names: its own set is the nominal loop's
// internal-stability set (the loop's characteristic polynomial at G = Gn, through Analyze) met
// with the set of its gain bound (solvers/exact/gain_bound_set.h). The window is the
// intersection of the box's robustly stable set and every constraint's set. Each constraint holds
// for its own uncertainty description (the box with Δ = 0; Δ at the nominal plant): `joint` is
// false, and the summary says so.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/window_problem.h"
#include "solvers/analyze.h"

namespace dob {

struct WindowProblem {
  DobProblem problem;                         // the box, as for g_lower
  std::vector<WindowConstraint> constraints;  // at most 16
};

// One constraint on one loop.
struct ConstraintSet {
  std::string field;  // "unstructured", "performance", "robust_performance", "noise", "sensitivity_peak"
  std::string name;   // ConstraintName
  Loop loop = Loop::kInner;
  StableSetInG0 set;  // its own set: internal stability at Δ = 0 and the gain bound
  bool exact = true;
  std::string note;   // why the set is empty for every g0 when that is structural (an improper F)
};

struct WindowResult {
  AnalysisResult box;                     // the g-lower analysis of the parametric box
  std::vector<ConstraintSet> constraints;  // in request order, each constraint's loops in order
  StableSetInG0 window;                   // the box's set met with every constraint's set
  bool exact = true;                      // every part exact (a subset of the true window otherwise)
  bool joint = false;                     // constraints hold for their own descriptions only
  double elapsed_ms = 0;

  // The window's last interval: the one with the largest finite upper end, or the unbounded one
  // when no constraint bounds g0 from above. nullptr for an empty window. Points into `window`.
  const G0Interval* Recommended() const;

  // One line: "use g0 in (a, b) rad/s", or "no g0 meets every constraint: …" naming the
  // constraints that conflict.
  std::string Summary() const;
};

// `options` as for Analyze; its method must be exact (auto, kharitonov or edge): the window is
// exact or a labelled subset, never numeric. InvalidArgument for a constraint
// ValidateWindowConstraint refuses (fields by domain path), LimitExceeded above 16 constraints,
// Unsupported for the numeric method; Analyze's failures; DeadlineExceeded within one step of
// the deadline. Cost: Analyze of the box, one of the nominal loop, and one gain-bound set per
// constraint and loop.
StatusOr<WindowResult> AnalyzeWindow(const WindowProblem& problem, const AnalysisOptions& options);

}  // namespace dob
