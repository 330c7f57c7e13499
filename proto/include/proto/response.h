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
#include "proto/wire_pointer.h"
#include "solvers/analyze.h"
#include "solvers/numeric/plots.h"

namespace dob {

// The response body for a successful analysis (compact JSON, no trailing newline).
// `indent` < 0: compact; otherwise pretty-printed with that many spaces.
// `plots`, when given, becomes the "plots" member (columns t, x, y per curve; docs/api.md "Plots").
// The exact forms refine every endpoint to 1e-32, which for a root of a high-degree condition
// takes long, so it runs under `deadline` (the request's, base/deadline.h), looked at
// inside each refinement and between the parts: DeadlineExceeded (→ 504) once it passes, no
// partial body. `written` (proto/wire_pointer.h, WrittenDegreesOf the request's problem) turns each
// parameter's origin into the pointer of the coefficient it came from. Cost: one refinement per
// distinct endpoint, linear in the result otherwise.
StatusOr<std::string> EncodeAnalysis(const AnalysisResult& result, const WrittenDegrees& written, int indent = -1,
                                     const PlotData* plots = nullptr, const Deadline& deadline = Deadline::Never());

// The type of a problem document, as its transport names it: the wire knows the document's shape,
// the transport (server/problem.h) which type and which status number a refusal gets.
struct ProblemType {
  std::string slug;   // the type is "urn:dob-robust:problem:<slug>", e.g. "invalid-argument"
  std::string title;  // e.g. "Invalid request"
  int status = 0;     // the document's "status" member, as the transport gives it
};

// An RFC 9457 problem document: {"type", "title", "status", "detail", "pointer"}, `detail` the
// Status's message and `pointer` its field (only when one is known), media type
// application/problem+json. Invalid UTF-8 in the message is replaced, never fatal.
std::string EncodeProblemDocument(const Status& status, const ProblemType& kind, int indent = -1);

inline constexpr const char* kProblemContentType = "application/problem+json";
inline constexpr const char* kJsonContentType = "application/json";

}  // namespace dob
