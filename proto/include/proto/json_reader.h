// A JSON document tree that keeps every number's text exactly as written.
//
// nlohmann::json does the lexing (through its SAX interface, which hands over the raw text of
// each floating-point number); this tree keeps that text so that "0.2" can become exactly 1/5
// later. It also imposes what nlohmann does not: a depth limit, a size limit and rejection of
// duplicate object keys. No nlohmann type appears in this header.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/status.h"

namespace dob {

struct JsonNode {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  std::string text;  // a number's text as written, or a string's value
  std::vector<JsonNode> items;                             // kArray
  std::vector<std::pair<std::string, JsonNode>> members;   // kObject, in document order

  // Declared here, defaulted in json_reader.cc: clang (C++20, libstdc++'s constexpr vector)
  // rejects the implicit ones while pair<string, JsonNode> is still incomplete.
  JsonNode();
  ~JsonNode();
  JsonNode(const JsonNode&);
  JsonNode(JsonNode&&) noexcept;
  JsonNode& operator=(const JsonNode&);
  JsonNode& operator=(JsonNode&&) noexcept;

  const JsonNode* Find(std::string_view key) const;  // nullptr when absent
};

const char* JsonKindName(JsonNode::Kind kind);  // "null", "boolean", "number", ...

struct JsonLimits {
  std::size_t max_bytes = 1 << 20;  // 1 MiB
  int max_depth = 32;               // nesting of arrays and objects
};

// Parses one JSON document. Malformed text, a duplicate key or excess depth is
// InvalidArgument (with the byte offset, or the pointer of the duplicate); text longer than
// max_bytes is LimitExceeded. Members stay in document order. Cost linear in the text (expected:
// the duplicate check scans objects of up to 15 members and hashes the keys of larger ones, so
// an object of 80,000 keys is read, or refused, in milliseconds).
StatusOr<JsonNode> ParseJson(std::string_view text, const JsonLimits& limits = {});

// RFC 6901 escaping of one reference token ("~" → "~0", "/" → "~1").
std::string JsonPointerToken(std::string_view key);

}  // namespace dob
