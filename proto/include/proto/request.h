// Decoder of the v1 request (docs/api.md): JSON text → DobProblem + AnalysisOptions, exactly.
//
// Coefficients are in DESCENDING powers of s on the wire (as MATLAB's tf writes them) and are
// turned into the ascending core types here. Each coefficient is a number, a string ("1/5",
// "0.2", "-3e-2") or a two-element [min, max] interval; numbers are read exactly as written.
// Unknown fields are rejected by name; every error carries the JSON pointer of the field.
#pragma once

#include <optional>
#include <string_view>

#include "proto/json_reader.h"
#include "solvers/analyze.h"

namespace dob {

// The request's own options are AnalysisOptions' fields, decoded straight into them: "method",
// "at_g0", "margins": {"g0"}, "cross_check". The fields the service owns (limits, numeric scan,
// deadline) keep their defaults here; the handler sets them from its configuration.
struct GLowerRequest {
  DobProblem problem;
  AnalysisOptions options;
  std::optional<int> plots;  // "plots": true (default budget) or {"points": N}: the point budget
};

struct DecodeLimits {
  JsonLimits json;
  RationalParseLimits number;
};

// Decodes a POST /v1/g-lower body. InvalidArgument/LimitExceeded with the field's pointer on
// bad input; never throws. Semantic checks that need the whole problem (coprime nominal model,
// degree limit, ...) are left to Analyze(), which reports them with pointers too. `deadline`
// (the request's, base/deadline.h) is looked at before parsing and before every
// coefficient and bandwidth (a number may have 10,000 digits): DeadlineExceeded once it passed.
// Cost linear in the body (ParseJson) plus the numbers' conversion.
StatusOr<GLowerRequest> DecodeGLowerRequest(std::string_view body, const DecodeLimits& limits = {},
                                            const Deadline& deadline = Deadline::Never());

// The same from an already parsed document.
StatusOr<GLowerRequest> DecodeGLowerRequest(const JsonNode& root, const DecodeLimits& limits = {},
                                            const Deadline& deadline = Deadline::Never());

}  // namespace dob
