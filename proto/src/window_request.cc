#include "proto/window_request.h"

#include <string>
#include <utility>

#include "detail/json_fields.h"
#include "detail/polynomial_fields.h"

namespace dob {
namespace {

constexpr const char* kConstraintFields[] = {"unstructured", "performance", "noise", "sensitivity_peak"};

StatusOr<Weight> DecodeWeight(const JsonNode& n, const std::string& field, const DecodeLimits& limits,
                              const Deadline& deadline) {
  const std::string pointer = "/" + field + "/weight";
  DOB_RETURN_IF_ERROR(RequireKind(n, JsonNode::Kind::kObject, pointer, "an object {\"numerator\", \"denominator\"}"));
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, pointer, {"numerator", "denominator"}));
  DOB_ASSIGN_OR_RETURN(const JsonNode* num, RequiredMember(n, pointer, "numerator"));
  DOB_ASSIGN_OR_RETURN(const JsonNode* den, RequiredMember(n, pointer, "denominator"));
  const char* why = "a weight is designed, not uncertain";
  const std::string path = field + ".weight";
  Weight w;
  DOB_ASSIGN_OR_RETURN(w.numerator, DecodeExactPolynomial(*num, path + ".numerator", limits, why, deadline));
  DOB_ASSIGN_OR_RETURN(w.denominator, DecodeExactPolynomial(*den, path + ".denominator", limits, why, deadline));
  return w;
}

StatusOr<std::vector<Loop>> DecodeLoops(const JsonNode& n, const std::string& pointer) {
  DOB_RETURN_IF_ERROR(RequireKind(n, JsonNode::Kind::kArray, pointer, "an array of loop names"));
  std::vector<Loop> loops;
  for (std::size_t i = 0; i < n.items.size(); ++i) {
    const JsonNode& item = n.items[i];
    if (item.kind != JsonNode::Kind::kString || (item.text != "inner" && item.text != "outer")) {
      return InvalidArgument("a loop is \"inner\" or \"outer\"", pointer + "/" + std::to_string(i));
    }
    loops.push_back(item.text == "inner" ? Loop::kInner : Loop::kOuter);
  }
  return loops;  // empty or repeated loops: ValidateWindowConstraint's
}

StatusOr<WindowConstraint> DecodeConstraint(const JsonNode& n, const std::string& field, const std::vector<Loop>& require,
                                            const DecodeLimits& limits, const Deadline& deadline) {
  const std::string pointer = "/" + field;
  DOB_RETURN_IF_ERROR(RequireKind(n, JsonNode::Kind::kObject, pointer, "an object"));
  WindowConstraint c;
  c.loops = require;
  if (field == "sensitivity_peak") {
    DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, pointer, {"limit", "loops"}));
    DOB_ASSIGN_OR_RETURN(const JsonNode* limit, RequiredMember(n, pointer, "limit"));
    DOB_ASSIGN_OR_RETURN(Rational m, DecodeNumber(*limit, pointer + "/limit", limits.number));
    c.kind = SensitivityPeak{std::move(m)};
  } else {
    if (field == "unstructured") {
      DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, pointer, {"weight", "form", "delta", "loops"}));
      if (const JsonNode* form = n.Find("form")) {
        if (form->kind != JsonNode::Kind::kString || (form->text != "multiplicative" && form->text != "additive")) {
          return InvalidArgument("allowed: \"multiplicative\" (G = Gn(1 + ΔW), the default) or \"additive\"", pointer + "/form");
        }
        if (form->text == "additive") {
          return Unsupported("additive uncertainty (G = Gn + ΔW) is not decided by this version; use \"multiplicative\"",
                             pointer + "/form");
        }
      }
      if (const JsonNode* delta = n.Find("delta")) {
        if (delta->kind == JsonNode::Kind::kArray) {
          return Unsupported("a real Δ range is not decided by this version; use \"complex\" (‖Δ‖∞ ≤ 1, the default)",
                             pointer + "/delta");
        }
        if (delta->kind != JsonNode::Kind::kString || delta->text != "complex") {
          return InvalidArgument("allowed: \"complex\" (‖Δ‖∞ ≤ 1, the default) or a real range [lo, hi]", pointer + "/delta");
        }
      }
    } else if (field == "noise") {
      DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, pointer, {"weight", "loops"}));
    } else {
      DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, pointer, {"weight", "robust", "loops"}));
    }
    DOB_ASSIGN_OR_RETURN(const JsonNode* weight, RequiredMember(n, pointer, "weight"));
    DOB_ASSIGN_OR_RETURN(Weight w, DecodeWeight(*weight, field, limits, deadline));
    if (field == "unstructured") {
      c.kind = UnmodelledDynamics{std::move(w)};
    } else if (field == "noise") {
      c.kind = SensorNoise{std::move(w)};
    } else {
      bool robust = false;
      if (const JsonNode* r = n.Find("robust")) {
        if (r->kind != JsonNode::Kind::kBool) return InvalidArgument("expected true or false", pointer + "/robust");
        robust = r->boolean;
      }
      c.kind = NominalPerformance{std::move(w), robust};
    }
  }
  if (const JsonNode* loops = n.Find("loops")) {
    DOB_ASSIGN_OR_RETURN(c.loops, DecodeLoops(*loops, pointer + "/loops"));
  }
  return c;
}

}  // namespace

StatusOr<WindowRequest> DecodeWindowRequest(const JsonNode& root, const DecodeLimits& limits, const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(deadline.Check("the decoding of the request"));
  DOB_RETURN_IF_ERROR(RequireKind(root, JsonNode::Kind::kObject, "", "a JSON object"));
  for (const char* unreported : {"at_g0", "margins", "cross_check", "plots"}) {
    if (root.Find(unreported) != nullptr) {
      return InvalidArgument(std::string("a window reports sets of g0, not \"") + unreported +
                                 "\"; use POST /v1/g-lower for it",
                             std::string("/") + unreported);
    }
  }
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(root, "", {"plant", "nominal", "controller", "dob", "method", "require",
                                                 "unstructured", "performance", "noise", "sensitivity_peak"}));
  WindowRequest r;
  DOB_ASSIGN_OR_RETURN(r.base, DecodeGLowerMembers(root, limits, deadline));
  for (const char* field : kConstraintFields) {
    if (const JsonNode* n = root.Find(field)) {
      DOB_ASSIGN_OR_RETURN(WindowConstraint c, DecodeConstraint(*n, field, r.base.problem.require, limits, deadline));
      r.constraints.push_back(std::move(c));
    }
  }
  return r;
}

StatusOr<WindowRequest> DecodeWindowRequest(std::string_view body, const DecodeLimits& limits, const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(deadline.Check("the decoding of the request"));
  DOB_ASSIGN_OR_RETURN(JsonNode root, ParseJson(body, limits.json));
  return DecodeWindowRequest(root, limits, deadline);
}

}  // namespace dob
