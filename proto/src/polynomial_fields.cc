#include "detail/polynomial_fields.h"

#include <utility>

#include "detail/json_fields.h"
#include "proto/wire_pointer.h"

namespace dob {

namespace {

// A coefficient: a number or [min, max]. An error's field is relative to the coefficient: "",
// "/0" or "/1" (the caller places it, so that no pointer is built for a coefficient that decodes).
StatusOr<CoefficientRange> DecodeCoefficient(const JsonNode& n, const DecodeLimits& limits) {
  if (n.kind == JsonNode::Kind::kArray) {
    if (n.items.size() != 2) {
      return InvalidArgument("an interval is [min, max] with exactly two entries, got " + std::to_string(n.items.size()));
    }
    DOB_ASSIGN_OR_RETURN(Rational lo, DecodeNumber(n.items[0], "/0", limits.number));
    DOB_ASSIGN_OR_RETURN(Rational hi, DecodeNumber(n.items[1], "/1", limits.number));
    if (lo > hi) return InvalidArgument("interval minimum " + ToString(lo) + " exceeds its maximum " + ToString(hi));
    return CoefficientRange{std::move(lo), std::move(hi)};
  }
  DOB_ASSIGN_OR_RETURN(Rational v, DecodeNumber(n, "", limits.number));
  Rational copy = v;
  return CoefficientRange{std::move(v), std::move(copy)};
}

}  // namespace

// A descending coefficient list at domain path `path` (a polynomial: "plant.numerator") →
// ascending ranges. The deadline is looked at per coefficient (a number may have 10,000 digits).
// The pointer is made of the path only for an error.
StatusOr<UncertainPolynomial> DecodeUncertainPolynomial(const JsonNode& n, std::string_view path,
                                                        const DecodeLimits& limits, const Deadline& deadline) {
  if (n.kind != JsonNode::Kind::kArray) {
    return RequireKind(n, JsonNode::Kind::kArray, WirePointer(path, {}), "an array of coefficients in descending powers of s");
  }
  if (n.items.empty()) return InvalidArgument("the coefficient list is empty", WirePointer(path, {}));
  UncertainPolynomial u;
  // Each coefficient goes straight to its ascending place (errors still in document order):
  // Rational's move is not noexcept, so a growing vector or std::reverse would copy them all.
  const std::size_t size = n.items.size();
  u.ascending.resize(size);
  for (std::size_t i = 0; i < size; ++i) {
    DOB_RETURN_IF_ERROR(deadline.Check("the decoding of the request"));
    StatusOr<CoefficientRange> c = DecodeCoefficient(n.items[i], limits);
    if (!c.ok()) return c.status().WithFieldPrefix(WirePointer(path, {}) + "/" + std::to_string(i));
    CoefficientRange& place = u.ascending[size - 1 - i];
    place.lo = std::move(c->lo);  // move assignment swaps: no allocation
    place.hi = std::move(c->hi);
  }
  return u;
}

// An exact polynomial at domain path `path`: read as written, then held to the model's rule
// (core/model.h ExactPolynomial), whose error names a domain path, mapped with the degree just read.
StatusOr<Polynomial> DecodeExactPolynomial(const JsonNode& n, std::string_view path, const DecodeLimits& limits,
                                           const char* why_exact, const Deadline& deadline,
                                           const char* zero_message) {
  DOB_ASSIGN_OR_RETURN(UncertainPolynomial u, DecodeUncertainPolynomial(n, path, limits, deadline));
  const int degree = u.degree();
  StatusOr<Polynomial> exact = ExactPolynomial(std::move(u), path, why_exact, zero_message);
  if (!exact.ok()) return WireStatus(exact.status(), {{{path, degree}}});
  return exact;
}

}  // namespace dob
