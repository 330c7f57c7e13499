// Decoder of a POST /v1/window body (docs/api.md "POST /v1/window"): a g-lower body (proto/request.h)
// plus any of the constraints of the bandwidth window (docs/window.md):
//   "unstructured":     {"weight": {"numerator", "denominator"}, "form": "multiplicative",
//                        "delta": "complex", "loops": [...]}
//   "performance":      {"weight": {...}, "robust": false, "loops": [...]}
//   "noise":            {"weight": {...}, "loops": [...]}
//   "sensitivity_peak": {"limit": M, "loops": [...]}
// Weights are exact coefficient lists in descending powers of s. "loops" defaults to the body's
// "require". A window reports sets, not single bandwidths: "at_g0", "margins", "cross_check" and
// "plots" are refused (use POST /v1/g-lower). The forms this version does not decide yet
// ("form": "additive", a real "delta": [lo, hi]) are Unsupported, with the field.
#pragma once

#include <string_view>
#include <vector>

#include "proto/request.h"
#include "solvers/window.h"

namespace dob {

struct WindowRequest {
  GLowerRequest base;  // the box, its method and require
  std::vector<WindowConstraint> constraints;
};

// InvalidArgument/LimitExceeded/Unsupported with the field's pointer; never throws. The
// constraints' meaning (proper, stable weights, M > 0) is core/window_problem.h's, checked by
// AnalyzeWindow. Cost linear in the body.
StatusOr<WindowRequest> DecodeWindowRequest(std::string_view body, const DecodeLimits& limits = {},
                                            const Deadline& deadline = Deadline::Never());

// The same from an already parsed document.
StatusOr<WindowRequest> DecodeWindowRequest(const JsonNode& root, const DecodeLimits& limits = {},
                                            const Deadline& deadline = Deadline::Never());

}  // namespace dob
