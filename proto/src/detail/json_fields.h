// Field-level helpers shared by the request decoders: type checks, unknown-member rejection,
// required members and exact numbers, each failing with the JSON pointer of the field. The
// pointer is a view: a std::string is made of it only when a check fails.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include "polynomial/rational.h"
#include "proto/json_reader.h"

namespace dob {

// "number", "array", ... of a node, for messages.
std::string Kind(const JsonNode& n);

// InvalidArgument "expected <what>, got <kind>" at `pointer` unless n has `kind`.
Status RequireKind(const JsonNode& n, JsonNode::Kind kind, std::string_view pointer, const char* what);

// Rejects the first member of `object` not in `allowed`, naming it and the allowed ones.
Status OnlyKnownMembers(const JsonNode& object, std::string_view pointer, std::initializer_list<const char*> allowed);

// The member `key`, or InvalidArgument "missing required field" at pointer/key.
StatusOr<const JsonNode*> RequiredMember(const JsonNode& object, std::string_view pointer, const char* key);

// A number or numeric string read exactly (ParseRational), errors at `pointer`.
StatusOr<Rational> DecodeNumber(const JsonNode& n, std::string_view pointer, const RationalParseLimits& limits);

}  // namespace dob
