// Numeric minimisation over a box: the NLopt and Ipopt adapters of the numeric path.
//
// The numeric path needs two kinds of search, both written as one problem type here:
//   (a) the least g0 that satisfies the stability conditions: 1-D, minimise g0 subject to
//       c(g0) >= 0 (a stability measure, positive when stable);
//   (b) the worst case over a parameter box: n-D, minimise a stability measure, no constraints.
// Problem: minimise f(x) over lo <= x <= hi subject to c_j(x) >= 0 for every j.
//
// Conventions.
// - Everything is double precision: results are numeric (`exact` is always false), a local or
//   sampled optimum, never a proof. Callers that need a verdict re-check the point exactly.
// - Callbacks are derivative-free black boxes. Where a method needs derivatives (Ipopt) they
//   are central finite differences with a step scaled to the box (see MinimizeIpopt).
// - Callbacks only ever see points inside the box (a solver's iterate that strays outside by
//   rounding or by Ipopt's bound relaxation is clamped first), with the full dimension: a
//   variable with lo == hi is fixed, taken out of the solver's view and passed back at lo.
// - One evaluation = the objective and every constraint at one point (a one-point cache
//   serves the solvers' separate calls for f and each c_j at the same x). A non-finite
//   objective counts as +∞, a non-finite constraint as violated by +∞.
// - The returned point is the best one evaluated (the "incumbent"): any point with
//   max_violation <= feasibility_tolerance beats every point above it; among feasible points
//   the lower objective wins, among infeasible ones the lower violation. So `value` and
//   `max_violation` are the callbacks' own values at `x`, never a solver's estimate.
// - Answers are results: "no feasible point found" is feasible = false, "stopped at the
//   budget or the deadline" is converged = false. A Status is only for "could not run":
//   invalid input (InvalidArgument), the deadline passing (or the request being cancelled)
//   before the solve could start (DeadlineExceeded), a callback that threw or a library fault
//   (Internal). No exception leaves these functions.
// - Thread safety: both functions may be called from any thread, but each library run is
//   serialised behind a process-wide lock, one per library (see each function), so
//   concurrent calls queue. The wait is bounded by options.deadline: it gives up at its time
//   point, and within about 20 ms of a cancellation (the wait is in slices that look at the
//   flag). Callbacks run on the calling thread, under that lock: they must not call back into
//   MinimizeNlopt / MinimizeIpopt.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "base/deadline.h"
#include "base/status.h"

namespace dob {

using BoxFunction = std::function<double(const std::vector<double>& x)>;

struct BoxProblem {
  std::vector<double> lo, hi;  // same size n >= 1, finite, lo[i] <= hi[i]
  std::vector<double> start;   // empty (→ box centre) or size n, inside the box
  BoxFunction objective;       // minimised; required
  std::vector<BoxFunction> constraints;  // each c(x) >= 0 required; none may be empty
};

struct OptimizerOptions {
  unsigned seed = 1;              // NLopt's global stage; the same seed gives the same x
  int max_evaluations = 2000;     // evaluation budget (> 0); may be overrun by one Ipopt iteration
  double x_tolerance = 1e-10;     // NLopt's local stop: steps below x_tolerance·(hi_i − lo_i); > 0
  double feasibility_tolerance = 1e-9;  // c_j(x) >= −feasibility_tolerance counts as met; >= 0
  // When the call must stop (base/deadline.h), the wait for the library's lock included:
  // the request's own deadline, so a cancelled request stops here too. Never() by default.
  Deadline deadline = Deadline::Never();
  Status Validate() const;
};

struct OptimumResult {
  std::string solver;          // "nlopt:GN_ISRES+LN_COBYLA", "nlopt:GN_ISRES+LN_BOBYQA", "ipopt:3.11.9"
  bool exact = false;          // always false: floating point, numeric path
  bool feasible = false;       // max_violation <= feasibility_tolerance
  std::vector<double> x;       // the incumbent (full dimension, inside the box)
  double value = 0;            // objective at x (+∞ if it was not finite)
  double max_violation = 0;    // max(0, −c_j(x)) over j; 0 without constraints
  int evaluations = 0;         // distinct points evaluated
  bool converged = false;      // the (final) local method met its tolerance
  std::string message;         // how the run ended, in words (solver's status included)
  // One line: "ipopt:3.11.9: feasible, f = 1.414… at x = (1.414…), 27 evaluations, converged
  // (Solve_Succeeded) [numeric]".
  std::string Summary() const;
};

// Global then local: GN_ISRES (stochastic evolution strategy, handles inequality constraints
// natively, seeded with options.seed) on about half the budget, then a derivative-free local
// polish from the incumbent on the rest: LN_COBYLA when there are constraints, LN_BOBYQA
// (quadratic models, much faster on smooth valleys) when there are none; both with
// xtol_abs = x_tolerance·(hi_i − lo_i) and a first step of 5 % of the box. GN_DIRECT_L is not
// used: it refuses nonlinear constraints unless wrapped in AUGLAG.
// Reproducibility: NLopt's random generator is library state (global, or thread-local
// depending on how NLopt was built), so every run holds one process-wide mutex from
// nlopt::srand(seed) to its end; the same problem and options then give bit-identical x
// whatever runs concurrently. The cost is that NLopt runs queue behind each other.
// Deadline: NLopt's set_maxtime (deadline.SecondsLeft()) per stage plus deadline.expired() at
// every evaluation, which also sees a cancellation.
// Cost: at most max_evaluations evaluations plus O(n) work each.
StatusOr<OptimumResult> MinimizeNlopt(const BoxProblem& problem, const OptimizerOptions& options);

// Interior point (Ipopt 3.11), a local method from `start` (box centre by default): L-BFGS
// Hessian approximation, dense finite-difference gradient and Jacobian, tol 1e-10
// (acceptable_tol 1e-8), adaptive barrier update, max_iter from the budget
// (max_evaluations / (2n + 2), at least 10); constr_viol_tol and bound_relax_factor are kept
// below feasibility_tolerance so Ipopt's answer is feasible in our sense. No ipopt.opt file is
// read: the options are exactly these. Derivatives: central differences
// with step h_i = ∛ε·max(|x_i|, 10⁻³·(hi_i − lo_i)) capped at (hi_i − lo_i)/4, one-sided
// second order (3-point) where x_i ± h_i would leave the box, so no probe leaves it.
// Converged means Ipopt reported Solve_Succeeded or Solved_To_Acceptable_Level; the statuses
// that mean Ipopt could not run (Invalid_Option, Invalid_Problem_Definition, the exception and
// memory ones, Internal_Error) are an Internal Status; every other one is a result, named in
// `message` (e.g. Infeasible_Problem_Detected with feasible = false).
// Concurrency: Ipopt 3.11 is not safe to run concurrently (docs/ARCHITECTURE.md §6), so the whole
// lifetime of each solve (create the IpoptApplication → Initialize → OptimizeTNLP → destroy)
// runs behind ONE process-wide mutex. Concurrent calls are correct but sequential.
// Deadline and budget: deadline.expired() once per Ipopt iteration (intermediate callback),
// plus max_cpu_time = deadline.SecondsLeft() as a backstop (Ipopt measures the process's CPU
// time, all threads, so under load it may stop before the wall deadline).
// Cost: at most about max_evaluations evaluations, plus Ipopt's O(n·m + n²) linear algebra.
StatusOr<OptimumResult> MinimizeIpopt(const BoxProblem& problem, const OptimizerOptions& options);

}  // namespace dob
