#include "solvers/numeric/optimize.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace dob {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One process-wide lock per library (see the header): NLopt for its random generator,
// Ipopt 3.11 because it is not safe to run concurrently at all.
std::timed_mutex nlopt_mutex;
std::timed_mutex ipopt_mutex;

std::string FormatDouble(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string FormatPoint(const std::vector<double>& x) {
  std::string s = "(";
  for (size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + FormatDouble(x[i]);
  return s + ")";
}

Status ValidateProblem(const BoxProblem& p) {
  const size_t n = p.lo.size();
  if (n == 0) return InvalidArgument("the box has no variables");
  if (p.hi.size() != n) return InvalidArgument("lo and hi have different sizes");
  if (!p.start.empty() && p.start.size() != n) return InvalidArgument("start has a different size from the box");
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(p.lo[i]) || !std::isfinite(p.hi[i])) {
      return InvalidArgument("the bounds of variable " + std::to_string(i) + " are not finite");
    }
    if (p.lo[i] > p.hi[i]) return InvalidArgument("lo > hi for variable " + std::to_string(i));
    if (!p.start.empty() && !(p.start[i] >= p.lo[i] && p.start[i] <= p.hi[i])) {
      return InvalidArgument("start lies outside the box in variable " + std::to_string(i));
    }
  }
  if (!p.objective) return InvalidArgument("the objective is empty");
  for (size_t j = 0; j < p.constraints.size(); ++j) {
    if (!p.constraints[j]) return InvalidArgument("constraint " + std::to_string(j) + " is empty");
  }
  return Status::Ok();
}

// The solvers see only the free variables (lo < hi); fixed ones are reinserted here. All
// problem-facing work goes through this class: evaluation, counting, the incumbent, the
// stop conditions (budget, deadline, a callback that threw).
class Evaluator {
 public:
  struct Point {
    std::vector<double> xr;  // reduced, as the solver passed it (cache key)
    double f = kInf;
    std::vector<double> c;
    double violation = 0;
  };

  Evaluator(const BoxProblem& p, const OptimizerOptions& o) : p_(p), o_(o) {
    for (size_t i = 0; i < p.lo.size(); ++i) {
      if (p.lo[i] < p.hi[i]) free_.push_back(static_cast<int>(i));
    }
    full_ = p.lo;  // fixed variables stay at lo (== hi)
    for (int i : free_) {
      lo_.push_back(p.lo[i]);
      hi_.push_back(p.hi[i]);
      start_.push_back(p.start.empty() ? 0.5 * (p.lo[i] + p.hi[i]) : p.start[i]);
    }
  }

  int n() const { return static_cast<int>(free_.size()); }
  int m() const { return static_cast<int>(p_.constraints.size()); }
  const std::vector<double>& lo() const { return lo_; }
  const std::vector<double>& hi() const { return hi_; }
  const std::vector<double>& start() const { return start_; }
  int evaluations() const { return evaluations_; }
  const std::string& error() const { return error_; }

  // Cached: the solvers ask for f and each c_j separately at the same x.
  const Point& Evaluate(const double* xr) {
    if (has_cache_ && std::equal(cache_.xr.begin(), cache_.xr.end(), xr)) return cache_;
    cache_ = Compute(xr);
    has_cache_ = true;
    return cache_;
  }
  // Uncached (finite-difference probes), so the iterate's entry survives.
  Point Probe(const double* xr) { return Compute(xr); }

  // Checks the stop conditions and latches the first that holds, so a run that ends on its
  // own is never reported as stopped by a clock read afterwards.
  bool ShouldStop() {
    if (stop_reason_) return true;
    if (!error_.empty()) {
      stop_reason_ = error_;
    } else if (evaluations_ >= o_.max_evaluations) {
      stop_reason_ = "evaluation budget of " + std::to_string(o_.max_evaluations) + " reached";
    } else if (o_.deadline.expired()) {
      stop_reason_ = o_.deadline.cancelled() ? "cancelled: the request's client went away" : "deadline reached";
    }
    return stop_reason_.has_value();
  }
  const std::optional<std::string>& stop_reason() const { return stop_reason_; }

  bool HasIncumbent() const { return has_best_; }
  const Point& incumbent() const { return best_; }

  std::vector<double> Full(const double* xr) const {
    std::vector<double> x = full_;
    for (size_t k = 0; k < free_.size(); ++k) x[free_[k]] = std::clamp(xr[k], lo_[k], hi_[k]);
    return x;
  }

  // Fills the result fields that come from the incumbent.
  void Fill(OptimumResult& r) const {
    r.evaluations = evaluations_;
    if (!has_best_) {
      r.x = Full(start_.data());
      r.value = kInf;
      r.max_violation = m() > 0 ? kInf : 0;
      r.feasible = false;
      return;
    }
    r.x = Full(best_.xr.data());
    r.value = best_.f;
    r.max_violation = best_.violation;
    r.feasible = best_.violation <= o_.feasibility_tolerance;
  }

 private:
  Point Compute(const double* xr) {
    Point pt;
    pt.xr.assign(xr, xr + free_.size());
    ++evaluations_;
    const std::vector<double> x = Full(xr);
    pt.c.assign(p_.constraints.size(), -kInf);
    try {
      const double f = p_.objective(x);
      pt.f = std::isfinite(f) ? f : kInf;
      for (size_t j = 0; j < p_.constraints.size(); ++j) {
        const double c = p_.constraints[j](x);
        pt.c[j] = std::isfinite(c) ? c : -kInf;
      }
    } catch (const std::exception& e) {
      Record(std::string("a callback threw at x = ") + FormatPoint(x) + ": " + e.what());
    } catch (...) {
      Record("a callback threw a non-standard exception at x = " + FormatPoint(x));
    }
    for (double c : pt.c) pt.violation = std::max(pt.violation, -c);
    if (error_.empty() && Better(pt)) {
      best_ = pt;
      has_best_ = true;
    }
    return pt;
  }

  bool Better(const Point& pt) const {
    if (!has_best_) return true;
    const bool feasible = pt.violation <= o_.feasibility_tolerance;
    const bool best_feasible = best_.violation <= o_.feasibility_tolerance;
    if (feasible != best_feasible) return feasible;
    if (feasible) return pt.f < best_.f;
    return pt.violation < best_.violation || (pt.violation == best_.violation && pt.f < best_.f);
  }

  void Record(std::string message) {
    if (error_.empty()) error_ = std::move(message);
  }

  const BoxProblem& p_;
  const OptimizerOptions& o_;
  std::vector<int> free_;
  std::vector<double> full_, lo_, hi_, start_;
  int evaluations_ = 0;
  std::string error_;
  std::optional<std::string> stop_reason_;
  Point cache_, best_;
  bool has_cache_ = false, has_best_ = false;
};

// Takes the library's lock, giving up when the deadline passes or is cancelled first. The wait
// is in slices, each try_lock_until at most kLockSlice ahead and never past the deadline's time
// point, so a cancellation is noticed within a slice while another run holds the lock.
constexpr Clock::duration kLockSlice = std::chrono::milliseconds(20);

std::optional<std::unique_lock<std::timed_mutex>> Lock(std::timed_mutex& mutex, const Deadline& deadline) {
  std::unique_lock<std::timed_mutex> lock(mutex, std::defer_lock);
  if (deadline.never()) {
    lock.lock();
    return lock;
  }
  while (!deadline.expired()) {
    if (lock.try_lock_until(Clock::now() + std::min(deadline.remaining(), kLockSlice))) return lock;
  }
  return std::nullopt;
}


// A problem without free variables: the single point is the answer.
OptimumResult SinglePoint(Evaluator& ev, std::string solver) {
  ev.Evaluate(ev.start().data());
  OptimumResult r;
  r.solver = std::move(solver);
  ev.Fill(r);
  r.converged = true;
  r.message = "every variable is fixed (lo == hi): evaluated the single point";
  return r;
}

// ---------------------------------------------------------------------------------------
// NLopt

struct NloptContext {
  Evaluator* ev;
  nlopt::opt* opt;  // the stage running now, to stop it from a callback
};
struct NloptConstraint {
  NloptContext* ctx;
  int j;
};

// NLopt wants fc(x) <= 0; ours is c(x) >= 0. Callbacks never throw (the Evaluator catches).
double NloptObjective(unsigned, const double* x, double*, void* data) {
  auto* ctx = static_cast<NloptContext*>(data);
  const double f = ctx->ev->Evaluate(x).f;
  if (ctx->ev->ShouldStop()) ctx->opt->force_stop();
  return std::isfinite(f) ? f : HUGE_VAL;
}
double NloptInequality(unsigned, const double* x, double*, void* data) {
  auto* d = static_cast<NloptConstraint*>(data);
  const double c = d->ctx->ev->Evaluate(x).c[d->j];
  if (d->ctx->ev->ShouldStop()) d->ctx->opt->force_stop();
  return std::isfinite(c) ? -c : HUGE_VAL;
}

const char* NloptResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval reached";
    case nlopt::MAXTIME_REACHED: return "maxtime reached";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff limited";
    case nlopt::FORCED_STOP: return "forced stop";
    default: return "failure";
  }
}

struct StageOutcome {
  nlopt::result result = nlopt::FAILURE;
  std::string fault;  // a library error other than our own forced stop
};

StageOutcome RunStage(nlopt::opt& opt, NloptContext& ctx, std::vector<NloptConstraint>& cons, Evaluator& ev,
                      std::vector<double> x, int maxeval, const Deadline& deadline) {
  StageOutcome out;
  try {
    ctx.opt = &opt;
    opt.set_lower_bounds(ev.lo());
    opt.set_upper_bounds(ev.hi());
    opt.set_min_objective(NloptObjective, &ctx);
    for (auto& c : cons) opt.add_inequality_constraint(NloptInequality, &c, 0.0);
    opt.set_maxeval(std::max(1, maxeval));
    // NLopt's own clock as a second stop; +∞ (no time point) leaves it unset.
    if (const double seconds = deadline.SecondsLeft(); std::isfinite(seconds)) opt.set_maxtime(seconds);
    double f = 0;
    out.result = opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    out.result = nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    out.result = nlopt::ROUNDOFF_LIMITED;
  } catch (const std::exception& e) {
    out.fault = e.what();
  } catch (...) {
    out.fault = "unknown exception";
  }
  ctx.opt = nullptr;
  return out;
}

// ---------------------------------------------------------------------------------------
// Ipopt

// Dense finite differences of f and every c_j at one point (see the header for the step).
struct Derivatives {
  std::vector<double> x, grad, jac;  // jac row-major: jac[j * n + i] = ∂c_j/∂x_i
  bool finite = false;
};

Derivatives FiniteDifferences(Evaluator& ev, const double* xr) {
  const int n = ev.n(), m = ev.m();
  Derivatives d;
  d.x.assign(xr, xr + n);
  d.grad.assign(n, 0);
  d.jac.assign(static_cast<size_t>(n) * m, 0);
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = std::clamp(xr[i], ev.lo()[i], ev.hi()[i]);
  std::optional<Evaluator::Point> centre;  // only needed for one-sided formulas
  bool finite = true;
  for (int i = 0; i < n; ++i) {
    const double lo = ev.lo()[i], hi = ev.hi()[i], w = hi - lo;
    const double h = std::min(std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(x[i]), 1e-3 * w),
                              0.25 * w);
    std::vector<double> y = x;
    auto at = [&](double xi) {
      y[i] = xi;
      return ev.Probe(y.data());
    };
    // Coefficients of F(x), F(x ± h), F(x ± 2h) over (2h).
    double df = 0;
    std::vector<double> dc(m, 0);
    auto add = [&](const Evaluator::Point& p, double weight) {
      df += weight * p.f;
      for (int j = 0; j < m; ++j) dc[j] += weight * p.c[j];
    };
    if (x[i] - h >= lo && x[i] + h <= hi) {
      add(at(x[i] + h), 1);
      add(at(x[i] - h), -1);
    } else {
      if (!centre) centre = ev.Probe(x.data());
      const double s = x[i] + 2 * h <= hi ? 1.0 : -1.0;  // forward, else backward
      add(*centre, -3 * s);
      add(at(x[i] + s * h), 4 * s);
      add(at(x[i] + 2 * s * h), -s);
    }
    d.grad[i] = df / (2 * h);
    finite = finite && std::isfinite(d.grad[i]);
    for (int j = 0; j < m; ++j) {
      d.jac[static_cast<size_t>(j) * n + i] = dc[j] / (2 * h);
      finite = finite && std::isfinite(d.jac[static_cast<size_t>(j) * n + i]);
    }
  }
  d.finite = finite;
  return d;
}

class BoxTnlp final : public Ipopt::TNLP {
 public:
  explicit BoxTnlp(Evaluator& ev) : ev_(ev) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = ev_.n();
    m = ev_.m();
    nnz_jac_g = n * m;  // dense
    nnz_h_lag = 0;      // limited-memory Hessian approximation
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (int i = 0; i < n; ++i) {
      x_l[i] = ev_.lo()[i];
      x_u[i] = ev_.hi()[i];
    }
    for (int j = 0; j < m; ++j) {
      g_l[j] = 0;
      g_u[j] = 2e19;  // >= nlp_upper_bound_inf (1e19): no upper bound
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (init_z || init_lambda) return false;  // no warm start offered
    if (init_x) std::copy(ev_.start().begin(), ev_.start().begin() + n, x);
    return true;
  }

  // Returning false tells Ipopt the point could not be evaluated; it then shortens the step.
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    const Evaluator::Point& p = ev_.Evaluate(x);
    obj_value = p.f;
    return std::isfinite(p.f);
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    const Derivatives& d = DerivativesAt(x);
    std::copy(d.grad.begin(), d.grad.begin() + n, grad_f);
    return d.finite;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    const Evaluator::Point& p = ev_.Evaluate(x);
    bool finite = true;
    for (int j = 0; j < m; ++j) {
      g[j] = p.c[j];
      finite = finite && std::isfinite(p.c[j]);
    }
    return finite;
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {  // structure call
      for (int j = 0; j < m; ++j) {
        for (int i = 0; i < n; ++i) {
          iRow[j * n + i] = j;
          jCol[j * n + i] = i;
        }
      }
      return true;
    }
    const Derivatives& d = DerivativesAt(x);
    std::copy(d.jac.begin(), d.jac.end(), values);
    return d.finite;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    // The incumbent, not Ipopt's last iterate, is the answer (see the header).
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    return !ev_.ShouldStop();
  }

 private:
  // grad_f and jac_g are asked for at the same x: one finite-difference sweep serves both.
  const Derivatives& DerivativesAt(const Ipopt::Number* x) {
    if (!has_derivatives_ || !std::equal(derivatives_.x.begin(), derivatives_.x.end(), x)) {
      derivatives_ = FiniteDifferences(ev_, x);
      has_derivatives_ = true;
    }
    return derivatives_;
  }

  Evaluator& ev_;
  Derivatives derivatives_;
  bool has_derivatives_ = false;
};

const char* IpoptStatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown status";
}

// Statuses that mean Ipopt itself failed to run, as opposed to an answer about the problem.
bool IpoptCouldNotRun(Ipopt::ApplicationReturnStatus s) {
  return s == Ipopt::Invalid_Problem_Definition || s == Ipopt::Invalid_Option || s == Ipopt::Unrecoverable_Exception ||
         s == Ipopt::NonIpopt_Exception_Thrown || s == Ipopt::Insufficient_Memory || s == Ipopt::Internal_Error;
}

}  // namespace

Status OptimizerOptions::Validate() const {
  if (max_evaluations <= 0) return InvalidArgument("max_evaluations must be positive");
  if (!(x_tolerance > 0) || !std::isfinite(x_tolerance)) return InvalidArgument("x_tolerance must be positive");
  if (!(feasibility_tolerance >= 0) || !std::isfinite(feasibility_tolerance)) {
    return InvalidArgument("feasibility_tolerance must be non-negative");
  }
  return Status::Ok();
}

std::string OptimumResult::Summary() const {
  std::string s = solver + ": " + (feasible ? "feasible" : "no feasible point") + ", f = " + FormatDouble(value) +
                  " at x = " + FormatPoint(x);
  if (max_violation > 0) s += ", max violation " + FormatDouble(max_violation);
  s += ", " + std::to_string(evaluations) + " evaluations, " + (converged ? "converged" : "not converged");
  if (!message.empty()) s += " (" + message + ")";
  return s + " [numeric]";
}

StatusOr<OptimumResult> MinimizeNlopt(const BoxProblem& problem, const OptimizerOptions& options) {
  DOB_RETURN_IF_ERROR(ValidateProblem(problem));
  DOB_RETURN_IF_ERROR(options.Validate());
  const Deadline& deadline = options.deadline;
  const bool constrained = !problem.constraints.empty();
  const std::string solver = constrained ? "nlopt:GN_ISRES+LN_COBYLA" : "nlopt:GN_ISRES+LN_BOBYQA";

  auto lock = Lock(nlopt_mutex, deadline);
  if (!lock) return deadline.Check("the wait for the NLopt lock");  // expired: never OK here
  Evaluator ev(problem, options);
  if (ev.n() == 0) {
    OptimumResult r = SinglePoint(ev, solver);
    if (!ev.error().empty()) return InternalError(ev.error());
    return r;
  }

  NloptContext ctx{&ev, nullptr};
  std::vector<NloptConstraint> cons;
  for (int j = 0; j < ev.m(); ++j) cons.push_back({&ctx, j});
  std::string fault;
  std::string message;
  bool converged = false;
  try {
    nlopt::srand(options.seed);  // under the lock: the sequence depends only on the seed

    nlopt::opt global(nlopt::GN_ISRES, static_cast<unsigned>(ev.n()));
    const StageOutcome g = RunStage(global, ctx, cons, ev, ev.start(), options.max_evaluations / 2, deadline);
    fault = g.fault;
    message = std::string("GN_ISRES: ") + NloptResultName(g.result);

    if (fault.empty() && !ev.ShouldStop() && ev.HasIncumbent()) {
      const char* local_name = constrained ? "LN_COBYLA" : "LN_BOBYQA";
      nlopt::opt local(constrained ? nlopt::LN_COBYLA : nlopt::LN_BOBYQA, static_cast<unsigned>(ev.n()));
      std::vector<double> xtol(ev.n()), step(ev.n());
      for (int i = 0; i < ev.n(); ++i) {
        const double w = ev.hi()[i] - ev.lo()[i];
        xtol[i] = options.x_tolerance * w;
        step[i] = 0.05 * w;  // trust region start: wide enough to leave a coarse global guess
      }
      local.set_xtol_abs(xtol);
      local.set_initial_step(step);
      const StageOutcome l = RunStage(local, ctx, cons, ev, ev.incumbent().xr,
                                      options.max_evaluations - ev.evaluations(), deadline);
      fault = l.fault;
      message += std::string("; ") + local_name + ": " + NloptResultName(l.result);
      converged = l.result == nlopt::SUCCESS || l.result == nlopt::FTOL_REACHED || l.result == nlopt::XTOL_REACHED ||
                  l.result == nlopt::ROUNDOFF_LIMITED;  // NLopt: the result is then typically still useful
    }
  } catch (const std::exception& e) {
    fault = e.what();
  } catch (...) {
    fault = "unknown exception";
  }
  if (!ev.error().empty()) return InternalError(ev.error());
  if (!fault.empty()) return InternalError("NLopt failed: " + fault);
  if (const auto& why = ev.stop_reason()) {
    converged = false;
    message += "; stopped: " + *why;
  }

  OptimumResult r;
  r.solver = solver;
  ev.Fill(r);
  r.converged = converged;
  r.message = message;
  return r;
}

StatusOr<OptimumResult> MinimizeIpopt(const BoxProblem& problem, const OptimizerOptions& options) {
  DOB_RETURN_IF_ERROR(ValidateProblem(problem));
  DOB_RETURN_IF_ERROR(options.Validate());
  const Deadline& deadline = options.deadline;
  const std::string solver = std::string("ipopt:") + IPOPT_VERSION;

  auto lock = Lock(ipopt_mutex, deadline);
  if (!lock) return deadline.Check("the wait for the Ipopt lock");
  Evaluator ev(problem, options);
  if (ev.n() == 0) {
    OptimumResult r = SinglePoint(ev, solver);
    if (!ev.error().empty()) return InternalError(ev.error());
    return r;
  }

  std::string fault;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  try {
    // The whole application lifetime stays inside the lock (the SmartPtrs die in this scope).
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::SmartPtr<Ipopt::TNLP> nlp = new BoxTnlp(ev);
    const int max_iter = std::max(10, options.max_evaluations / (2 * ev.n() + 2));
    Ipopt::OptionsList& o = *app->Options();
    bool set = o.SetIntegerValue("print_level", 0) && o.SetStringValue("sb", "yes") &&
               o.SetStringValue("hessian_approximation", "limited-memory") && o.SetNumericValue("tol", 1e-10) &&
               o.SetNumericValue("acceptable_tol", 1e-8) && o.SetIntegerValue("max_iter", max_iter) &&
               o.SetStringValue("mu_strategy", "adaptive");
    // Ipopt's own constraint tolerance (absolute, on c) inside ours; its bound relaxation
    // (default 1e-8, relative) also moves c's bound 0, so keep it below our tolerance too.
    set = set && o.SetNumericValue("constr_viol_tol", std::max(1e-14, 0.5 * options.feasibility_tolerance)) &&
          o.SetNumericValue("bound_relax_factor", std::min(1e-8, 0.1 * options.feasibility_tolerance));
    if (const double seconds = deadline.SecondsLeft(); std::isfinite(seconds)) {
      set = set && o.SetNumericValue("max_cpu_time", seconds);
    }
    if (!set) return InternalError("Ipopt rejected an option");
    // "" skips any ipopt.opt file in the working directory: options come from here only.
    status = app->Initialize("");
    if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(nlp);
  } catch (const Ipopt::IpoptException& e) {
    fault = e.Message();
  } catch (const std::exception& e) {
    fault = e.what();
  } catch (...) {
    fault = "unknown exception";
  }
  if (!ev.error().empty()) return InternalError(ev.error());
  if (!fault.empty()) return InternalError("Ipopt failed: " + fault);
  if (IpoptCouldNotRun(status)) return InternalError(std::string("Ipopt could not run: ") + IpoptStatusName(status));

  OptimumResult r;
  r.solver = solver;
  ev.Fill(r);
  r.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  r.message = IpoptStatusName(status);
  if (const auto& why = ev.stop_reason()) {
    r.converged = false;
    r.message += "; stopped: " + *why;
  }
  return r;
}

}  // namespace dob
