#include "solvers/numeric/min_g0.h"

#include <cmath>

#include "solvers/numeric/optimize.h"

namespace dob {

StatusOr<std::vector<MinG0Result>> MinimumStableG0(const PreparedMargin& family, const NumericBound& bound,
                                                   const NumericBoundOptions& numeric, const MinG0Options& options) {
  if (!bound.g_lower || *bound.g_lower <= 0 || !bound.unstable_below) {
    return InvalidArgument("the minimum-g0 cross-check needs a positive numeric g_lower with an unstable bandwidth below it");
  }
  int evaluations = 0;
  BoxProblem problem;
  problem.lo = {std::log(*bound.unstable_below)};
  problem.hi = {std::log(numeric.g0_max)};
  problem.start = problem.hi;  // a feasible start: Ipopt walks down to the boundary
  problem.objective = [](const std::vector<double>& t) { return t[0]; };
  problem.constraints = {[&](const std::vector<double>& t) {
    ++evaluations;
    const Margin m = RobustnessMargin(family, std::exp(t[0]), numeric.margin);
    return (m.value ? std::min(*m.value, 1e6) : 1e6) - 1;
  }};
  OptimizerOptions o;
  o.seed = options.seed;
  o.max_evaluations = options.max_evaluations;
  o.deadline = options.deadline;
  o.x_tolerance = 1e-13;
  o.feasibility_tolerance = 0;  // feasible means ρ ≥ 1 exactly as computed
  std::vector<MinG0Result> out;
  for (bool ipopt : {false, true}) {
    evaluations = 0;
    StatusOr<OptimumResult> r = ipopt ? MinimizeIpopt(problem, o) : MinimizeNlopt(problem, o);
    if (!r.ok()) return r.status();
    DOB_RETURN_IF_ERROR(options.deadline.Check(ipopt ? "the Ipopt cross-check" : "the NLopt cross-check"));
    MinG0Result m;
    m.solver = r->solver;
    if (r->feasible) m.g0 = std::exp(r->x[0]);
    m.evaluations = evaluations;
    m.converged = r->converged;
    m.message = r->message;
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace dob
