// The paper's "minimum g0 satisfying eq. 3.24" as a constrained optimisation problem, solved by
// NLopt (global then local) and by Ipopt (interior point) as two independent cross-checks of
// the root-found numeric g_lower (margin.h).
//
// Problem, in t = ln g0 (bandwidths span decades): minimise t subject to ρ(e^t) − 1 ≥ 0 on
// [ln unstable_below, ln g0_max], where ρ is the robustness margin (ρ > 1 ⇔ robustly stable,
// which is what eq. 3.24's interlacing conditions on every Kharitonov polynomial say for an
// interval family) and unstable_below is a scanned bandwidth where ρ ≤ 1. Every g0 between it
// and g_lower is unstable, so the constrained minimum is g_lower; without that lower end the
// minimum would be the bottom of a low stable window such as the paper's (0, 0.296), which is
// not a usable bandwidth. Numeric (double); results say so.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/deadline.h"
#include "solvers/numeric/margin.h"

namespace dob {

struct MinG0Result {
  std::string solver;         // "nlopt:GN_ISRES+LN_COBYLA" or "ipopt:3.11.9"
  std::optional<double> g0;   // the least feasible g0 found; nullopt when none was feasible
  int evaluations = 0;        // margin evaluations
  bool converged = false;
  std::string message;        // how the run ended (the solver's own status included)
};

struct MinG0Options {
  unsigned seed = 1;          // NLopt's global stage (reproducible)
  int max_evaluations = 400;  // per solver
  // When both runs must stop (base/deadline.h), the waits for the libraries' locks
  // included: the request's deadline. Never() by default.
  Deadline deadline = Deadline::Never();
};

// Runs both solvers on the problem above. Requires bound.g_lower > 0 and bound.unstable_below
// (InvalidArgument otherwise: there is nothing to cross-check). DeadlineExceeded when the
// deadline passes (or is cancelled) before or during either run: a run it cut short is no
// cross-check. Cost: up to 2·max_evaluations margin evaluations; Ipopt runs behind its
// process-wide lock.
StatusOr<std::vector<MinG0Result>> MinimumStableG0(const PreparedMargin& family, const NumericBound& bound,
                                                   const NumericBoundOptions& numeric, const MinG0Options& options = {});

}  // namespace dob
