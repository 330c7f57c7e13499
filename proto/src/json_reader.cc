#include "proto/json_reader.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdint>
#include <functional>
#include <optional>

namespace dob {
namespace {

// nlohmann refuses number tokens beyond the double range (error 406) before handing over their
// text. Such tokens are rewritten, before parsing, as strings that start with a NUL character
// (which no JSON text can carry unescaped), and turned back into numbers by the tree builder.
constexpr char kRescuedNumber[] = "\0";

bool MayOverflowDouble(std::string_view token) {
  std::size_t e = token.find_first_of("eE");
  std::string_view mantissa = token.substr(0, e);
  std::size_t digits = 0;
  for (char c : mantissa) digits += (c >= '0' && c <= '9') ? 1 : 0;
  if (digits > 300) return true;
  if (e == std::string_view::npos) return false;
  std::string_view exponent = token.substr(e + 1);
  if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) exponent.remove_prefix(1);
  return exponent.size() > 2;  // |exponent| >= 100: let the exact parser judge it
}

// Returns the text with every number token that may overflow a double wrapped as a rescued
// string; an empty optional when there is none (the common case: no copy).
std::optional<std::string> RescueHugeNumbers(std::string_view text) {
  std::optional<std::string> out;
  std::size_t copied = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      continue;
    }
    if (c != '-' && (c < '0' || c > '9')) continue;
    std::size_t end = i;
    while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '-' ||
                                 text[end] == '+' || text[end] == '.' || text[end] == 'e' || text[end] == 'E')) {
      ++end;
    }
    std::string_view token = text.substr(i, end - i);
    if (MayOverflowDouble(token)) {
      if (!out) out.emplace();
      out->append(text.substr(copied, i - copied));
      out->append("\"\\u0000").append(token).append("\"");
      copied = end;
    }
    i = end - 1;
  }
  if (out) out->append(text.substr(copied));
  return out;
}

// The number of elements of every array and object of `text`, in the order they open (outside
// strings, as the parser meets them), for at most `max_depth` levels: the tree builder reserves
// each container's vector once, so that a large object's members are neither moved nor left
// behind by doubling (an 80,000-key object would otherwise touch twice its size in fresh pages,
// most of the time of its first parse). A hint only: malformed text gives wrong counts, never
// more than the text has commas.
std::vector<std::uint32_t> ContainerSizes(std::string_view text, int max_depth) {
  std::vector<std::uint32_t> sizes;
  struct Open {
    std::size_t index;
    bool has_element;
  };
  std::vector<Open> stack;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    switch (c) {
      case '"':
        if (!stack.empty()) stack.back().has_element = true;
        for (++i; i < text.size() && text[i] != '"'; ++i) {
          if (text[i] == '\\') ++i;
        }
        break;
      case '{':
      case '[':
        if (static_cast<int>(stack.size()) >= max_depth) return sizes;  // the parse fails there anyway
        if (!stack.empty()) stack.back().has_element = true;
        sizes.push_back(0);
        stack.push_back({sizes.size() - 1, false});
        break;
      case ',':
        if (!stack.empty()) ++sizes[stack.back().index];
        break;
      case '}':
      case ']':
        if (stack.empty()) return sizes;
        if (stack.back().has_element) ++sizes[stack.back().index];
        stack.pop_back();
        break;
      case ' ':
      case '\t':
      case '\n':
      case '\r':
      case ':':
        break;
      default:
        if (!stack.empty()) stack.back().has_element = true;
    }
  }
  return sizes;
}

// The keys of one large open object, for the duplicate check: an open-addressing table of member
// positions keyed by the keys' hashes, which are kept beside it. About 12 bytes per key (the
// members hold the keys themselves): an 80,000-key object costs a megabyte here, where a set of
// strings cost five. Lookups compare keys only where the 32-bit hashes agree.
class KeyIndex {
 public:
  using Members = std::vector<std::pair<std::string, JsonNode>>;

  // Records `key` as member number hashes_.size() (members are added in order) unless it is
  // already there; false for a duplicate.
  bool Insert(const std::string& key, const Members& members) {
    if (2 * (hashes_.size() + 1) > slots_.size()) Grow();
    const std::uint32_t hash = Hash(key);
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = hash & mask;
    for (; slots_[i] != 0; i = (i + 1) & mask) {
      const std::uint32_t position = slots_[i] - 1;
      if (hashes_[position] == hash && members[position].first == key) return false;
    }
    slots_[i] = static_cast<std::uint32_t>(hashes_.size()) + 1;
    hashes_.push_back(hash);
    return true;
  }

 private:
  static std::uint32_t Hash(const std::string& key) { return static_cast<std::uint32_t>(std::hash<std::string>{}(key)); }

  // Doubles the table (at least 64 slots) and re-enters every position by its kept hash.
  void Grow() {
    std::vector<std::uint32_t> slots(std::max<std::size_t>(64, 2 * slots_.size()), 0);
    const std::size_t mask = slots.size() - 1;
    for (std::uint32_t position = 0; position < hashes_.size(); ++position) {
      std::size_t i = hashes_[position] & mask;
      while (slots[i] != 0) i = (i + 1) & mask;
      slots[i] = position + 1;
    }
    slots_ = std::move(slots);
  }

  std::vector<std::uint32_t> slots_;   // member position + 1; 0 is empty; a power of two in size
  std::vector<std::uint32_t> hashes_;  // hashes_[position]: the hash of that member's key
};

class TreeBuilder final : public nlohmann::json_sax<nlohmann::json> {
 public:
  TreeBuilder(int max_depth, std::vector<std::uint32_t> sizes) : max_depth_(max_depth), sizes_(std::move(sizes)) {}

  bool null() override { return Add(JsonNode{}); }
  bool boolean(bool value) override {
    JsonNode n;
    n.kind = JsonNode::Kind::kBool;
    n.boolean = value;
    return Add(std::move(n));
  }
  bool number_integer(number_integer_t value) override { return AddNumber(std::to_string(value)); }
  bool number_unsigned(number_unsigned_t value) override { return AddNumber(std::to_string(value)); }
  bool number_float(number_float_t, const string_t& text) override { return AddNumber(text); }
  bool string(string_t& value) override {
    if (!value.empty() && value[0] == kRescuedNumber[0]) return AddNumber(value.substr(1));
    JsonNode n;
    n.kind = JsonNode::Kind::kString;
    n.text = std::move(value);
    return Add(std::move(n));
  }
  bool binary(binary_t&) override { return Fail("binary values are not JSON text"); }
  bool start_object(std::size_t) override { return Open(JsonNode::Kind::kObject); }
  // A duplicate key is refused. Small objects (the usual ones) are scanned; from kIndexedMembers
  // members on, the open object's keys are also kept in a KeyIndex, so that an object of n keys
  // costs O(n) expected, not O(n²) (80,000 keys took 13 s to refuse by scanning).
  bool key(string_t& value) override {
    const JsonNode& object = stack_.back();
    std::optional<KeyIndex>& index = key_index_.back();
    bool duplicate = false;
    if (index) {
      duplicate = !index->Insert(value, object.members);
    } else {
      for (const auto& [k, v] : object.members) duplicate = duplicate || k == value;
      if (!duplicate && object.members.size() + 1 >= kIndexedMembers) {
        index.emplace();
        for (const auto& [k, v] : object.members) index->Insert(k, object.members);
        index->Insert(value, object.members);
      }
    }
    if (duplicate) return Fail("duplicate key \"" + value + "\"", Pointer() + "/" + JsonPointerToken(value));
    pending_key_ = std::move(value);
    return true;
  }
  bool end_object() override { return Close(); }
  bool start_array(std::size_t) override { return Open(JsonNode::Kind::kArray); }
  bool end_array() override { return Close(); }
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::json::exception& ex) override {
    if (ex.id == 406) {
      // nlohmann refuses a number token beyond the double range before we see its text.
      std::string token = last_token.substr(0, 40);
      return Limit("the number " + token + (last_token.size() > 40 ? "..." : "") +
                       " is beyond the range of JSON numbers this service reads (about ±1.8e308); write it as "
                       "a string, e.g. \"" + token + "\", to have it read exactly",
                   ElementPointer());
    }
    std::string what = ex.what();
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line 1, column 5: ...".
    auto colon = what.find("parse error");
    return Fail("malformed JSON at byte " + std::to_string(position) + ": " +
                (colon == std::string::npos ? what : what.substr(colon)));
  }

  Status status() const { return status_; }
  JsonNode take() { return std::move(root_); }

 private:
  bool AddNumber(std::string text) {
    JsonNode n;
    n.kind = JsonNode::Kind::kNumber;
    n.text = std::move(text);
    return Add(std::move(n));
  }
  bool Add(JsonNode node) {
    if (stack_.empty()) {
      root_ = std::move(node);
      return true;
    }
    JsonNode& parent = stack_.back();
    if (parent.kind == JsonNode::Kind::kObject) {
      parent.members.emplace_back(std::move(pending_key_), std::move(node));
    } else {
      parent.items.push_back(std::move(node));
    }
    return true;
  }
  bool Open(JsonNode::Kind kind) {
    if (static_cast<int>(stack_.size()) >= max_depth_) {
      return Fail("JSON nesting deeper than the limit of " + std::to_string(max_depth_), Pointer());
    }
    JsonNode n;
    n.kind = kind;
    if (opened_ < sizes_.size()) {
      const std::uint32_t size = sizes_[opened_];
      if (kind == JsonNode::Kind::kObject) {
        n.members.reserve(size);
      } else {
        n.items.reserve(size);
      }
    }
    ++opened_;
    keys_.push_back(std::move(pending_key_));
    stack_.push_back(std::move(n));
    key_index_.emplace_back();
    return true;
  }
  bool Close() {
    JsonNode done = std::move(stack_.back());
    stack_.pop_back();
    key_index_.pop_back();
    pending_key_ = std::move(keys_.back());
    keys_.pop_back();
    return Add(std::move(done));
  }
  std::string Pointer() const {
    std::string p;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      if (i == 0) continue;
      const JsonNode& parent = stack_[i - 1];
      p += "/" + (parent.kind == JsonNode::Kind::kObject ? JsonPointerToken(keys_[i]) : std::to_string(parent.items.size()));
    }
    return p;
  }
  // Pointer of the element about to be added to the innermost open container.
  std::string ElementPointer() const {
    if (stack_.empty()) return "";
    const JsonNode& parent = stack_.back();
    return Pointer() + "/" +
           (parent.kind == JsonNode::Kind::kObject ? JsonPointerToken(pending_key_) : std::to_string(parent.items.size()));
  }
  bool Limit(std::string message, std::string pointer) {
    if (status_.ok()) status_ = LimitExceeded(std::move(message), std::move(pointer));
    return false;
  }
  bool Fail(std::string message, std::string pointer = {}) {
    if (status_.ok()) status_ = InvalidArgument(std::move(message), std::move(pointer));
    return false;
  }

  static constexpr std::size_t kIndexedMembers = 16;

  int max_depth_;
  std::vector<JsonNode> stack_;
  // Per open container: the keys of an object with kIndexedMembers members or more (else empty).
  std::vector<std::optional<KeyIndex>> key_index_;
  std::vector<std::uint32_t> sizes_;  // ContainerSizes of the text: a reservation per container
  std::size_t opened_ = 0;            // containers opened so far
  std::vector<std::string> keys_;  // the key under which each open container will be stored
  std::string pending_key_;
  JsonNode root_;
  Status status_;
};

}  // namespace

JsonNode::JsonNode() = default;
JsonNode::~JsonNode() = default;
JsonNode::JsonNode(const JsonNode&) = default;
JsonNode::JsonNode(JsonNode&&) noexcept = default;
JsonNode& JsonNode::operator=(const JsonNode&) = default;
JsonNode& JsonNode::operator=(JsonNode&&) noexcept = default;

const JsonNode* JsonNode::Find(std::string_view key) const {
  for (const auto& [k, v] : members) {
    if (k == key) return &v;
  }
  return nullptr;
}

const char* JsonKindName(JsonNode::Kind kind) {
  switch (kind) {
    case JsonNode::Kind::kNull: return "null";
    case JsonNode::Kind::kBool: return "boolean";
    case JsonNode::Kind::kNumber: return "number";
    case JsonNode::Kind::kString: return "string";
    case JsonNode::Kind::kArray: return "array";
    case JsonNode::Kind::kObject: return "object";
  }
  return "unknown";
}

std::string JsonPointerToken(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

StatusOr<JsonNode> ParseJson(std::string_view text, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes) {
    return LimitExceeded("the body has " + std::to_string(text.size()) + " bytes; the limit is " +
                         std::to_string(limits.max_bytes));
  }
  bool ok = false;
  std::optional<TreeBuilder> built;
  try {
    std::optional<std::string> rescued = RescueHugeNumbers(text);
    std::string_view input = rescued ? std::string_view(*rescued) : text;
    TreeBuilder& builder = built.emplace(limits.max_depth, ContainerSizes(input, limits.max_depth));
    ok = nlohmann::json::sax_parse(input.begin(), input.end(), &builder);
  } catch (const std::exception& e) {
    return InvalidArgument(std::string("malformed JSON: ") + e.what());
  }
  if (!ok || !built->status().ok()) {
    return built->status().ok() ? InvalidArgument("malformed JSON") : built->status();
  }
  return built->take();
}

}  // namespace dob
