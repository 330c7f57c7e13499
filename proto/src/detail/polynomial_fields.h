// Private to proto/: what the g-lower and window decoders share — coefficient lists as the wire
// writes them (descending powers of s, each a number, a numeric string or a [min, max] interval)
// and the g-lower members of a body.
#pragma once

#include <string_view>

#include "base/deadline.h"
#include "core/model.h"
#include "proto/request.h"

namespace dob {

// A descending coefficient list at domain path `path` (a polynomial: "plant.numerator") →
// ascending ranges. Errors carry the pointer of the field (made of the path only for an error).
// The deadline is looked at per coefficient (a number may have 10,000 digits).
StatusOr<UncertainPolynomial> DecodeUncertainPolynomial(const JsonNode& n, std::string_view path,
                                                        const DecodeLimits& limits, const Deadline& deadline);

// An exact polynomial at domain path `path`: read as written, then held to the model's rule
// (core/model.h ExactPolynomial) with `why_exact` and `zero_message`; its error is mapped to the
// pointer with the degree just read.
StatusOr<Polynomial> DecodeExactPolynomial(const JsonNode& n, std::string_view path, const DecodeLimits& limits,
                                           const char* why_exact, const Deadline& deadline,
                                           const char* zero_message = "the polynomial is zero");

// The g-lower members of an object (plant, nominal, controller, dob, method, require, at_g0,
// margins, cross_check, plots), without the unknown-member check: the caller states which members
// its body allows (DecodeGLowerRequest the g-lower ones, the window decoder its own too).
StatusOr<GLowerRequest> DecodeGLowerMembers(const JsonNode& root, const DecodeLimits& limits, const Deadline& deadline);

}  // namespace dob
