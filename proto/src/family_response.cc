#include "proto/family_response.h"

#include <nlohmann/json.hpp>

#include "detail/exact_json.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/model.h"

namespace dob {
namespace {

using json = nlohmann::ordered_json;

// The same forms as the g-lower response's *_exact fields, under the request's deadline.
StatusOr<std::pair<double, json>> ExactForms(const AlgebraicNumber& x, const Deadline& deadline) {
  DOB_ASSIGN_OR_RETURN(detail::ExactForms forms, detail::ComputeExactForms(x, deadline));
  return std::pair<double, json>(forms.value, std::move(forms.exact));
}

// The conditions' descriptions, each once. Without parameters the four Kharitonov polynomials
// are the one member: `single_member` drops their labels.
json ConditionsJson(const std::vector<BoundaryCondition>& conditions, bool single_member) {
  json out = json::array();
  std::vector<std::string> seen;
  for (const auto& c : conditions) {
    std::string text = c.Describe();
    if (single_member && c.source == BoundaryCondition::Source::kKharitonov) {
      const std::size_t colon = text.find(": ");
      if (colon != std::string::npos) text.erase(0, colon + 2);
    }
    if (std::find(seen.begin(), seen.end(), text) != seen.end()) continue;
    seen.push_back(text);
    out.push_back(text);
  }
  return out;
}

json Optional(const std::optional<Rational>& q) { return q ? json(ToString(*q)) : json(nullptr); }

json WitnessJson(const Witness& w, const std::optional<Rational>& free_value, bool has_free) {
  json out;
  if (has_free) out["free_value"] = Optional(free_value);
  json parameters = json::object();
  for (const auto& [name, value] : w.parameters) parameters[name] = ToString(value);
  out["parameters"] = std::move(parameters);
  json polynomial = json::array();
  for (auto it = w.polynomial.rbegin(); it != w.polynomial.rend(); ++it) polynomial.push_back(ToString(*it));
  out["polynomial"] = std::move(polynomial);  // descending powers of s
  out["violates"] = w.violates;
  out["marginal"] = w.marginal;
  json roots = json::array();
  for (const auto& r : w.roots) {
    const auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    roots.push_back(json::array({number(r.real()), number(r.imag())}));
  }
  out["roots"] = std::move(roots);
  return out;
}

// DeadlineExceeded when the deadline passes during an endpoint's refinement.
StatusOr<json> StableSetJson(const std::vector<FreeInterval>& set, bool single_member, const Deadline& deadline) {
  json out = json::array();
  for (const auto& iv : set) {
    json e;
    std::optional<std::pair<double, json>> from, to;
    if (iv.from) {
      DOB_ASSIGN_OR_RETURN(from, ExactForms(iv.from->value, deadline));
    }
    if (iv.to) {
      DOB_ASSIGN_OR_RETURN(to, ExactForms(iv.to->value, deadline));
    }
    e["from"] = from ? json(from->first) : json(nullptr);
    e["to"] = to ? json(to->first) : json(nullptr);
    e["from_closed"] = iv.from_closed;
    e["to_closed"] = iv.to_closed;
    e["from_exact"] = from ? std::move(from->second) : json(nullptr);
    e["to_exact"] = to ? std::move(to->second) : json(nullptr);
    e["from_conditions"] = iv.from ? ConditionsJson(iv.from->conditions, single_member) : json::array();
    e["to_conditions"] = iv.to ? ConditionsJson(iv.to->conditions, single_member) : json::array();
    out.push_back(std::move(e));
  }
  return out;
}

json Finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json SearchJson(const FamilySearch& s, const FamilyResult& r) {
  json out;
  out["found"] = s.found;
  out["evaluations"] = s.evaluations;
  out["exact_checks"] = s.exact_checks;
  out["solver"] = s.solver;
  out["best_abscissa"] = Finite(s.best_abscissa);
  json point = json::object();
  for (std::size_t j = 0; j < s.best_point.size() && j < r.family.parameters.size(); ++j) {
    point[r.family.parameters[j].name] = Finite(s.best_point[j]);
  }
  out["best_point"] = std::move(point);
  if (r.has_free) {
    json values = json::array();
    for (const auto& g : s.free_values) values.push_back(ToString(g));
    out["free_values"] = std::move(values);
    out["best_free_value"] = Optional(s.best_free_value);
    out["found_at"] = Optional(s.found_at);
  }
  out["seed"] = s.seed;
  out["message"] = s.message;
  out["numeric"] = true;
  return out;
}

json MarginJson(const Margin& m) {
  // ω is a number only where it is a finite crossing frequency (or 0 at ω = 0).
  const bool has_frequency = m.cause == MarginCause::kCrossing || m.cause == MarginCause::kZeroFrequency;
  return json{{"value", m.value ? Finite(*m.value) : json(nullptr)},
              {"frequency", has_frequency ? Finite(m.frequency) : json(nullptr)},
              {"cause", MarginCauseName(m.cause)},
              {"numeric", true}};
}

}  // namespace

StatusOr<std::string> EncodeFamilyResult(const FamilyResult& r, const WrittenDegrees& written, int indent,
                                         const Deadline& deadline) {
  constexpr const char* kStage = "the encoding of the response";
  DOB_RETURN_IF_ERROR(deadline.Check(kStage));
  json out;
  out["robustly_stable"] = r.robustly_stable ? json(*r.robustly_stable) : json(nullptr);
  out["structure"] = FamilyStructureName(r.structure);
  out["method"] = r.method ? json(MethodName(*r.method)) : json(nullptr);
  out["exact"] = r.exact;
  out["reason"] = r.reason.empty() ? json(nullptr) : json(r.reason);
  out["witness"] = r.witness ? WitnessJson(*r.witness, r.witness_free_value, r.has_free) : json(nullptr);
  out["free"] = r.has_free ? json{{"name", r.free_name}, {"range", json::array({Optional(r.free_min), Optional(r.free_max)})}}
                           : json(nullptr);
  if (r.has_stable_set()) {
    DOB_ASSIGN_OR_RETURN(out["stable_set"], StableSetJson(r.stable_set, r.family.parameters.empty(), deadline));
  } else {
    out["stable_set"] = nullptr;
  }
  if (r.search) out["search"] = SearchJson(*r.search, r);
  if (r.margin_requested) out["margin"] = r.margin ? MarginJson(*r.margin) : json(nullptr);
  out["degree"] = r.family.degree();
  std::vector<std::string> names = {"s", r.has_free ? r.free_name : std::string("g")};
  for (const auto& p : r.family.parameters) names.push_back(p.name);
  json coefficients = json::array();
  for (int k = r.family.degree(); k >= 0; --k) {
    const MultiPolynomial& c = r.family.coefficients[static_cast<std::size_t>(k)];
    coefficients.push_back(c.is_zero() ? std::string("0") : c.ToString(names));
  }
  out["characteristic_polynomial"] = std::move(coefficients);
  json parameters = json::array();
  for (const auto& p : r.family.parameters) {
    parameters.push_back(json{{"name", p.name}, {"origin", WirePointer(p.origin, written)}, {"interval", {ToString(p.lo), ToString(p.hi)}}});
  }
  out["parameters"] = std::move(parameters);
  out["notes"] = r.notes;
  out["critical_points"] = r.critical_points;
  out["elapsed_ms"] = r.elapsed_ms;
  DOB_RETURN_IF_ERROR(deadline.Check(kStage));
  return out.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace dob
