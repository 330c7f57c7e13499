#include "proto/response.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "detail/answer_json.h"
#include "detail/exact_json.h"

#include <optional>
#include <utility>
#include <vector>

#include "solvers/exact/kharitonov.h"

namespace dob {
namespace detail {

StatusOr<Json> ExactSetJson(const StableSetInG0& set, ExactFormsMemo& memo, const Deadline& deadline) {
  Json out = Json::array();
  for (const auto& iv : set.intervals) {
    DOB_ASSIGN_OR_RETURN(const ExactFormsMemo::Entry* from, memo.Of(iv.from.value, deadline));
    const ExactFormsMemo::Entry* to = nullptr;
    if (iv.to) {
      DOB_ASSIGN_OR_RETURN(to, memo.Of(iv.to->value, deadline));
    }
    Json e = Json::object();
    e.get_ref<Json::object_t&>().reserve(4);
    Put(e, "from", from->forms.value);
    Put(e, "to", to ? Json(to->forms.value) : Json(nullptr));
    Put(e, "from_exact", from->forms.exact);
    Put(e, "to_exact", to ? to->forms.exact : Json(nullptr));
    out.push_back(std::move(e));
  }
  return out;
}

Json NumericSetJson(const std::vector<NumericInterval>& set) {
  Json out = Json::array();
  for (const auto& iv : set) out.push_back(Json{{"from", iv.from}, {"to", iv.to ? Json(*iv.to) : Json(nullptr)}});
  return out;
}

void PutStanding(Json& out, SetStanding standing, bool decided, const std::string& undecided_reason) {
  Put(out, "stable_set_is", SetStandingName(standing));
  Put(out, "decided", decided);
  if (!decided) Put(out, "undecided_reason", undecided_reason);
}

const char* ConditionKindName(BoundaryCondition::Kind kind) {
  using Kind = BoundaryCondition::Kind;
  switch (kind) {
    case Kind::kConstantTerm: return "constant_coefficient";
    case Kind::kLeadingCoefficient: return "leading_coefficient";
    case Kind::kHurwitzDeterminant: return "hurwitz_determinant";
    case Kind::kGainAtZero: return "gain_at_zero";
    case Kind::kGainAtInfinity: return "gain_at_infinity";
    case Kind::kGainPeak: return "gain_peak";
    case Kind::kGainEverywhere: return "gain_everywhere";
  }
  return "hurwitz_determinant";
}

const char* ConditionSourceName(BoundaryCondition::Source source) {
  using Source = BoundaryCondition::Source;
  switch (source) {
    case Source::kKharitonov: return "kharitonov";
    case Source::kVertex: return "vertex";
    case Source::kEdge: return "edge";
    case Source::kGainBound: return "gain_bound";
  }
  return "kharitonov";
}

Json ConditionJson(const BoundaryCondition& c) {
  using Source = BoundaryCondition::Source;
  const char* kind = ConditionKindName(c.kind);
  Json out = Json::object();
  out.get_ref<Json::object_t&>().reserve(11);
  Put(out, "loop", c.loop ? Json(LoopName(*c.loop)) : Json(nullptr));  // Analyze sets it on every condition
  Put(out, "source", ConditionSourceName(c.source));
  if (c.source == Source::kKharitonov) out["kharitonov_polynomial"] = KharitonovLabelName(c.polynomial);
  if (c.source == Source::kGainBound) Put(out, "constraint", c.constraint ? Json(*c.constraint) : Json(nullptr));
  if (c.source == Source::kVertex || c.source == Source::kEdge) {
    Json fixed = Json::object();
    for (const auto& [name, value] : c.fixed) fixed[name] = ToString(value);
    Put(out, "parameters", std::move(fixed));  // the parameters held at a bound (exact)
  }
  if (c.source == Source::kEdge) {
    Put(out, "varying", c.varying);
    Put(out, "kappa", c.kappa ? Json(*c.kappa) : Json(nullptr));  // numeric position on the edge
    Put(out, "whole_edge", c.whole_edge);
  }
  Put(out, "condition", kind);
  Put(out, "order", c.order);
  if (c.omega) out["omega"] = *c.omega;  // numeric crossing frequency at g_lower
  Put(out, "description", c.Describe());
  return out;
}

Json ConditionsJson(const std::vector<BoundaryCondition>& conditions) {
  Json out = Json::array();
  for (const auto& c : conditions) out.push_back(ConditionJson(c));
  return out;
}

}  // namespace detail

namespace {

using json = nlohmann::ordered_json;
using detail::NumericSetJson;
using detail::Put;
using detail::PutStanding;
using detail::ConditionsJson;

using detail::IntegerJson;
using Forms = detail::ExactForms;

// An object with room for `keys` members: ordered_json keeps them in a vector, which would
// otherwise grow (and move every member) several times per object.
json ObjectFor(std::size_t keys) {
  json out = json::object();
  out.get_ref<json::object_t&>().reserve(keys);
  return out;
}


// Builds one response. The same endpoint appears several times (g_lower, its loop, the
// stable sets), so each number's forms are computed once per response. The refinements run
// under the request's deadline; the first failure is kept (status()) and every number after it
// gets placeholder forms, so the JSON built so far is thrown away by the caller, never sent.
class ResponseWriter {
 public:
  ResponseWriter(const Deadline& deadline, const WrittenDegrees& written) : deadline_(deadline), written_(written) {}

  const Forms& ExactForms(const AlgebraicNumber& x) {
    const detail::ExactFormsMemo::Entry* e = Entry(x);
    return e != nullptr ? e->forms : kPlaceholder.forms;
  }

  // `x` refined to 1e-32 (its decimal forms are then cheap): the summary line's 13 digits.
  const AlgebraicNumber& Refined(const AlgebraicNumber& x) {
    const detail::ExactFormsMemo::Entry* e = Entry(x);
    return e != nullptr ? e->refined : kPlaceholder.refined;
  }

  // OK, or the first deadline failure; looked at between the parts of the response too.
  const Status& status() const { return status_; }
  bool Check(const char* stage) {
    if (status_.ok()) status_ = deadline_.Check(stage);
    return status_.ok();
  }

  json StableSetJson(const StableSetInG0& set) {
    if (!status_.ok()) return json::array();
    StatusOr<json> out = detail::ExactSetJson(set, memo_, deadline_);
    if (!out.ok()) {
      status_ = out.status();
      return json::array();
    }
    return std::move(out).value();
  }

  void PutLowerBound(json& out, const Boundary* g_lower) {  // nullptr: no finite bound
    std::optional<Forms> forms;
    if (g_lower) forms = ExactForms(g_lower->value);
    Put(out, "g_lower", forms ? json(forms->value) : json(nullptr));
    Put(out, "g_lower_exact", forms ? std::move(forms->exact) : json(nullptr));
    Put(out, "limited_by", g_lower ? ConditionsJson(g_lower->conditions) : json::array());
  }

  json LoopJson(const LoopAnalysis& l);

 private:
  // The pointer of a parameter's origin, mapped once: both loops list the plant's parameters.
  // The reference lives until the next call.
  const std::string& Pointer(const std::string& origin) {
    for (const auto& [path, pointer] : pointers_) {
      if (path == origin) return pointer;
    }
    pointers_.emplace_back(origin, WirePointer(origin, written_));
    return pointers_.back().second;
  }

  const detail::ExactFormsMemo::Entry* Entry(const AlgebraicNumber& x) {
    if (!status_.ok()) return nullptr;
    StatusOr<const detail::ExactFormsMemo::Entry*> e = memo_.Of(x, deadline_);
    if (!e.ok()) {
      status_ = e.status();
      return nullptr;
    }
    return *e;
  }

  static inline const detail::ExactFormsMemo::Entry kPlaceholder{AlgebraicNumber(), AlgebraicNumber(),
                                                                   Forms{0, json(nullptr)}};
  const Deadline& deadline_;
  const WrittenDegrees& written_;
  std::vector<std::pair<std::string, std::string>> pointers_;  // origin → pointer
  Status status_;
  detail::ExactFormsMemo memo_;
};

std::vector<std::string> VariableNames(const PolynomialFamily& f) {
  std::vector<std::string> names = {"s", "g0"};
  for (const auto& p : f.parameters) names.push_back(p.name);
  return names;
}

// ω as JSON: a number, or null for ω = ∞ (a degree drop) — JSON has no infinity.
json FrequencyJson(const Margin& m) {
  if (m.cause == MarginCause::kNominalUnstable || m.cause == MarginCause::kUnbounded) return nullptr;
  return std::isinf(m.frequency) ? json(nullptr) : json(m.frequency);
}

json ResponseWriter::LoopJson(const LoopAnalysis& l) {
  json out = ObjectFor(24);
  if (const NumericDetails* numeric = l.found.numeric()) {
    const NumericBound& n = numeric->bound;
    Put(out, "g_lower", n.g_lower ? json(*n.g_lower) : json(nullptr));
    Put(out, "g_lower_exact", nullptr);
    Put(out, "limited_by", json::array());
    if (n.g_lower && *n.g_lower > 0) {
      out["limited_by"].push_back(json{{"cause", MarginCauseName(n.at_g_lower.cause)}, {"omega", FrequencyJson(n.at_g_lower)}});
    }
    Put(out, "stable_set", NumericSetJson(n.stable_set));
    Put(out, "numeric", json{{"tolerance", n.tolerance}, {"margin_evaluations", n.margin_evaluations}});
  } else {
    PutLowerBound(out, l.found.set.LowerBound());
    Put(out, "stable_set", StableSetJson(l.found.set));
  }
  Put(out, "structure", FamilyStructureName(l.structure));
  Put(out, "method", MethodName(l.found.method));
  Put(out, "exact", l.found.exact);
  Put(out, "conservative", l.found.conservative);
  PutStanding(out, l.standing(), l.decided, l.undecided_reason);
  Put(out, "degree", l.family.degree());
  json coefficients = json::array();
  const std::vector<std::string> names = VariableNames(l.family);
  for (int k = l.family.degree(); k >= 0; --k) {
    coefficients.push_back(l.family.coefficients[static_cast<std::size_t>(k)].ToString(names));
  }
  Put(out, "characteristic_polynomial", std::move(coefficients));  // descending powers of s
  json parameters = json::array();
  for (const auto& p : l.family.parameters) {
    json parameter = ObjectFor(3);
    Put(parameter, "name", p.name);
    Put(parameter, "origin", Pointer(p.origin));
    json interval = json::array();
    interval.push_back(ToString(p.lo));
    interval.push_back(ToString(p.hi));
    Put(parameter, "interval", std::move(interval));
    parameters.push_back(std::move(parameter));
  }
  Put(out, "parameters", std::move(parameters));
  json factor = json::array();
  for (int k = l.common_factor.degree(); k >= 0; --k) factor.push_back(ToString(l.common_factor.coefficient(k)));
  json common_factor = ObjectFor(2);
  Put(common_factor, "polynomial", std::move(factor));
  Put(common_factor, "hurwitz", l.common_factor_hurwitz);
  Put(out, "common_factor", std::move(common_factor));
  Put(out, "critical_points", l.found.critical_points);
  if (const auto* edge = std::get_if<EdgeDetails>(&l.found.details)) {
    Put(out, "vertices", edge->vertices);
    Put(out, "edges", edge->edges);
  }
  Put(out, "notes", l.notes);
  if (!l.cross_check.empty() || !l.cross_check_note.empty()) {
    json checks = json::array();
    for (const auto& c : l.cross_check) {
      checks.push_back(json{{"solver", c.solver},
                            {"g0", c.g0 ? json(*c.g0) : json(nullptr)},
                            {"evaluations", c.evaluations},
                            {"converged", c.converged},
                            {"message", c.message}});
    }
    Put(out, "cross_check", json{{"numeric", true}, {"results", std::move(checks)}, {"note", l.cross_check_note.empty() ? json(nullptr) : json(l.cross_check_note)}});
  }
  return out;
}

json WitnessJson(const Witness& w) {
  json parameters = json::object();
  for (const auto& [name, value] : w.parameters) parameters[name] = ToString(value);
  json polynomial = json::array();
  for (auto it = w.polynomial.rbegin(); it != w.polynomial.rend(); ++it) polynomial.push_back(ToString(*it));
  json roots = json::array();
  for (const auto& r : w.roots) roots.push_back(json::array({r.real(), r.imag()}));
  return json{{"parameters", parameters},
              {"polynomial", polynomial},  // descending powers of s, exact
              {"violates", w.violates},
              {"marginal", w.marginal},
              {"roots", roots}};  // numeric [re, im], largest real part first
}

json LoopAtJson(const LoopAtG0& l) {
  json out{{"robustly_stable", l.robustly_stable ? json(*l.robustly_stable) : json(nullptr)}};  // null: not decided
  if (l.robustly_stable != true) {
    Put(out, "witness", l.witness ? WitnessJson(*l.witness) : json(nullptr));
    if (!l.reason.empty()) out["reason"] = l.reason;
  }
  return out;
}

}  // namespace

json CurvesJson(const std::vector<PlotCurve>& curves) {
  json out = json::array();
  for (const auto& c : curves) {
    json t = json::array(), x = json::array(), y = json::array();
    for (const auto& p : c.points) {
      t.push_back(p.t);
      x.push_back(p.x);
      y.push_back(p.y);
    }
    json e{{"loop", LoopName(c.loop)}, {"kind", c.kind}, {"member", c.member}};
    if (c.kind != "margin") e["g0"] = c.g0;
    Put(e, "t", std::move(t));
    Put(e, "x", std::move(x));
    Put(e, "y", std::move(y));
    out.push_back(std::move(e));
  }
  return out;
}

// The stable sets as [from, to] pairs of doubles (to = null for +∞), for the g0 axis of a chart.
json AxisSetJson(const StableSetInG0& set) {
  json out = json::array();
  for (const auto& iv : set.intervals) {
    out.push_back(json::array({iv.from.value.ToDouble(), iv.to ? json(iv.to->value.ToDouble()) : json(nullptr)}));
  }
  return out;
}

json AxisSetJson(const std::vector<NumericInterval>& set) {
  json out = json::array();
  for (const auto& iv : set) out.push_back(json::array({iv.from, iv.to ? json(*iv.to) : json(nullptr)}));
  return out;
}

json PlotsJson(const AnalysisResult& r, const PlotData& p) {
  json sets{{"design", r.numeric ? AxisSetJson(r.numeric->intervals) : AxisSetJson(r.set)}};
  for (const LoopAnalysis* l : {&r.inner, &r.outer}) {
    const NumericDetails* numeric = l->found.numeric();
    sets[LoopName(l->loop)] = numeric ? AxisSetJson(numeric->bound.stable_set) : AxisSetJson(l->found.set);
  }
  return json{{"numeric", true},
              {"mikhailov", CurvesJson(p.mikhailov)},
              {"z", CurvesJson(p.z)},
              {"margin", CurvesJson(p.margin)},
              {"stable_set", sets}};
}

StatusOr<std::string> EncodeAnalysis(const AnalysisResult& r, const WrittenDegrees& written, int indent,
                                     const PlotData* plots, const Deadline& deadline) {
  constexpr const char* kStage = "the encoding of the response";
  ResponseWriter writer(deadline, written);
  if (!writer.Check(kStage)) return writer.status();
  json out = ObjectFor(20);
  if (r.numeric) {
    Put(out, "g_lower", r.numeric->g_lower ? json(*r.numeric->g_lower) : json(nullptr));
    Put(out, "g_lower_exact", nullptr);
    Put(out, "stable_set", NumericSetJson(r.numeric->intervals));
  } else {
    writer.PutLowerBound(out, r.g_lower ? &*r.g_lower : nullptr);
    Put(out, "stable_set", writer.StableSetJson(r.set));
  }
  json require = json::array();
  for (Loop l : r.require) require.push_back(LoopName(l));
  Put(out, "require", std::move(require));
  Put(out, "exact", r.exact());
  Put(out, "conservative", r.conservative());
  PutStanding(out, r.standing(), r.decided, r.undecided_reason);
  json loops = ObjectFor(2);
  Put(loops, "inner", writer.LoopJson(r.inner));
  if (!writer.Check(kStage)) return writer.status();
  Put(loops, "outer", writer.LoopJson(r.outer));
  if (!writer.Check(kStage)) return writer.status();
  Put(out, "loops", std::move(loops));
  if (!r.at_g0.empty()) {
    json at = json::array();
    for (const auto& a : r.at_g0) {
      at.push_back(json{{"g0", ToDouble(a.g0)},
                        {"g0_exact", ToString(a.g0)},
                        {"robustly_stable", a.robustly_stable ? json(*a.robustly_stable) : json(nullptr)},
                        {"loops", json{{"inner", LoopAtJson(a.inner)}, {"outer", LoopAtJson(a.outer)}}}});
    }
    out["at_g0"] = std::move(at);
  }
  if (!r.margins.empty()) {
    json margins = json::array();
    auto value = [](const Margin& m) { return m.value ? json(*m.value) : json(nullptr); };
    for (const auto& m : r.margins) {
      margins.push_back(json{{"g0", ToDouble(m.g0)},
                             {"inner", value(m.inner)},
                             {"outer", value(m.outer)},
                             {"causes", json{{"inner", MarginCauseName(m.inner.cause)}, {"outer", MarginCauseName(m.outer.cause)}}},
                             {"frequencies", json{{"inner", FrequencyJson(m.inner)}, {"outer", FrequencyJson(m.outer)}}}});
    }
    Put(out, "margins", std::move(margins));
    Put(out, "margins_numeric", true);
  }
  if (plots) {
    if (!writer.Check(kStage)) return writer.status();
    Put(out, "plots", PlotsJson(r, *plots));
  }
  Put(out, "warnings", r.warnings);
  Put(out, "hints", r.hints);
  out["as_read"] = json{{"plant", r.as_read.plant}, {"nominal", r.as_read.nominal}, {"controller", r.as_read.controller},
                        {"dob", r.as_read.dob}};
  Put(out, "summary", r.Summary(r.g_lower && !r.numeric ? &writer.Refined(r.g_lower->value) : nullptr));
  Put(out, "elapsed_ms", r.elapsed_ms);
  if (!writer.Check(kStage)) return writer.status();
  return out.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string EncodeProblemDocument(const Status& status, const ProblemType& kind, int indent) {
  json out{{"type", "urn:dob-robust:problem:" + kind.slug}, {"title", kind.title}, {"status", kind.status},
           {"detail", status.message()}};
  if (!status.field().empty()) Put(out, "pointer", status.field());
  // Invalid UTF-8 echoed from a request must not make the problem itself unprintable.
  return out.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace dob
