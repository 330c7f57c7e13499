#include "solvers/family_analysis.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <set>
#include <utility>

#include "polynomial/real_roots.h"
#include "base/deadline.h"
#include "detail/g0_sweep.h"
#include "detail/linear_substitution.h"

namespace dob {

namespace fv = family_variable;

Status FamilyOptions::Validate() const {
  DOB_RETURN_IF_ERROR(limits.Validate());
  if (search.max_evaluations < 0) return InvalidArgument("the search budget must not be negative");
  if (method != Method::kAuto && method != Method::kNumeric) {
    return InvalidArgument(std::string("a family given directly takes method \"auto\" or \"numeric\", not \"") +
                           MethodName(method) + "\"");
  }
  return Status::Ok();
}

std::vector<Rational> SearchFreeValues(const std::optional<Rational>& min, const std::optional<Rational>& max) {
  std::vector<Rational> out;
  if (min && max) {
    if (*min == *max) return {*min};
    for (int k = 0; k <= 4; ++k) out.push_back(*min + (*max - *min) * k / 4);
  } else if (min) {
    for (int d : {0, 1, 10, 100}) out.push_back(*min + d);
  } else if (max) {
    for (int d : {100, 10, 1, 0}) out.push_back(*max - d);
  } else {
    for (int v : {-10, -1, 0, 1, 10}) out.push_back(Rational(v));
  }
  return out;
}

namespace {

constexpr const char* kMultilinearReason = "multilinear dependence: neither Kharitonov nor the Edge theorem is exact";
constexpr const char* kPolynomialReason =
    "polynomial dependence (a parameter to a power above 1): neither Kharitonov nor the Edge theorem is exact";

PolynomialFamily MapFree(const PolynomialFamily& f, const Rational& offset, const Rational& scale) {
  PolynomialFamily out;
  out.parameters = f.parameters;
  for (const auto& c : f.coefficients) out.coefficients.push_back(SubstituteLinear(c, fv::kG0, offset, scale));
  return out;
}

PolynomialFamily FixFree(const PolynomialFamily& f, const Rational& g) {
  std::vector<const Rational*> values(static_cast<std::size_t>(f.num_variables()), nullptr);
  values[fv::kG0] = &g;
  PolynomialFamily out;
  out.parameters = f.parameters;
  for (const auto& c : f.coefficients) out.coefficients.push_back(c.Substitute(values));
  return out;
}

// The leading coefficient of an interval or affine family, c(g0) + Σ_j m_j(g0)·q_j.
AffineCoefficient LeadingForm(const PolynomialFamily& f) {
  return AffineForm(PolynomialFamily{f.parameters, {f.coefficients.back()}}).back();
}

// The least (upper = false) or greatest value of the leading coefficient over the box, for the
// multiplier signs `sign` gives; `what` (optional) records the vertex that attains it.
Polynomial LeadingBound(const AffineCoefficient& lead, const std::vector<UncertainParameter>& parameters,
                        const std::function<int(const Polynomial&)>& sign, bool upper, BoundaryCondition* what) {
  Polynomial p = lead.constant;
  for (const auto& t : lead.terms) {
    const UncertainParameter& q = parameters[static_cast<std::size_t>(t.parameter)];
    const Rational& value = (sign(t.multiplier) >= 0) == upper ? q.hi : q.lo;
    p += t.multiplier * value;
    if (what != nullptr) what->fixed.emplace_back(q.name, value);
  }
  return p;
}

// A member of the box whose leading coefficient is 0, for a family free of g0 whose leading
// coefficient takes both signs (or 0) on the box; nullopt when it has one strict sign. The
// parameters start where the coefficient is least and move one at a time to where it is
// greatest; it grows monotonically, so it passes 0 on one parameter's range, at a rational
// value found by solving the affine equation exactly.
std::optional<Witness> DegreeDropWitness(const PolynomialFamily& f) {
  const AffineCoefficient lead = LeadingForm(f);
  const Rational one(1);
  const auto sign = [&](const Polynomial& m) { return sgn(m.Evaluate(one)); };
  std::vector<Rational> point;
  for (const auto& q : f.parameters) point.push_back(q.lo);
  Rational value = lead.constant.Evaluate(one);
  for (const auto& t : lead.terms) {
    const UncertainParameter& q = f.parameters[static_cast<std::size_t>(t.parameter)];
    const Rational m = t.multiplier.Evaluate(one);
    point[static_cast<std::size_t>(t.parameter)] = m >= 0 ? q.lo : q.hi;
    value += m * point[static_cast<std::size_t>(t.parameter)];
  }
  if (value > 0 || LeadingBound(lead, f.parameters, sign, true, nullptr).Evaluate(one) < 0) return std::nullopt;
  for (const auto& t : lead.terms) {
    if (value == 0) break;
    const UncertainParameter& q = f.parameters[static_cast<std::size_t>(t.parameter)];
    const Rational m = t.multiplier.Evaluate(one);
    Rational& x = point[static_cast<std::size_t>(t.parameter)];
    const Rational target = m >= 0 ? q.hi : q.lo;
    const Rational gain = m * (target - x);  // >= 0
    if (value + gain >= 0) {
      x -= value / m;  // value + m·(x' − x) = 0
      value = 0;
    } else {
      x = target;
      value += gain;
    }
  }
  Witness w;
  for (std::size_t j = 0; j < f.parameters.size(); ++j) w.parameters.emplace_back(f.parameters[j].name, point[j]);
  w.polynomial = MemberAt(f, one, point);
  w.violates = ViolatedCondition(w.polynomial);
  w.roots = NumericRoots(w.polynomial);
  return w;
}

// The exact stable set in g0 > 0, degree invariance included: both exact methods require the
// leading coefficient to keep one strict sign over the box (their limits were checked once).
StatusOr<StableSetOfFamily> RunSolver(const PolynomialFamily& f, FamilyStructure structure, Method method,
                                      const Deadline& deadline) {
  StableSetMethodOptions options;
  options.deadline = deadline;
  return StableSetMethodFor(method).Run(f, structure, options);
}

// Robust stability of a family free of g0: its set in g0 is all of (0, ∞) or empty.
StatusOr<bool> StableWithoutFree(const PolynomialFamily& f, Method method, const Deadline& deadline,
                                 FamilyResult& result) {
  DOB_ASSIGN_OR_RETURN(StableSetOfFamily run, RunSolver(f, result.structure, method, deadline));
  result.exact = result.exact && run.exact;
  result.critical_points += run.critical_points;
  if (run.set.empty()) return false;
  const bool whole = run.set.intervals.size() == 1 && !run.set.intervals[0].to &&
                     run.set.intervals[0].from.value.is_rational() && run.set.intervals[0].from.value.lower() == 0;
  if (!whole) return InternalError("a family free of g0 gave a stable set that is neither empty nor all of (0, ∞)");
  return true;
}

FreeInterval Point(const Rational& x) {
  FreeInterval p;
  p.from = Boundary{AlgebraicNumber(x), {}};
  p.to = p.from;
  p.from_closed = p.to_closed = true;
  return p;
}

// The intervals of `set` (in t > 0) as intervals of g = offset + scale·t, increasing in g.
std::vector<FreeInterval> MapBack(const StableSetInG0& set, const Rational& offset, const Rational& scale) {
  std::vector<FreeInterval> out;
  const auto image = [&](const Boundary& b) { return Boundary{LinearImage(b.value, offset, scale), b.conditions}; };
  for (const auto& iv : set.intervals) {
    FreeInterval f;
    if (scale > 0) {
      f.from = image(iv.from);
      if (iv.to) f.to = image(*iv.to);
    } else {
      if (iv.to) f.from = image(*iv.to);
      f.to = image(iv.from);
    }
    out.push_back(std::move(f));
  }
  if (scale < 0) std::reverse(out.begin(), out.end());
  return out;
}

// Joins consecutive pieces that meet at a point one of them contains.
std::vector<FreeInterval> Merge(std::vector<FreeInterval> pieces) {
  std::vector<FreeInterval> out;
  for (auto& p : pieces) {
    if (!out.empty()) {
      FreeInterval& last = out.back();
      if (last.to && p.from && Compare(last.to->value, p.from->value) == 0 && (last.to_closed || p.from_closed)) {
        last.to = std::move(p.to);
        last.to_closed = p.to_closed;
        continue;
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

// One end of a part of the range where the family is not robustly stable.
struct End {
  std::optional<AlgebraicNumber> value;  // nullopt: unbounded
  bool inclusive = false;
};

bool Simpler(const Rational& a, const Rational& b) {
  int c = cmp(a.get_den(), b.get_den());
  if (c != 0) return c < 0;
  return cmp(abs(a.get_num()), abs(b.get_num())) < 0;
}

// A simple rational in the part (lo, hi) (ends included where `inclusive`); nullopt when the
// part is empty or a single irrational point. DeadlineExceeded only.
StatusOr<std::optional<Rational>> SampleOfPart(End lo, End hi, const Deadline& deadline) {
  if (lo.value && hi.value) {
    const int c = Compare(*lo.value, *hi.value);
    if (c > 0) return std::optional<Rational>();
    if (c == 0) {
      if (!lo.inclusive || !hi.inclusive || !lo.value->is_rational()) return std::optional<Rational>();
      return std::optional<Rational>(lo.value->lower());
    }
    // Refine until the isolating intervals separate: (lo.upper, hi.lower) lies inside the part.
    Rational width(1);
    while (lo.value->upper() >= hi.value->lower()) {
      DOB_RETURN_IF_ERROR(lo.value->RefineToWidth(width, deadline));
      DOB_RETURN_IF_ERROR(hi.value->RefineToWidth(width, deadline));
      width /= 2;
    }
  }
  const Rational* l = lo.value ? &lo.value->upper() : nullptr;
  const Rational* h = hi.value ? &hi.value->lower() : nullptr;
  Rational best = SimplestRationalBetween(l, h);
  if (lo.inclusive && lo.value && lo.value->is_rational() && !Simpler(best, lo.value->lower())) best = lo.value->lower();
  if (hi.inclusive && hi.value && hi.value->is_rational() && Simpler(hi.value->lower(), best)) best = hi.value->lower();
  return std::optional<Rational>(std::move(best));
}

// A rational g in the first (leftmost) part of [min, max] outside the stable set that has one.
// DeadlineExceeded only.
StatusOr<std::optional<Rational>> FirstUnstableSample(const std::vector<FreeInterval>& set,
                                                      const std::optional<Rational>& min,
                                                      const std::optional<Rational>& max, const Deadline& deadline) {
  End lo;
  if (min) lo = {AlgebraicNumber(*min), true};
  for (const auto& iv : set) {
    if (iv.from) {
      DOB_ASSIGN_OR_RETURN(std::optional<Rational> x, SampleOfPart(lo, End{iv.from->value, !iv.from_closed}, deadline));
      if (x) return x;
    }
    if (!iv.to) return std::optional<Rational>();  // the set reaches +∞
    lo = {iv.to->value, !iv.to_closed};
  }
  End hi;
  if (max) hi = {AlgebraicNumber(*max), true};
  return SampleOfPart(lo, hi, deadline);
}

// "at q1 = -1, q2 = 0: <condition>"; the free value first when there is one.
std::string WitnessText(const Witness& w, const std::string& free_name, const std::optional<Rational>& free_value) {
  std::string where;
  if (free_value) where = free_name + " = " + ToString(*free_value);
  for (const auto& [name, value] : w.parameters) where += (where.empty() ? "" : ", ") + name + " = " + ToString(value);
  const std::string what = w.violates.empty() ? "the member is not Hurwitz" : w.violates;
  return where.empty() ? what : "at " + where + ": " + what;
}

// The witness's point extended to every parameter of the request, in its order (constants at
// their value; parameters that occur nowhere at their minimum, where any value would do).
void CompleteWitnessPoint(const FamilyProblem& p, Witness& w) {
  std::vector<std::pair<std::string, Rational>> full;
  for (const auto& q : p.parameters) {
    auto it = std::find_if(w.parameters.begin(), w.parameters.end(), [&](const auto& e) { return e.first == q.name; });
    full.emplace_back(q.name, it != w.parameters.end() ? it->second : q.lo);
  }
  w.parameters = std::move(full);
}

StatusOr<std::vector<FreeInterval>> FreeStableSet(const PolynomialFamily& f, Method method,
                                                  const std::optional<Rational>& a, const std::optional<Rational>& b,
                                                  const Deadline& deadline, FamilyResult& result) {
  std::vector<FreeInterval> pieces;
  const auto add = [&](std::vector<FreeInterval> more) {
    for (auto& x : more) pieces.push_back(std::move(x));
  };
  const auto run = [&](const Rational& offset, const Rational& scale,
                       const std::optional<Rational>& cut) -> StatusOr<std::vector<FreeInterval>> {
    DOB_RETURN_IF_ERROR(deadline.Check("the substitution of the free parameter"));
    const PolynomialFamily mapped = MapFree(f, offset, scale);
    DOB_RETURN_IF_ERROR(deadline.Check("the substitution of the free parameter"));
    DOB_ASSIGN_OR_RETURN(StableSetOfFamily r, RunSolver(mapped, result.structure, method, deadline));
    result.exact = result.exact && r.exact;
    result.critical_points += r.critical_points;
    if (cut) {
      r.set = Intersect(r.set, StableSetInG0{{{Boundary{AlgebraicNumber(Rational(0)), {}}, Boundary{AlgebraicNumber(*cut), {}}}}});
    }
    DOB_RETURN_IF_ERROR(deadline.Check("the analysis of one side of the range"));
    return MapBack(r.set, offset, scale);
  };
  const auto stable_at = [&](const Rational& g) -> StatusOr<bool> {
    DOB_RETURN_IF_ERROR(deadline.Check("the tests of the range's ends"));
    return StableWithoutFree(FixFree(f, g), method, deadline, result);
  };

  if (a) {
    DOB_ASSIGN_OR_RETURN(bool at_a, stable_at(*a));
    if (at_a) pieces.push_back(Point(*a));
    if (!b || *a < *b) {
      std::optional<Rational> cut;
      if (b) cut = *b - *a;
      DOB_ASSIGN_OR_RETURN(std::vector<FreeInterval> inside, run(*a, 1, cut));
      add(std::move(inside));
      if (b) {
        DOB_ASSIGN_OR_RETURN(bool at_b, stable_at(*b));
        if (at_b) pieces.push_back(Point(*b));
      }
    }
  } else if (b) {
    DOB_ASSIGN_OR_RETURN(std::vector<FreeInterval> inside, run(*b, -1, std::nullopt));
    add(std::move(inside));
    DOB_ASSIGN_OR_RETURN(bool at_b, stable_at(*b));
    if (at_b) pieces.push_back(Point(*b));
  } else {
    DOB_ASSIGN_OR_RETURN(std::vector<FreeInterval> negative, run(0, -1, std::nullopt));
    add(std::move(negative));
    DOB_ASSIGN_OR_RETURN(bool at_0, stable_at(0));
    if (at_0) pieces.push_back(Point(0));
    DOB_ASSIGN_OR_RETURN(std::vector<FreeInterval> positive, run(0, 1, std::nullopt));
    add(std::move(positive));
  }
  return Merge(std::move(pieces));
}

bool CoversRange(const std::vector<FreeInterval>& set, const std::optional<Rational>& a, const std::optional<Rational>& b) {
  if (set.size() != 1) return false;
  const FreeInterval& iv = set.front();
  const auto at = [](const std::optional<Boundary>& x, const Rational& v) {
    return x && x->value.is_rational() && x->value.lower() == v;
  };
  const bool left = a ? at(iv.from, *a) && iv.from_closed : !iv.from;
  const bool right = b ? at(iv.to, *b) && iv.to_closed : !iv.to;
  return left && right;
}

// Whether g lies in the exact stable set (an end counts where that interval is closed).
bool InStableSet(const std::vector<FreeInterval>& set, const Rational& g) {
  const AlgebraicNumber x(g);
  for (const auto& iv : set) {
    const int from = iv.from ? Compare(x, iv.from->value) : 1;
    const int to = iv.to ? Compare(x, iv.to->value) : -1;
    if ((from > 0 || (from == 0 && iv.from_closed)) && (to < 0 || (to == 0 && iv.to_closed))) return true;
  }
  return false;
}

std::string Join(const std::vector<Rational>& values) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : ", ") + ToString(v);
  return out;
}

std::string Short(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

using Clock = std::chrono::steady_clock;  // elapsed_ms only

// The worst-case search on `f`: once at g = 0 without a free parameter (the family does not
// use g), else at each of `values` in order until a member is verified; the effort is summed
// over the runs and the verified member, if any, goes to `witness`. Each run gets what is left
// of the deadline, and the deadline is checked after it: a run the deadline cut short has not
// earned "no counterexample found".
StatusOr<FamilySearch> RunSearch(const PolynomialFamily& f, const std::optional<FreeParameter>& free,
                                 const std::vector<Rational>& values, const WorstCaseOptions& base, const Deadline& deadline, std::optional<Witness>& witness) {
  FamilySearch out;
  out.seed = base.seed;
  const std::vector<Rational> at = free ? values : std::vector<Rational>{Rational(0)};
  for (std::size_t i = 0; i < at.size(); ++i) {
    const Rational& g = at[i];
    DOB_RETURN_IF_ERROR(deadline.Check("the worst-case search"));
    WorstCaseOptions o = base;
    o.deadline = deadline;
    DOB_ASSIGN_OR_RETURN(WorstCaseResult r, SearchDestabilisingMember(f, g, o));
    DOB_RETURN_IF_ERROR(deadline.Check("the worst-case search"));
    out.evaluations += r.evaluations;
    out.exact_checks += r.exact_checks;
    out.solver = r.solver;
    out.message = free ? "at " + free->name + " = " + ToString(g) + ": " + r.message : r.message;
    if (free) out.free_values.push_back(g);
    if (i == 0 || r.best_abscissa > out.best_abscissa) {
      out.best_abscissa = r.best_abscissa;
      out.best_point = r.best_point;
      if (free) out.best_free_value = g;
    }
    if (r.witness) {
      out.found = true;
      if (free) out.found_at = g;
      witness = std::move(r.witness);
      break;
    }
  }
  return out;
}

// "no counterexample found: ..." with the search's effort, for a reason.
std::string NoCounterexampleText(const FamilySearch& s, const std::optional<FreeParameter>& free) {
  std::string where = free ? ", at " + free->name + " = " + Join(s.free_values) : std::string();
  return "no counterexample found: the numeric worst-case search (" + std::to_string(s.evaluations) +
         " evaluations, seed " + std::to_string(s.seed) + where +
         ") found no member that is not Hurwitz; the largest real part of a root it found is " + Short(s.best_abscissa) +
         " (evidence, not a proof, of robust stability)";
}

// FamilyOptions::margin: ρ of an interval or affine family (it has no free parameter here, so
// g0 = 0 is as good as any value); a note instead for a structure margins do not cover.
// Milliseconds of floating point: the deadline is looked at after it.
Status AddMargin(const PolynomialFamily& family, FamilyResult& result, const Deadline& deadline) {
  result.margin_requested = true;
  StatusOr<PreparedMargin> prepared = PrepareMargin(family);
  if (!prepared.ok()) {
    if (prepared.status().code() != StatusCode::kUnsupported) return prepared.status();
    result.notes.push_back("no margin: " + prepared.status().message());
    return Status::Ok();
  }
  result.margin = RobustnessMargin(*prepared, 0);
  return deadline.Check("the margin");
}

// Not robustly stable (interval or affine family): a member that shows it, and the reason in
// words. `unstable_at`: with a free parameter, a rational g outside the stable set, if any.
Status ExplainInstability(const FamilyProblem& problem, bool interval, const std::optional<Rational>& unstable_at,
                          const Deadline& deadline, FamilyResult& result) {
  const PolynomialFamily& family = result.family;
  DOB_RETURN_IF_ERROR(deadline.Check("the witness search"));
  if (!problem.free || unstable_at) {
    const PolynomialFamily at = problem.free ? FixFree(family, *unstable_at) : family;
    std::optional<Witness> w = DegreeDropWitness(at);
    if (!w) {
      DOB_ASSIGN_OR_RETURN(w, FindWitness(at, 1, interval, deadline));
    }
    if (w) {
      CompleteWitnessPoint(problem, *w);
      result.witness = std::move(w);
      if (problem.free) result.witness_free_value = unstable_at;
    } else {
      result.notes.push_back("no witness was found at the sample point (an inconsistency: please report it)");
    }
  }
  const std::optional<std::pair<Rational, Rational>> lead = FixedLeadingRange(family);
  const bool degree_drop = lead && lead->first <= 0 && lead->second >= 0;
  if (degree_drop) {
    result.reason = "degree drop: the leading coefficient's range [" + ToString(lead->first) + ", " +
                    ToString(lead->second) + "] contains 0" +
                    (problem.free ? " for every " + problem.free->name : std::string());
  } else if (!problem.free) {
    result.reason = "not every member is Hurwitz" +
                    (result.witness ? ": " + WitnessText(*result.witness, {}, std::nullopt) : std::string());
  } else {
    result.reason = std::string(result.stable_set.empty()
                                    ? "no value of " + problem.free->name + " in the range makes the family robustly stable"
                                    : "the family is robustly stable only on part of the range") +
                    (result.witness ? "; " + WitnessText(*result.witness, problem.free->name, result.witness_free_value)
                                    : std::string());
  }
  if (problem.free && !unstable_at) {
    result.notes.push_back("the family fails only at isolated irrational values of " + problem.free->name +
                           " (the ends of the stable intervals): no rational witness");
  }
  return Status::Ok();
}

}  // namespace

StatusOr<FamilyResult> AnalyzeFamily(const FamilyProblem& problem, const FamilyOptions& options) {
  const auto start = Clock::now();
  DOB_RETURN_IF_ERROR(options.Validate());
  DOB_RETURN_IF_ERROR(ValidateFamilyProblem(problem, options.limits));
  if (options.margin && problem.free) {
    return InvalidArgument("a margin needs a family without a free parameter: ρ scales the parameter box at one "
                           "member of the family; drop \"free\" or fix its value",
                           "margin");
  }
  const Deadline& deadline = options.deadline;

  FamilyResult result;
  result.has_free = problem.free.has_value();
  if (problem.free) {
    result.free_name = problem.free->name;
    result.free_min = problem.free->min;
    result.free_max = problem.free->max;
  }
  DOB_RETURN_IF_ERROR(deadline.Check("the validation of the family"));
  result.family = BuildFamily(problem, result.notes);
  const PolynomialFamily& family = result.family;
  DOB_RETURN_IF_ERROR(deadline.Check("the building of the family"));
  result.structure = ClassifyStructure(family);
  DOB_RETURN_IF_ERROR(deadline.Check("the classification of the family"));
  const auto finish = [&]() -> StatusOr<FamilyResult> {
    result.elapsed_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return std::move(result);
  };
  const std::vector<Rational> search_values =
      problem.free ? SearchFreeValues(problem.free->min, problem.free->max) : std::vector<Rational>{};

  if (result.structure == FamilyStructure::kMultilinear || result.structure == FamilyStructure::kPolynomial) {
    // No exact theorem: the search decides when it finds a member, and only then.
    const char* structure_reason =
        result.structure == FamilyStructure::kMultilinear ? kMultilinearReason : kPolynomialReason;
    result.method = Method::kNumeric;
    std::optional<Witness> w;
    DOB_ASSIGN_OR_RETURN(result.search, RunSearch(family, problem.free, search_values, options.search, deadline, w));
    if (w) {
      CompleteWitnessPoint(problem, *w);
      result.robustly_stable = false;
      result.exact = true;  // the member is verified exactly; only finding it was numeric
      result.witness = std::move(w);
      result.witness_free_value = result.search->found_at;
      result.reason = "a destabilising member found by the numeric worst-case search and verified exactly: " +
                      WitnessText(*result.witness, result.free_name, result.witness_free_value);
    } else {
      result.reason = NoCounterexampleText(*result.search, problem.free) + "; " + structure_reason;
    }
    if (problem.free) {
      result.notes.push_back(std::string("no stable set in ") + problem.free->name + " for a " +
                             FamilyStructureName(result.structure) + " family: the search ran at " + problem.free->name +
                             " = " + Join(result.search->free_values) + " only");
    }
    if (options.margin) DOB_RETURN_IF_ERROR(AddMargin(family, result, deadline));
    return finish();
  }
  const bool interval = result.structure == FamilyStructure::kInterval;
  const Method method = *ChooseMethod(Method::kAuto, result.structure);
  result.method = method;
  if (Status limits = StableSetMethodFor(method).CheckLimits(family, options.limits); !limits.ok()) {
    return LimitExceeded("the family is affine in " + limits.message(), "parameters");
  }
  result.exact = true;

  // The verdict, and a rational value of the free parameter where the family is unstable.
  std::optional<Rational> unstable_at;
  if (!problem.free) {
    DOB_ASSIGN_OR_RETURN(bool stable, StableWithoutFree(family, method, deadline, result));
    result.robustly_stable = stable;
  } else {
    DOB_ASSIGN_OR_RETURN(result.stable_set,
                         FreeStableSet(family, method, result.free_min, result.free_max, deadline, result));
    result.robustly_stable = CoversRange(result.stable_set, result.free_min, result.free_max);
    if (!*result.robustly_stable) {
      DOB_ASSIGN_OR_RETURN(unstable_at, FirstUnstableSample(result.stable_set, result.free_min, result.free_max, deadline));
    }
  }
  if (!*result.robustly_stable) DOB_RETURN_IF_ERROR(ExplainInstability(problem, interval, unstable_at, deadline, result));
  if (options.margin) DOB_RETURN_IF_ERROR(AddMargin(family, result, deadline));

  if (options.method == Method::kNumeric) {
    // A cross-check only: the exact answer stands; a verified member inside what it calls
    // stable would be a fault in one of the two paths.
    std::optional<Witness> w;
    DOB_ASSIGN_OR_RETURN(result.search, RunSearch(family, problem.free, search_values, options.search, deadline, w));
    result.notes.push_back(std::string("the numeric worst-case search ran as a cross-check; the verdict is the exact ") +
                           MethodName(method) + " one");
    const bool contradicts =
        w && (problem.free ? InStableSet(result.stable_set, *result.search->found_at) : *result.robustly_stable);
    if (contradicts) {
      result.notes.push_back("the numeric search verified an unstable member (" +
                             WitnessText(*w, result.free_name, result.search->found_at) +
                             ") where the exact analysis finds the family robustly stable: an inconsistency, please "
                             "report it");
    }
  }
  return finish();
}

}  // namespace dob
