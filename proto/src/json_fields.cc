#include "detail/json_fields.h"

#include <algorithm>

namespace dob {

std::string Kind(const JsonNode& n) { return JsonKindName(n.kind); }

Status RequireKind(const JsonNode& n, JsonNode::Kind kind, std::string_view pointer, const char* what) {
  if (n.kind == kind) return Status::Ok();
  return InvalidArgument(std::string("expected ") + what + ", got " + Kind(n), std::string(pointer));
}

// Rejects members not in `allowed`, naming the first unknown one.
Status OnlyKnownMembers(const JsonNode& object, std::string_view pointer, std::initializer_list<const char*> allowed) {
  for (const auto& [key, value] : object.members) {
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string names;
      for (const char* a : allowed) names += std::string(names.empty() ? "" : ", ") + "\"" + a + "\"";
      return InvalidArgument("unknown field \"" + key + "\"; allowed here: " + names,
                             std::string(pointer) + "/" + JsonPointerToken(key));
    }
  }
  return Status::Ok();
}

StatusOr<const JsonNode*> RequiredMember(const JsonNode& object, std::string_view pointer, const char* key) {
  const JsonNode* n = object.Find(key);
  if (n == nullptr) {
    return InvalidArgument(std::string("missing required field \"") + key + "\"", std::string(pointer) + "/" + key);
  }
  return n;
}

StatusOr<Rational> DecodeNumber(const JsonNode& n, std::string_view pointer, const RationalParseLimits& limits) {
  if (n.kind != JsonNode::Kind::kNumber && n.kind != JsonNode::Kind::kString) {
    return InvalidArgument("expected a number or a numeric string such as \"1/5\", got " + Kind(n), std::string(pointer));
  }
  StatusOr<Rational> q = ParseRational(n.text, limits);
  if (!q.ok()) return Status(q.status().code(), q.status().message(), std::string(pointer));
  return q;
}

}  // namespace dob
