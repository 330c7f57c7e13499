// Private to proto/: coefficient lists as the wire writes them (descending powers of s, each a
// number, a numeric string or a [min, max] interval), shared by the g-lower and window decoders.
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

}  // namespace dob
