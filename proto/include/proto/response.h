// Encoders of the v1 wire: AnalysisResult → response JSON, Status → RFC 9457 problem details.
//
// Response fields (docs/api.md; docs/api.md "Response"): g_lower (double, null when no finite
// bound), g_lower_exact ({polynomial: integer coefficients in descending powers of g0,
// primitive, positive leading coefficient, square-free; interval: two decimals that isolate the
// root; decimal: 30 significant digits}), stable_set ([{from, to}] with to = null for +∞,
// each with its exact endpoints), exact, conservative, limited_by (the conditions that vanish at
// g_lower), loops.inner / loops.outer with the same fields plus structure, method, the analysed
// characteristic polynomial, the split-off common factor and notes; warnings; summary;
// elapsed_ms. Doubles are the nearest double to the exact value (the one conversion,
// AlgebraicNumber::ToDouble).
#pragma once

#include <string>
#include <string_view>

#include "base/deadline.h"
#include "base/status.h"
#include "solvers/analyze.h"
#include "solvers/numeric/plots.h"

namespace dob {

// The response body for a successful analysis (compact JSON, no trailing newline).
// `indent` < 0: compact; otherwise pretty-printed with that many spaces.
// `plots`, when given, becomes the "plots" member (columns t, x, y per curve; docs/api.md "Plots").
// The exact forms refine every endpoint to 1e-32, which for a root of a high-degree condition
// takes long, so it runs under `deadline` (the request's, base/deadline.h), looked at
// inside each refinement and between the parts: DeadlineExceeded (→ 504) once it passes, no
// partial body. Cost: one refinement per distinct endpoint, linear in the result otherwise.
StatusOr<std::string> EncodeAnalysis(const AnalysisResult& result, int indent = -1, const PlotData* plots = nullptr,
                                     const Deadline& deadline = Deadline::Never());

// HTTP status for a Status code — the one table: InvalidArgument 400, LimitExceeded 422
// (413 is the server's answer to an oversized body), Unsupported 422, DeadlineExceeded 504,
// Internal 500.
int HttpStatusFor(const Status& status);

// RFC 9457 problem details: {"type", "title", "status", "detail", "pointer"} (pointer only when
// a field is known), media type application/problem+json. The type is
// urn:dob-robust:problem:<code> from the Status, except for the transport's own refusals, whose
// type names their kind: 404 not-found, 405 method-not-allowed, 408 request-timeout, 411
// length-required, 413 payload-too-large, 415 unsupported-media-type, 417 expectation-failed,
// 421 misdirected-request, 431 header-fields-too-large, 503 unavailable, 505
// http-version-not-supported. A non-empty `type` names the kind instead (e.g. "bad-request" for
// a malformed HTTP message, which no Status code describes).
std::string EncodeProblem(const Status& status, int http_status, int indent = -1, std::string_view type = {});
inline std::string EncodeProblem(const Status& status) { return EncodeProblem(status, HttpStatusFor(status)); }

inline constexpr const char* kProblemContentType = "application/problem+json";
inline constexpr const char* kJsonContentType = "application/json";

}  // namespace dob
