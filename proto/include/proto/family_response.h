// Encoder of the POST /v1/family answer: FamilyResult → response JSON (compact unless `indent`
// >= 0). Errors use EncodeProblem (proto/response.h), like every route.
//
// Fields (docs/api.md "POST /v1/family"):
//   robustly_stable   true / false / null (null: not decided, e.g. multilinear structure)
//   structure         "interval" / "affine" / "multilinear" / "polynomial"
//   method            "kharitonov" / "edge" / "numeric" (the worst-case search: multilinear or
//                     polynomial structure) / null
//   exact             the verdict and stable set are exact (true for a verdict from a member
//                     the search found: it is verified exactly)
//   reason            why not robustly stable or why undecided; null when robustly stable
//   witness           null, or {"free_value" (with a free parameter), "parameters": {name: exact
//                     string} for every box parameter, "polynomial": descending exact strings,
//                     "violates", "marginal", "roots": [[re, im], ...] (numeric, for information)}
//   free              null, or {"name", "range": [min|null, max|null]} (exact strings)
//   stable_set        null without a free parameter or without an exact method; else
//                     [{"from", "to", "from_closed", "to_closed", "from_exact", "to_exact",
//                       "from_conditions", "to_conditions"}] with null for an unbounded end;
//                     from/to are the nearest doubles, *_exact {polynomial (integer,
//                     descending, primitive), interval (10 decimals), decimal (30 digits),
//                     rational (when rational)}, *_conditions the stability conditions that
//                     vanish at that end (empty at a range end)
//   search            only when the worst-case search ran: {"found", "evaluations",
//                     "exact_checks", "solver", "best_abscissa" (null if not finite),
//                     "best_point": {name: number}, "seed", "message", "numeric": true}, plus
//                     "free_values" (exact strings, in order), "best_free_value" and "found_at"
//                     (null when nothing was found) with a free parameter
//   margin            only when asked: null (structure without margins; a note says why), or
//                     {"value": ρ or null (unbounded), "frequency": ω or null (degree drop at
//                     ω = ∞, or not applicable), "cause": MarginCauseName, "numeric": true}
//   degree, characteristic_polynomial (descending, in the parameter names), parameters
//   ([{name, origin, interval}] of the analysed family), notes, critical_points, elapsed_ms
#pragma once

#include <string>

#include "proto/wire_pointer.h"
#include "solvers/family_analysis.h"

namespace dob {

// The stable set's exact forms refine each end to 1e-32 (seconds for a root of a high-degree
// condition), under `deadline` (the request's, base/deadline.h): DeadlineExceeded (→ 504)
// once it passes, no partial body. `written` (proto/wire_pointer.h, WrittenDegreesOf the request's
// problem: the analysed family may have lost degree to substituted constants) turns each
// parameter's origin into its pointer. Cost: one refinement per end, linear in the result otherwise.
StatusOr<std::string> EncodeFamilyResult(const FamilyResult& result, const WrittenDegrees& written, int indent = -1,
                                         const Deadline& deadline = Deadline::Never());

}  // namespace dob
