#include "solvers/window.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <utility>

#include "core/loop_transfer.h"
#include "solvers/exact/gain_bound_set.h"

namespace dob {
namespace {

constexpr std::size_t kMaxConstraints = 16;

std::string Number(const AlgebraicNumber& x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x.ToDouble());
  return buffer;
}

// The interval reaches down to g0 → 0⁺.
bool FromZero(const G0Interval& iv) { return iv.from.value.is_rational() && sgn(iv.from.value.lower()) == 0; }

// A set in words: "g0 > a", "g0 < b", "a < g0 < b", "every g0", "no g0", or a union of those.
std::string SetInWords(const StableSetInG0& set) {
  if (set.empty()) return "no g0";
  std::string out;
  for (const G0Interval& iv : set.intervals) {
    const bool from_zero = FromZero(iv);
    std::string piece = from_zero && !iv.to   ? "every g0"
                        : from_zero           ? "g0 < " + Number(iv.to->value)
                        : !iv.to              ? "g0 > " + Number(iv.from.value)
                                              : Number(iv.from.value) + " < g0 < " + Number(iv.to->value);
    out += (out.empty() ? "" : " or ") + piece;
  }
  return out;
}

bool Everything(const StableSetInG0& set) {
  return set.intervals.size() == 1 && !set.intervals[0].to && FromZero(set.intervals[0]);
}

// The nominal model as the plant: the loop Δ = 0 closes, for internal stability.
DobProblem AtNominal(const DobProblem& problem) {
  DobProblem nominal = problem;
  const auto exact = [](const Polynomial& p) {
    UncertainPolynomial u;
    for (const Rational& c : p.coefficients()) u.ascending.push_back({c, c});
    return u;
  };
  nominal.plant.numerator = exact(problem.nominal.numerator);
  nominal.plant.denominator = exact(problem.nominal.denominator);
  nominal.require = {Loop::kInner, Loop::kOuter};
  return nominal;
}

TransferInG0 ConstraintTransfer(const ConstraintKind& kind, const LoopTransfers& t) {
  if (const auto* u = std::get_if<UnmodelledDynamics>(&kind)) {
    return Weighted(u->weight.numerator, u->weight.denominator, t.complementary_sensitivity);
  }
  if (const auto* p = std::get_if<NominalPerformance>(&kind)) {
    return Weighted(p->weight.numerator, p->weight.denominator, t.sensitivity);
  }
  if (const auto* n = std::get_if<SensorNoise>(&kind)) {
    return Weighted(n->weight.numerator, n->weight.denominator, t.noise_to_control);
  }
  return Scaled(t.sensitivity, 1 / std::get<SensitivityPeak>(kind).limit);
}

}  // namespace

const G0Interval* WindowResult::Recommended() const { return window.empty() ? nullptr : &window.intervals.back(); }

std::string WindowResult::Summary() const {
  const std::string own = "; each constraint holds for its own uncertainty (the box at Δ = 0, Δ at the nominal plant), "
                          "not jointly";
  if (const G0Interval* recommended = Recommended()) {
    const G0Interval& r = *recommended;
    const std::string subset = exact ? "" : " (a subset of the window: a part was decided conservatively)";
    const std::string range = r.to ? "use g0 in (" + Number(r.from.value) + ", " + Number(r.to->value) + ") rad/s"
                                   : "use g0 > " + Number(r.from.value) + " rad/s (no constraint bounds g0 from above)";
    return range + subset + own;
  }
  std::string parts;
  const auto add = [&](const std::string& what, const StableSetInG0& set) {
    if (Everything(set)) return;
    parts += (parts.empty() ? "" : "; ") + what + " " + (set.empty() ? "holds for no g0" : "needs " + SetInWords(set));
  };
  if (!box.decided) {
    parts = "robust stability against the box is not decided (" + box.undecided_reason + ")";
  } else {
    add("robust stability against the box", box.set);
  }
  for (const ConstraintSet& c : constraints) add(c.name + " (" + LoopName(c.loop) + " loop)", c.set);
  return "no g0 meets every constraint: " + parts;
}

StatusOr<WindowResult> AnalyzeWindow(const WindowProblem& problem, const AnalysisOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.method == Method::kNumeric) {
    return Unsupported("the window is exact: use \"method\": \"auto\", \"kharitonov\" or \"edge\"", "method");
  }
  if (problem.constraints.size() > kMaxConstraints) {
    return LimitExceeded("at most " + std::to_string(kMaxConstraints) + " constraints");
  }
  for (const WindowConstraint& c : problem.constraints) DOB_RETURN_IF_ERROR(ValidateWindowConstraint(c));
  WindowResult result;
  DOB_ASSIGN_OR_RETURN(result.box, Analyze(problem.problem, options));
  const Deadline& deadline = options.deadline;
  result.window = result.box.set;
  result.exact = result.box.standing() == SetStanding::kExact;
  if (!problem.constraints.empty()) {
    AnalysisOptions nominal_options;
    nominal_options.limits = options.limits;
    nominal_options.deadline = deadline;
    DOB_ASSIGN_OR_RETURN(const AnalysisResult nominal, Analyze(AtNominal(problem.problem), nominal_options));
    // S, T and U of each loop, built once.
    const LoopTransfers inner = NominalLoopTransfers(problem.problem, Loop::kInner);
    const LoopTransfers outer = NominalLoopTransfers(problem.problem, Loop::kOuter);
    // One constraint on one loop: its own set (internal stability at Δ = 0 and its gain bound),
    // met with the window.
    using Decide = std::function<StatusOr<GainBoundSetResult>(const BoundaryCondition&, const LoopTransfers&)>;
    const auto record = [&](const std::string& field, const std::string& name, Loop loop, const Decide& decide) -> Status {
      DOB_RETURN_IF_ERROR(deadline.Check("the window's constraints"));
      ConstraintSet answer;
      answer.field = field;
      answer.name = name;
      answer.loop = loop;
      BoundaryCondition evidence;
      evidence.loop = loop;
      evidence.constraint = std::make_shared<const std::string>(name);
      DOB_ASSIGN_OR_RETURN(GainBoundSetResult gain, decide(evidence, loop == Loop::kInner ? inner : outer));
      answer.note = std::move(gain.note);
      answer.set = Intersect(nominal.loop(loop).found.set, gain.set);
      answer.exact = gain.exact && nominal.loop(loop).found.exact;
      result.exact = result.exact && answer.exact;
      result.window = Intersect(result.window, answer.set);
      result.constraints.push_back(std::move(answer));
      return Status::Ok();
    };
    for (const WindowConstraint& c : problem.constraints) {
      for (Loop loop : c.loops) {
        DOB_RETURN_IF_ERROR(record(ConstraintField(c.kind), ConstraintName(c.kind), loop,
                                   [&](const BoundaryCondition& evidence, const LoopTransfers& t) {
                                     return GainBelowOneSet(ConstraintTransfer(c.kind, t), evidence, deadline);
                                   }));
      }
    }
    // Robust performance, on request: the performance weight's loops, each with the unstructured
    // weight of that loop.
    for (const WindowConstraint& c : problem.constraints) {
      const auto* performance = std::get_if<NominalPerformance>(&c.kind);
      if (performance == nullptr || !performance->robust) continue;
      for (Loop loop : c.loops) {
        const UnmodelledDynamics* dynamics = nullptr;
        for (const WindowConstraint& d : problem.constraints) {
          const auto* u = std::get_if<UnmodelledDynamics>(&d.kind);
          if (u != nullptr && std::find(d.loops.begin(), d.loops.end(), loop) != d.loops.end()) dynamics = u;
        }
        if (dynamics == nullptr) {
          return InvalidArgument(std::string("robust performance on the ") + LoopName(loop) +
                                     " loop needs the unstructured weight W on that loop too",
                                 "performance.robust");
        }
        DOB_RETURN_IF_ERROR(record(
            "robust_performance", "robust performance, ‖|W_P·S| + |W·T|‖∞ < 1", loop,
            [&](const BoundaryCondition& evidence, const LoopTransfers& t) {
              return SumOfGainsBelowOneSet(
                  Weighted(performance->weight.numerator, performance->weight.denominator, t.sensitivity),
                  Weighted(dynamics->weight.numerator, dynamics->weight.denominator, t.complementary_sensitivity),
                  evidence, deadline);
            }));
      }
    }
  }
  result.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace dob
