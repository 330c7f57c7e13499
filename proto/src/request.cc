#include "proto/request.h"

#include "detail/json_fields.h"
#include "detail/polynomial_fields.h"
#include "proto/wire_pointer.h"

#include <algorithm>
#include <climits>
#include <initializer_list>
#include <utility>

namespace dob {
namespace {

constexpr const char* kStage = "the decoding of the request";

StatusOr<Plant> DecodePlant(const JsonNode& n, const DecodeLimits& limits, const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(RequireKind(n, JsonNode::Kind::kObject, "/plant", "an object {\"numerator\", \"denominator\"}"));
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, "/plant", {"numerator", "denominator"}));
  Plant plant;
  DOB_ASSIGN_OR_RETURN(const JsonNode* num, RequiredMember(n, "/plant", "numerator"));
  DOB_ASSIGN_OR_RETURN(plant.numerator, DecodeUncertainPolynomial(*num, "plant.numerator", limits, deadline));
  DOB_ASSIGN_OR_RETURN(const JsonNode* den, RequiredMember(n, "/plant", "denominator"));
  DOB_ASSIGN_OR_RETURN(plant.denominator, DecodeUncertainPolynomial(*den, "plant.denominator", limits, deadline));
  return plant;
}

StatusOr<NominalModel> DecodeNominal(const JsonNode& n, const DecodeLimits& limits, const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(RequireKind(n, JsonNode::Kind::kObject, "/nominal", "an object {\"numerator\", \"denominator\"}"));
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, "/nominal", {"numerator", "denominator"}));
  const char* why = "the nominal model Gn is what the DOb inverts, so it must be exact";
  NominalModel nominal;
  DOB_ASSIGN_OR_RETURN(const JsonNode* num, RequiredMember(n, "/nominal", "numerator"));
  DOB_ASSIGN_OR_RETURN(nominal.numerator, DecodeExactPolynomial(*num, "nominal.numerator", limits, why, deadline));
  DOB_ASSIGN_OR_RETURN(const JsonNode* den, RequiredMember(n, "/nominal", "denominator"));
  DOB_ASSIGN_OR_RETURN(nominal.denominator, DecodeExactPolynomial(*den, "nominal.denominator", limits, why, deadline));
  return nominal;
}

StatusOr<Controller> DecodeController(const JsonNode& n, const DecodeLimits& limits, const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(RequireKind(n, JsonNode::Kind::kObject, "/controller",
                                  "an object {\"pid\": {...}} or {\"numerator\", \"denominator\"}"));
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, "/controller", {"pid", "numerator", "denominator"}));
  const JsonNode* pid = n.Find("pid");
  if (pid != nullptr) {
    if (n.members.size() != 1) {
      return InvalidArgument("give either \"pid\" or \"numerator\"/\"denominator\", not both", "/controller");
    }
    DOB_RETURN_IF_ERROR(RequireKind(*pid, JsonNode::Kind::kObject, "/controller/pid", "an object {\"kp\", \"ki\", \"kd\"}"));
    DOB_RETURN_IF_ERROR(OnlyKnownMembers(*pid, "/controller/pid", {"kp", "ki", "kd"}));
    Rational gains[3];
    const char* names[3] = {"kp", "ki", "kd"};
    for (int i = 0; i < 3; ++i) {
      const JsonNode* g = pid->Find(names[i]);
      if (g == nullptr) continue;  // a missing gain is 0
      const std::string pointer = std::string("/controller/pid/") + names[i];
      if (g->kind == JsonNode::Kind::kArray) {
        return InvalidArgument("controller gains are exact: an interval is not allowed", pointer);
      }
      DOB_ASSIGN_OR_RETURN(gains[i], DecodeNumber(*g, pointer, limits.number));
    }
    return Controller::Pid(gains[0], gains[1], gains[2]);
  }
  const char* why = "the controller is designed, not uncertain";
  Controller c;
  DOB_ASSIGN_OR_RETURN(const JsonNode* num, RequiredMember(n, "/controller", "numerator"));
  DOB_ASSIGN_OR_RETURN(const JsonNode* den, RequiredMember(n, "/controller", "denominator"));
  DOB_ASSIGN_OR_RETURN(c.numerator, DecodeExactPolynomial(*num, "controller.numerator", limits, why, deadline));
  DOB_ASSIGN_OR_RETURN(c.denominator, DecodeExactPolynomial(*den, "controller.denominator", limits, why, deadline,
                                                            "the controller denominator is zero: C(s) would be undefined"));
  return c;
}

StatusOr<DobFilter> DecodeDob(const JsonNode& n, const DecodeLimits& limits) {
  DOB_RETURN_IF_ERROR(RequireKind(n, JsonNode::Kind::kObject, "/dob", "an object {\"order\": n, \"denominator\": [...]}"));
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, "/dob", {"order", "denominator"}));
  DobFilter dob;
  if (const JsonNode* den = n.Find("denominator")) {
    DOB_RETURN_IF_ERROR(RequireKind(*den, JsonNode::Kind::kArray, "/dob/denominator",
                                    "an array [c_{n−1}, …, c_1] of exact numbers"));
    for (std::size_t i = 0; i < den->items.size(); ++i) {
      const std::string pointer = "/dob/denominator/" + std::to_string(i);
      if (den->items[i].kind == JsonNode::Kind::kArray) {
        return InvalidArgument("the DOb filter is designed, not uncertain: an interval is not allowed", pointer);
      }
      DOB_ASSIGN_OR_RETURN(Rational c, DecodeNumber(den->items[i], pointer, limits.number));
      dob.denominator.push_back(c);
    }
  }
  const JsonNode* order = n.Find("order");
  if (order == nullptr) {
    if (!dob.denominator.empty()) dob.order = static_cast<int>(dob.denominator.size()) + 1;
    return dob;
  }
  // Shape only: a whole number. Its range is the model's rule (core/model.h ValidateProblem); a
  // value beyond an int is held at the int's end, which that rule refuses with the same message.
  const std::string allowed = "the DOb order is a whole number (1 for Q = g0/(s+g0))";
  if (order->kind != JsonNode::Kind::kNumber) return InvalidArgument(allowed + ", got " + Kind(*order), "/dob/order");
  StatusOr<Rational> q = ParseRational(order->text);
  if (!q.ok() || q->get_den() != 1) return InvalidArgument(allowed + ", got " + order->text, "/dob/order");
  const Integer& whole = q->get_num();
  dob.order = whole > INT_MAX ? INT_MAX : whole < INT_MIN ? INT_MIN : static_cast<int>(whole.get_si());
  return dob;
}

StatusOr<Method> DecodeMethod(const JsonNode& n) {
  const std::string allowed = "allowed: \"auto\", \"kharitonov\", \"edge\", \"numeric\"";
  if (n.kind != JsonNode::Kind::kString) return InvalidArgument("expected a string; " + allowed, "/method");
  for (Method m : {Method::kAuto, Method::kKharitonov, Method::kEdge, Method::kNumeric}) {
    if (n.text == MethodName(m)) return m;
  }
  return InvalidArgument("unknown method \"" + n.text + "\"; " + allowed, "/method");
}

// "plots": true / false, or {"points": N} with 8 ≤ N ≤ 2000 (PlotOptions' limits); nullopt = no plots.
StatusOr<std::optional<int>> DecodePlots(const JsonNode& n, const DecodeLimits& limits) {
  constexpr int kDefaultBudget = 160;
  if (n.kind == JsonNode::Kind::kBool) return n.boolean ? std::optional<int>(kDefaultBudget) : std::nullopt;
  if (n.kind != JsonNode::Kind::kObject) {
    return InvalidArgument("expected true, false or {\"points\": N}", "/plots");
  }
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, "/plots", {"points"}));
  const JsonNode* points = n.Find("points");
  if (!points) return std::optional<int>(kDefaultBudget);
  DOB_ASSIGN_OR_RETURN(Rational v, DecodeNumber(*points, "/plots/points", limits.number));
  if (v.get_den() != 1 || v < 8 || v > 2000) {
    return InvalidArgument("the point budget is a whole number from 8 to 2000 (points per curve)", "/plots/points");
  }
  return std::optional<int>(static_cast<int>(v.get_num().get_si()));
}

// An array of bandwidths (exact numbers). Their meaning — how many, each > 0 — is
// AnalysisOptions::Validate's (solvers/analyze.h); the body limit bounds the array here.
StatusOr<std::vector<Rational>> DecodeBandwidths(const JsonNode& n, const std::string& pointer, const DecodeLimits& limits,
                                                 const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(RequireKind(n, JsonNode::Kind::kArray, pointer, "an array of bandwidths g0 > 0"));
  std::vector<Rational> out;
  for (std::size_t i = 0; i < n.items.size(); ++i) {
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    DOB_ASSIGN_OR_RETURN(Rational g0, DecodeNumber(n.items[i], pointer + "/" + std::to_string(i), limits.number));
    out.push_back(std::move(g0));
  }
  return out;
}

StatusOr<std::vector<Loop>> DecodeRequire(const JsonNode& n) {
  DOB_RETURN_IF_ERROR(RequireKind(n, JsonNode::Kind::kArray, "/require", "an array of loop names"));
  if (n.items.empty()) return InvalidArgument("name at least one loop: \"inner\", \"outer\"", "/require");
  std::vector<Loop> loops;
  for (std::size_t i = 0; i < n.items.size(); ++i) {
    const JsonNode& item = n.items[i];
    const std::string pointer = "/require/" + std::to_string(i);
    if (item.kind != JsonNode::Kind::kString || (item.text != "inner" && item.text != "outer")) {
      return InvalidArgument("a loop is \"inner\" or \"outer\"", pointer);
    }
    Loop l = item.text == "inner" ? Loop::kInner : Loop::kOuter;
    if (std::find(loops.begin(), loops.end(), l) != loops.end()) return InvalidArgument("loop named twice", pointer);
    loops.push_back(l);
  }
  return loops;
}

}  // namespace

StatusOr<GLowerRequest> DecodeGLowerRequest(const JsonNode& root, const DecodeLimits& limits, const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(deadline.Check(kStage));
  DOB_RETURN_IF_ERROR(RequireKind(root, JsonNode::Kind::kObject, "", "a JSON object"));
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(root, "", {"plant", "nominal", "controller", "dob", "method", "require", "at_g0", "margins", "cross_check", "plots"}));
  return DecodeGLowerMembers(root, limits, deadline);
}

StatusOr<GLowerRequest> DecodeGLowerMembers(const JsonNode& root, const DecodeLimits& limits, const Deadline& deadline) {
  GLowerRequest r;
  DOB_ASSIGN_OR_RETURN(const JsonNode* plant, RequiredMember(root, "", "plant"));
  DOB_ASSIGN_OR_RETURN(r.problem.plant, DecodePlant(*plant, limits, deadline));
  DOB_ASSIGN_OR_RETURN(const JsonNode* nominal, RequiredMember(root, "", "nominal"));
  DOB_ASSIGN_OR_RETURN(r.problem.nominal, DecodeNominal(*nominal, limits, deadline));
  DOB_ASSIGN_OR_RETURN(const JsonNode* controller, RequiredMember(root, "", "controller"));
  DOB_ASSIGN_OR_RETURN(r.problem.controller, DecodeController(*controller, limits, deadline));
  if (const JsonNode* dob = root.Find("dob")) {
    DOB_ASSIGN_OR_RETURN(r.problem.dob, DecodeDob(*dob, limits));
  }
  if (const JsonNode* method = root.Find("method")) {
    DOB_ASSIGN_OR_RETURN(r.options.method, DecodeMethod(*method));
  }
  if (const JsonNode* require = root.Find("require")) {
    DOB_ASSIGN_OR_RETURN(r.problem.require, DecodeRequire(*require));
  }
  if (const JsonNode* at = root.Find("at_g0")) {
    DOB_ASSIGN_OR_RETURN(r.options.at_g0, DecodeBandwidths(*at, "/at_g0", limits, deadline));
  }
  if (const JsonNode* cross = root.Find("cross_check")) {
    if (cross->kind != JsonNode::Kind::kBool) return InvalidArgument("expected true or false", "/cross_check");
    r.options.cross_check = cross->boolean;
  }
  if (const JsonNode* plots = root.Find("plots")) {
    DOB_ASSIGN_OR_RETURN(r.plots, DecodePlots(*plots, limits));
  }
  if (const JsonNode* margins = root.Find("margins")) {
    DOB_RETURN_IF_ERROR(RequireKind(*margins, JsonNode::Kind::kObject, "/margins", "an object {\"g0\": [...]}"));
    DOB_RETURN_IF_ERROR(OnlyKnownMembers(*margins, "/margins", {"g0"}));
    DOB_ASSIGN_OR_RETURN(const JsonNode* g0, RequiredMember(*margins, "/margins", "g0"));
    DOB_ASSIGN_OR_RETURN(r.options.margins_g0, DecodeBandwidths(*g0, "/margins/g0", limits, deadline));
  }
  return r;
}

StatusOr<GLowerRequest> DecodeGLowerRequest(std::string_view body, const DecodeLimits& limits, const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(deadline.Check(kStage));
  DOB_ASSIGN_OR_RETURN(JsonNode root, ParseJson(body, limits.json));
  return DecodeGLowerRequest(root, limits, deadline);
}

}  // namespace dob
