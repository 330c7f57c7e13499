// Decoder of the POST /v1/family body: JSON text → FamilyRequest (a FamilyProblem, exactly,
// and how to analyse it).
//
//   { "coefficients": ["1", "3 + q1 - q2 + 2*q3", [1, 2], 5],
//     "parameters":   {"q1": [0, 1], "q2": ["1/2", 2], "q3": [-1, 1]},
//     "free":         {"name": "g", "range": [0, null]},
//     "method":       "auto",
//     "margin":       false }
//
// - "coefficients" (required): DESCENDING powers of s, turned into the ascending
//   FamilyProblem here. Each is a JSON number (read exactly as written), a string — an exact
//   expression in the named parameters and the free parameter, parsed by ParseExpression
//   (polynomial/expression.h: + - * ^, parentheses, rationals; a plain "1/5" or "0.2" is a
//   constant expression) — or an interval [min, max] of numbers or numeric strings, which
//   becomes an anonymous box parameter named "c<k>" after the power k of s ("_" appended
//   until the name differs from every other one; it cannot be referred to in expressions).
// - "parameters" (optional): name → [min, max], min <= max (min == max: a constant). Names
//   are identifiers [A-Za-z_][A-Za-z0-9_]*. Order: as written; interval coefficients follow.
// - "free" (optional): {"name": identifier, "range": [min|null, max|null]} with null =
//   unbounded; "range" is optional and defaults to [null, null] (all real values).
// - "method" (optional): "auto" (default) or "numeric" (FamilyOptions::method); anything else is
//   InvalidArgument at "/method" naming the allowed values.
// - "margin" (optional): true or false (default false); another type is InvalidArgument at
//   "/margin". Whether a margin can be computed (no free parameter) is AnalyzeFamily's check.
//
// Unknown fields are rejected by name; every error is a Status with the JSON pointer of the
// field ("/coefficients/1" for an unknown name in that expression, "/parameters/q1" for a bad
// interval, "/free/name" for a name clash). Size limits are checked before the work they bound:
// the number of coefficients (max_degree + 1) and of parameters (max_parameters) before any
// expression is parsed; each expression within ExpressionLimits (its text within
// limits.number.max_length characters, its numbers within limits.number), and all of them
// together within one ExpressionLimits::max_work (about 0.3 s of expansion per request at the
// default), so many costly expressions cannot add up outside the analysis deadline. `deadline`
// (the request's, base/deadline.h) is looked at before parsing, before every parameter and
// coefficient, and inside each expression's expansion (ParseExpression): DeadlineExceeded within
// a few milliseconds of its passing. Never throws.
// Cost: linear in the body plus the expansion of the expressions (bounded by ExpressionLimits).
#pragma once

#include <string_view>

#include "core/model.h"
#include "polynomial/expression.h"
#include "proto/json_reader.h"
#include "proto/request.h"
#include "solvers/family_analysis.h"

namespace dob {

struct FamilyDecodeLimits {
  DecodeLimits decode;      // body size, JSON depth, number text
  ProblemLimits problem;    // max_degree, max_parameters (checked early here, again by AnalyzeFamily)
  ExpressionLimits expression;  // max_length and number are taken from decode.number
};

struct FamilyRequest {
  FamilyProblem problem;
  Method method = Method::kAuto;  // kAuto or kNumeric
  bool margin = false;
};

StatusOr<FamilyRequest> DecodeFamilyRequest(std::string_view body, const FamilyDecodeLimits& limits = {},
                                            const Deadline& deadline = Deadline::Never());
StatusOr<FamilyRequest> DecodeFamilyRequest(const JsonNode& root, const FamilyDecodeLimits& limits = {},
                                            const Deadline& deadline = Deadline::Never());

}  // namespace dob
