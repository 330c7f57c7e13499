#include "proto/batch.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>

namespace dob {
namespace {

bool IsBlank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}

}  // namespace

std::vector<BatchLine> SplitBatchLines(std::string_view body) {
  std::vector<BatchLine> lines;
  int number = 0;
  std::size_t start = 0;
  while (start < body.size()) {
    std::size_t end = body.find('\n', start);
    if (end == std::string_view::npos) end = body.size();
    ++number;
    std::string_view text = body.substr(start, end - start);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (!IsBlank(text)) lines.push_back({number, text});
    start = end + 1;
  }
  return lines;
}

BatchLineRequest DecodeBatchLine(std::string_view text, const DecodeLimits& limits, const Deadline& deadline) {
  BatchLineRequest out;
  StatusOr<JsonNode> root = ParseJson(text, limits.json);
  if (!root.ok()) {
    out.request = root.status();
    return out;
  }
  JsonNode& doc = *root;
  if (doc.kind == JsonNode::Kind::kObject) {
    auto id = std::find_if(doc.members.begin(), doc.members.end(), [](const auto& m) { return m.first == "id"; });
    if (id != doc.members.end()) {
      if (id->second.kind == JsonNode::Kind::kString) {
        out.id_json = nlohmann::json(id->second.text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      } else if (id->second.kind == JsonNode::Kind::kNumber) {
        out.id_json = id->second.text;  // as written (valid JSON number text)
      } else {
        out.request = InvalidArgument(std::string("an id is a string or a number, got ") + JsonKindName(id->second.kind), "/id");
        return out;
      }
      doc.members.erase(id);
    }
  }
  out.request = DecodeGLowerRequest(doc, limits, deadline);
  return out;
}

std::string EncodeBatchResult(std::string_view id_json, int line, std::string_view result_json) {
  std::string out;
  out.reserve(result_json.size() + id_json.size() + 40);
  out.append("{\"id\":").append(id_json).append(",\"line\":").append(std::to_string(line)).append(",\"result\":");
  out.append(result_json).append("}");
  return out;
}

std::string EncodeBatchError(std::string_view id_json, int line, std::string_view problem_json) {
  std::string out;
  out.reserve(problem_json.size() + id_json.size() + 40);
  out.append("{\"id\":").append(id_json).append(",\"line\":").append(std::to_string(line)).append(",\"error\":");
  out.append(problem_json).append("}");
  return out;
}

bool IsNdjsonContentType(std::string_view content_type) {
  std::string_view type = content_type.substr(0, content_type.find(';'));
  while (!type.empty() && (type.back() == ' ' || type.back() == '\t')) type.remove_suffix(1);
  while (!type.empty() && (type.front() == ' ' || type.front() == '\t')) type.remove_prefix(1);
  const std::string_view want = kNdjsonContentType;
  return type.size() == want.size() &&
         std::equal(type.begin(), type.end(), want.begin(),
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

}  // namespace dob
