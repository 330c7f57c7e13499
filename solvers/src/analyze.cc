#include "solvers/analyze.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/domain_path.h"
#include "core/loop.h"
#include "polynomial/hurwitz.h"
#include "base/deadline.h"

namespace dob {

const char* SetStandingName(SetStanding standing) {
  switch (standing) {
    case SetStanding::kExact: return "exact";
    case SetStanding::kSubset: return "subset";
    case SetStanding::kNumeric: return "numeric";
  }
  return "unknown";
}

SetStanding LoopAnalysis::standing() const {
  if (found.numeric()) return SetStanding::kNumeric;
  return found.exact && !found.conservative ? SetStanding::kExact : SetStanding::kSubset;
}

bool AnalysisResult::exact() const {
  bool out = true;
  for (Loop l : require) out = out && loop(l).found.exact;
  return out;
}

bool AnalysisResult::conservative() const {
  bool out = false;
  for (Loop l : require) out = out || loop(l).found.conservative;
  return out;
}

SetStanding AnalysisResult::standing() const {
  if (numeric) return SetStanding::kNumeric;
  SetStanding out = SetStanding::kExact;
  for (Loop l : require) {
    if (loop(l).standing() != SetStanding::kExact) out = SetStanding::kSubset;
  }
  return out;
}

Status AnalysisOptions::Validate() const {
  DOB_RETURN_IF_ERROR(limits.Validate());
  if (at_g0.size() > 100) return LimitExceeded("at most 100 bandwidths in at_g0", "at_g0");
  for (std::size_t i = 0; i < at_g0.size(); ++i) {
    if (at_g0[i] <= 0) return InvalidArgument("a bandwidth g0 must be positive", ItemPath("at_g0", i));
  }
  if (margins_g0.size() > 100) return LimitExceeded("at most 100 bandwidths in margins/g0", "margins.g0");
  for (std::size_t i = 0; i < margins_g0.size(); ++i) {
    if (margins_g0[i] <= 0) return InvalidArgument("a bandwidth g0 must be positive", ItemPath("margins.g0", i));
  }
  return Status::Ok();
}

namespace {

// ω of the root pair that reaches the imaginary axis at g_lower (numeric). DeadlineExceeded only.
Status AttachCrossingFrequencies(const PolynomialFamily& f, Boundary& b, const Deadline& deadline) {
  std::optional<Rational> g0;
  for (auto& c : b.conditions) {
    // Vertex and edge evidence (the Edge theorem) carries ω; the Kharitonov path stays as lean
    // as it was (its limiting polynomial and condition already pin the crossing down).
    if (c.kind != BoundaryCondition::Kind::kHurwitzDeterminant || c.whole_edge ||
        c.source == BoundaryCondition::Source::kKharitonov) {
      continue;
    }
    DOB_RETURN_IF_ERROR(deadline.Check("the crossing frequencies"));
    if (!g0) {
      // A frequency shown to 6 digits needs g0 to about 1e-9 only.
      AlgebraicNumber near = b.value;
      DOB_RETURN_IF_ERROR(near.RefineToWidth(Rational(1, 1000000000), deadline));
      g0 = (near.lower() + near.upper()) / 2;
    }
    std::optional<std::vector<Rational>> member = BoundaryMember(f, c, *g0);
    if (!member) continue;
    double best = -1, closest = 0;
    for (const auto& r : NumericRoots(*member)) {
      if (std::abs(r.imag()) < 1e-9) continue;
      if (best < 0 || std::abs(r.real()) < closest) {
        closest = std::abs(r.real());
        best = std::abs(r.imag());
      }
    }
    if (best > 0) c.omega = best;
  }
  return Status::Ok();
}

// The hint for an unstable nominal plant, lifted into the summary too.
constexpr const char* kRequireOuterHint = "use \"require\": [\"outer\"]: the outer controller must stabilise";

// `loop_family` is taken (its family becomes the analysis' own); `loops` lends the nominal
// model's facts only.
StatusOr<LoopAnalysis> AnalyzeLoop(LoopFamily&& loop_family, const DobLoops& loops, const DobProblem& problem,
                                   Method method, const StableSetMethodOptions& options) {
  const Deadline& deadline = options.deadline;
  LoopAnalysis a;
  a.loop = loop_family.loop;
  a.family = std::move(loop_family.reduced);
  a.common_factor = std::move(loop_family.common_factor);
  a.common_factor_hurwitz = loop_family.common_factor_hurwitz;
  a.structure = ClassifyStructure(a.family);
  DOB_RETURN_IF_ERROR(deadline.Check("the classification of the families"));
  const std::string name = LoopName(a.loop);

  const std::optional<Method> chosen = ChooseMethod(method, a.structure);
  if (!chosen) {
    return Unsupported(std::string("the ") + name + " loop has " + FamilyStructureName(a.structure) +
                           " structure: neither Kharitonov's nor the Edge theorem is exact for it, and the numeric "
                           "path is not available yet",
                       "method");
  }
  const StableSetMethod& solver = StableSetMethodFor(*chosen);
  if (Status limits = solver.CheckLimits(a.family, options.limits); !limits.ok()) {
    return LimitExceeded("the " + name + " loop has " + limits.message(), "plant");
  }
  a.found = solver.Empty(a.structure);  // what a never-stable loop reports: the method did not run

  if (!loops.nominal_numerator_hurwitz) {
    a.notes.push_back("the nominal numerator Nn = " + problem.nominal.numerator.ToString("s") +
                      " has a root in the closed right half plane: the DOb inverts the nominal model, so the loop is "
                      "internally unstable for every g0 (dissertation section 3.5 treats non-minimum-phase plants)");
    a.never_stable = true;
    return a;
  }
  if (!a.common_factor_hurwitz) {
    a.notes.push_back("every member shares the factor " + a.common_factor.ToString("s") +
                      ", which is not Hurwitz: the loop is unstable for every g0");
    a.never_stable = true;
    return a;
  }
  DOB_ASSIGN_OR_RETURN(a.found, solver.Run(a.family, a.structure, options));
  for (auto& n : a.found.notes) a.notes.push_back(n);
  // An unstable nominal plant leaves the inner loop without a bound; the outer loop can still have one.
  const bool unstable_plant_inner = a.loop == Loop::kInner && !loops.nominal_denominator_hurwitz;
  if (const NumericDetails* numeric = a.found.numeric()) {
    if (!numeric->bound.g_lower) {
      if (unstable_plant_inner) a.hint = kRequireOuterHint;
      a.notes.push_back("no bandwidth up to " + std::to_string(options.numeric.g0_max) + " makes the " + name +
                        " loop robustly stable (numeric scan)");
      a.decided = false;
      std::ostringstream end;
      end << options.numeric.g0_max;  // 1e+07, not 10000000.000000
      a.undecided_reason = "the numeric scan found no bound up to g0 = " + end.str() +
                           " and looks no further; \"method\": \"auto\" decides it exactly";
    }
    return a;
  }
  // The evidence is the family's; this orchestrator knows which loop the family is.
  for (auto& iv : a.found.set.intervals) {
    for (auto& c : iv.from.conditions) c.loop = a.loop;
    if (iv.to) {
      for (auto& c : iv.to->conditions) c.loop = a.loop;
    }
  }
  if (!a.found.set.empty() && !a.found.set.intervals.back().to) {
    DOB_RETURN_IF_ERROR(AttachCrossingFrequencies(a.family, a.found.set.intervals.back().from, deadline));
  }
  if (const Boundary* bound = a.found.set.LowerBound()) a.g_lower = *bound;
  const std::optional<std::pair<Rational, Rational>> lead = FixedLeadingRange(a.family);
  if (lead && lead->first <= 0 && lead->second >= 0) {
    a.notes.push_back("degree drop: the leading coefficient (of s^" + std::to_string(a.family.degree()) +
                      ") ranges over an interval containing 0 for every g0, so some member loses degree and the "
                      "family is not robustly stable at any bandwidth");
  } else if (!a.g_lower && a.found.conservative) {
    a.decided = false;
    a.undecided_reason = "Kharitonov's theorem on the interval hull is only sufficient for this " +
                         std::string(FamilyStructureName(a.structure)) + " family: it found no bound, which does not "
                         "mean there is none; the Edge theorem decides it exactly: use \"method\": \"edge\" (or \"auto\")";
    a.notes.push_back("not decided: the interval hull of the " + name + " loop is not robustly stable at any "
                      "bandwidth, but the hull holds more polynomials than the family; " + a.undecided_reason);
  } else if (!a.g_lower && unstable_plant_inner) {
    a.notes.push_back("the nominal plant is unstable (Dn = " + problem.nominal.denominator.ToString("s") +
                      " is not Hurwitz): as g0 grows the inner loop's poles approach the roots of Dn, so no bandwidth "
                      "makes it robustly stable; the outer controller must stabilise (section 3.5): use "
                      "\"require\": [\"outer\"]");
    a.hint = kRequireOuterHint;
  } else if (!a.g_lower) {
    a.notes.push_back("no bandwidth, however large, makes the " + name + " loop robustly stable");
  }
  return a;
}

std::string SetText(const StableSetInG0& set) {
  if (set.empty()) return "empty";
  std::ostringstream out;
  for (std::size_t i = 0; i < set.intervals.size(); ++i) {
    const auto& iv = set.intervals[i];
    out << (i ? " ∪ " : "") << "(" << iv.from.value.ToDecimal(6) << ", "
        << (iv.to ? iv.to->value.ToDecimal(6) : std::string("∞")) << ")";
  }
  return out.str();
}

// Intersection of two sorted lists of disjoint open intervals.
std::vector<NumericInterval> IntersectNumeric(const std::vector<NumericInterval>& a, const std::vector<NumericInterval>& b) {
  std::vector<NumericInterval> out;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const auto& x : a) {
    for (const auto& y : b) {
      const double from = std::max(x.from, y.from);
      const double to = std::min(x.to.value_or(kInf), y.to.value_or(kInf));
      if (from < to) out.push_back({from, std::isinf(to) ? std::nullopt : std::optional<double>(to)});
    }
  }
  return out;
}

bool NumericContains(const std::vector<NumericInterval>& set, double g0) {
  for (const auto& iv : set) {
    if (g0 > iv.from && (!iv.to || g0 < *iv.to)) return true;
  }
  return false;
}

// ρ of one loop at g0: 0 when a shared factor (or the nominal numerator) makes it unstable.
Margin LoopMargin(const LoopAnalysis& l, const Rational& g0) {
  Margin m;
  StatusOr<PreparedMargin> prepared = PrepareMargin(l.family);
  if (l.never_stable || !prepared.ok()) {
    m.value = 0;
    m.cause = MarginCause::kNominalUnstable;
    return m;
  }
  return RobustnessMargin(*prepared, ToDouble(g0));
}

// The numeric cross-check of one loop's bound (AnalysisOptions::cross_check). DeadlineExceeded
// when the deadline passes during it (a cut-short check is no check); other failures of the
// optimisers become the note.
Status CrossCheck(LoopAnalysis& l, const NumericBoundOptions& numeric, const Deadline& deadline) {
  StatusOr<PreparedMargin> prepared = PrepareMargin(l.family);
  if (l.never_stable || !prepared.ok()) {
    l.cross_check_note = "nothing to cross-check: the loop is not robustly stable for any g0";
    return Status::Ok();
  }
  const NumericBound bound = l.found.numeric() ? l.found.numeric()->bound : NumericGLower(*prepared, numeric);
  DOB_RETURN_IF_ERROR(deadline.Check("the numeric bound of the cross-check"));
  MinG0Result brent;
  brent.solver = "brent:margin";
  brent.g0 = bound.g_lower;
  brent.evaluations = bound.margin_evaluations;
  brent.converged = bound.g_lower.has_value();
  std::ostringstream message;
  message.precision(3);
  if (bound.g_lower) {
    message << "root of ρ(g0) − 1, bracket half-width " << bound.tolerance;
  } else {
    message << "no sign change of ρ(g0) − 1 up to the scan's end";
  }
  brent.message = message.str();
  l.cross_check.push_back(brent);
  MinG0Options options;
  options.deadline = deadline;
  StatusOr<std::vector<MinG0Result>> optimised = MinimumStableG0(*prepared, bound, numeric, options);
  if (!optimised.ok()) {
    if (optimised.status().code() == StatusCode::kDeadlineExceeded) return optimised.status();
    l.cross_check_note = "NLopt and Ipopt not run: " + optimised.status().message();
    return Status::Ok();
  }
  for (auto& m : *optimised) l.cross_check.push_back(std::move(m));
  return Status::Ok();
}

bool LoopContains(const LoopAnalysis& l, const Rational& g0) {
  if (const NumericDetails* numeric = l.found.numeric()) return NumericContains(numeric->bound.stable_set, ToDouble(g0));
  return l.found.set.Contains(g0);
}

std::string NumericSetText(const std::vector<NumericInterval>& set) {
  if (set.empty()) return "empty (numeric)";
  std::ostringstream out;
  out.precision(10);
  for (std::size_t i = 0; i < set.size(); ++i) {
    out << (i ? " ∪ " : "") << "(" << set[i].from << ", ";
    if (set[i].to) {
      out << *set[i].to;
    } else {
      out << "∞";
    }
    out << ")";
  }
  out << " (numeric)";
  return out.str();
}

StatusOr<LoopAtG0> CheckLoopAt(const LoopAnalysis& l, const Rational& g0, const Deadline& deadline) {
  LoopAtG0 out;
  out.robustly_stable = LoopContains(l, g0);
  if (*out.robustly_stable) return out;
  // A sufficient method's note says "not decided": a witness, when there is one, decides instead.
  if (!l.common_factor_hurwitz || (l.found.set.empty() && !l.found.conservative)) {
    if (!l.notes.empty()) out.reason = l.notes.front();
  }
  if (!l.common_factor_hurwitz) return out;
  DOB_ASSIGN_OR_RETURN(out.witness, FindWitness(l.family, g0, l.structure == FamilyStructure::kInterval, deadline));
  if (!out.witness && l.found.conservative) {
    // Outside a sufficient method's set and no member shows instability: not decided.
    out.robustly_stable = std::nullopt;
    out.reason = "not decided: no vertex or edge member is unstable at this g0, and the method used is only "
                 "sufficient here; \"method\": \"edge\" decides it";
  } else if (!out.witness && l.found.numeric()) {
    // Outside a numeric set (ρ ≤ 1 by a sampled margin) and no member shows it: not proven.
    out.robustly_stable = std::nullopt;
    out.reason = "not decided: the numeric margin puts this g0 outside the stable set, but no vertex or edge member "
                 "is unstable at it; \"method\": \"auto\" decides it exactly";
  } else if (!out.witness && out.reason.empty()) {
    out.reason = "the loop fails at this g0 only at an irrational point of an edge, where Δ_{n−1} touches zero "
                 "without changing sign: no member with rational parameters shows it";
  }
  return out;
}

}  // namespace

std::string AnalysisResult::Summary(const AlgebraicNumber* refined_g_lower) const {
  std::ostringstream out;
  const auto hinted = [this](std::ostringstream& text) {
    for (const auto& h : hints) text << "; hint: " << h;
    return text.str();
  };
  if (numeric) {
    if (!numeric->g_lower) {
      out << "no finite g_lower found (numeric): no scanned bandwidth makes the required loops robustly stable";
      return hinted(out);
    }
    out.precision(13);
    out << "g_lower ≈ " << *numeric->g_lower << " (numeric: root of the robustness margin ρ(g0) = 1)";
    return hinted(out);
  }
  if (!g_lower && !decided) {
    out << "not decided: " << undecided_reason;
  } else if (!g_lower) {
    out << "no finite g_lower: no bandwidth makes the required loops robustly stable";
  } else {
    const std::string value = (refined_g_lower != nullptr ? *refined_g_lower : g_lower->value).ToDecimal(13);
    if (standing() == SetStanding::kSubset) {
      // A subset's left end bounds the true g_lower from above only.
      out << "every g0 > " << value << " is robustly stable (a sufficient bound: the true g_lower may be lower";
      if (conservative()) out << "; \"method\": \"edge\" gives it exactly";
      out << ")";
    } else {
      out << "g_lower = " << value;
    }
    if (!g_lower->conditions.empty()) out << " (" << g_lower->conditions.front().Describe() << ")";
  }
  return hinted(out);
}

std::string AnalysisResult::Report() const {
  std::ostringstream out;
  out << Summary() << "\n";
  for (const LoopAnalysis* l : {&inner, &outer}) {
    out << LoopName(l->loop) << " loop: " << FamilyStructureName(l->structure) << ", " << MethodName(l->found.method)
        << (l->found.conservative ? " (conservative)" : "") << ", degree " << l->family.degree()
        << ", stable set "
        << (l->found.numeric() ? NumericSetText(l->found.numeric()->bound.stable_set) : SetText(l->found.set)) << "\n";
    for (const auto& n : l->notes) out << "  note: " << n << "\n";
  }
  for (const auto& w : warnings) out << "warning: " << w << "\n";
  return out.str();
}

StatusOr<AnalysisResult> Analyze(const DobProblem& problem, const AnalysisOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  DOB_RETURN_IF_ERROR(options.Validate());
  DOB_RETURN_IF_ERROR(ValidateProblem(problem, options.limits));
  const Deadline& deadline = options.deadline;
  DOB_RETURN_IF_ERROR(deadline.Check("the validation of the problem"));
  DobLoops loops = BuildLoopFamilies(problem);
  DOB_RETURN_IF_ERROR(deadline.Check("the building of the loop families"));
  AnalysisResult r;
  r.require = problem.require;
  r.warnings = loops.warnings;
  for (auto& w : ReadingWarnings(problem)) r.warnings.push_back(std::move(w));
  r.as_read = AsRead(problem);
  const StableSetMethodOptions method_options{options.limits, options.numeric, deadline};
  DOB_ASSIGN_OR_RETURN(r.inner, AnalyzeLoop(std::move(loops.inner), loops, problem, options.method, method_options));
  DOB_ASSIGN_OR_RETURN(r.outer, AnalyzeLoop(std::move(loops.outer), loops, problem, options.method, method_options));
  // The intersection over the required loops (ValidateProblem: at least one), starting from the
  // first two without a copy of the first.
  const std::vector<Loop>& required = problem.require;
  r.set = required.size() == 1 ? r.loop(required[0]).found.set
                               : Intersect(r.loop(required[0]).found.set, r.loop(required[1]).found.set);
  for (std::size_t i = 2; i < required.size(); ++i) r.set = Intersect(r.set, r.loop(required[i]).found.set);
  if (const Boundary* bound = r.set.LowerBound()) r.g_lower = *bound;
  if (options.method == Method::kNumeric) {
    AnalysisResult::NumericSet numeric;
    bool first = true;
    for (Loop l : problem.require) {
      const LoopAnalysis& la = r.loop(l);
      const std::vector<NumericInterval> set =
          la.found.numeric() ? la.found.numeric()->bound.stable_set : std::vector<NumericInterval>{};
      numeric.intervals = first ? set : IntersectNumeric(numeric.intervals, set);
      first = false;
    }
    if (!numeric.intervals.empty() && !numeric.intervals.back().to) numeric.g_lower = numeric.intervals.back().from;
    r.numeric = std::move(numeric);
  }
  const bool bound = r.numeric ? r.numeric->g_lower.has_value() : r.g_lower.has_value();
  for (Loop l : problem.require) {
    const LoopAnalysis& la = r.loop(l);
    if (!bound && !la.decided && r.decided) {  // the first undecided required loop speaks
      r.decided = false;
      r.undecided_reason = std::string("the ") + LoopName(l) + " loop: " + la.undecided_reason;
    }
    if (la.hint) r.hints.push_back(*la.hint);
  }
  if (options.cross_check) {
    for (LoopAnalysis* l : {&r.inner, &r.outer}) {
      DOB_RETURN_IF_ERROR(CrossCheck(*l, options.numeric, deadline));
      DOB_RETURN_IF_ERROR(deadline.Check("the cross-check"));
    }
  }
  for (const Rational& g0 : options.margins_g0) {
    // A margin is milliseconds of floating point (PrepareMargin and the ω grid, per loop).
    DOB_RETURN_IF_ERROR(deadline.Check("the margins"));
    r.margins.push_back({g0, LoopMargin(r.inner, g0), LoopMargin(r.outer, g0)});
  }
  DOB_RETURN_IF_ERROR(deadline.Check("the margins"));
  for (const Rational& g0 : options.at_g0) {
    AnalysisAtG0 at;
    at.g0 = g0;
    DOB_ASSIGN_OR_RETURN(at.inner, CheckLoopAt(r.inner, g0, deadline));
    DOB_ASSIGN_OR_RETURN(at.outer, CheckLoopAt(r.outer, g0, deadline));
    at.robustly_stable = r.numeric ? NumericContains(r.numeric->intervals, ToDouble(g0)) : r.set.Contains(g0);
    if (!*at.robustly_stable) {
      // Undecided when no required loop is shown unstable and one is undecided.
      bool shown = false, open = false;
      for (Loop l : r.require) {
        const LoopAtG0& v = l == Loop::kInner ? at.inner : at.outer;
        shown = shown || v.robustly_stable == false;
        open = open || !v.robustly_stable.has_value();
      }
      if (!shown && open) at.robustly_stable = std::nullopt;
    }
    r.at_g0.push_back(std::move(at));
    DOB_RETURN_IF_ERROR(deadline.Check("the witness search"));
  }
  r.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace dob
