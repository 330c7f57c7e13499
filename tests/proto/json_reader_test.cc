// Tests of proto/json_reader.h: a JSON tree that keeps every number's text as written and
// imposes the limits nlohmann::json does not (depth, size, duplicate keys).
#include "proto/json_reader.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>

namespace dob {
namespace {

// Parses `text`, which must be valid, and returns the tree.
JsonNode MustParse(const std::string& text, const JsonLimits& limits = {}) {
  StatusOr<JsonNode> r = ParseJson(text, limits);
  EXPECT_TRUE(r.ok()) << text << " → " << r.status().message();
  return r.ok() ? r.value() : JsonNode{};
}

// The text of the single number in `[number]`.
std::string NumberText(const std::string& number) {
  JsonNode n = MustParse("[" + number + "]");
  if (n.items.size() != 1) return "<not parsed>";
  EXPECT_EQ(n.items[0].kind, JsonNode::Kind::kNumber) << number;
  return n.items[0].text;
}

// A decimal fraction keeps its text, so "0.2" can later become exactly 1/5.
TEST(JsonReaderTest, DecimalKeepsItsText) {
  EXPECT_EQ(NumberText("0.2"), "0.2");
  EXPECT_EQ(NumberText("0.10"), "0.10");
  EXPECT_EQ(NumberText("-3e-2"), "-3e-2");
  EXPECT_EQ(NumberText("1.5E+3"), "1.5E+3");
}

// Integers, including ones beyond 64 bits, keep every digit.
TEST(JsonReaderTest, IntegersKeepEveryDigit) {
  EXPECT_EQ(NumberText("42"), "42");
  EXPECT_EQ(NumberText("-7"), "-7");
  EXPECT_EQ(NumberText("18446744073709551615"), "18446744073709551615");
  EXPECT_EQ(NumberText("123456789012345678901234567890"), "123456789012345678901234567890");
  EXPECT_EQ(NumberText("-98765432109876543210987654321"), "-98765432109876543210987654321");
}

// A number below the double range is not flushed to "0": its text survives.
TEST(JsonReaderTest, TinyNumberKeptAsText) { EXPECT_EQ(NumberText("1e-400"), "1e-400"); }

// A number beyond the double range is still valid JSON (RFC 8259 §6 sets no range): the reader
// must keep "1e400" as text and leave range decisions to the exact decoder.
TEST(JsonReaderTest, HugeNumberKeptAsText) {
  StatusOr<JsonNode> r = ParseJson("[1e400]");
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->items.size(), 1u);
  EXPECT_EQ(r->items[0].kind, JsonNode::Kind::kNumber);
  EXPECT_EQ(r->items[0].text, "1e400");
}

// An integer with more digits than a double can hold (400 digits) keeps all of them.
TEST(JsonReaderTest, HugeIntegerKeptAsText) {
  const std::string digits = "1" + std::string(399, '0');
  StatusOr<JsonNode> r = ParseJson("[" + digits + "]");
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->items.size(), 1u);
  EXPECT_EQ(r->items[0].text, digits);
}

// Scalars, strings and object member order come through as written.
TEST(JsonReaderTest, TreeShape) {
  JsonNode n = MustParse(R"({"z": null, "b": true, "s": "1/5", "a": [false, {}], "e": "caf\u00e9"})");
  ASSERT_EQ(n.kind, JsonNode::Kind::kObject);
  ASSERT_EQ(n.members.size(), 5u);
  EXPECT_EQ(n.members[0].first, "z");  // document order, not sorted
  EXPECT_EQ(n.members[4].first, "e");
  EXPECT_EQ(n.Find("z")->kind, JsonNode::Kind::kNull);
  EXPECT_TRUE(n.Find("b")->boolean);
  EXPECT_EQ(n.Find("s")->kind, JsonNode::Kind::kString);
  EXPECT_EQ(n.Find("s")->text, "1/5");
  ASSERT_EQ(n.Find("a")->items.size(), 2u);
  EXPECT_EQ(n.Find("a")->items[0].kind, JsonNode::Kind::kBool);
  EXPECT_FALSE(n.Find("a")->items[0].boolean);
  EXPECT_EQ(n.Find("a")->items[1].kind, JsonNode::Kind::kObject);
  EXPECT_EQ(n.Find("e")->text, "caf\xc3\xa9");
  EXPECT_EQ(n.Find("missing"), nullptr);
}

// JsonKindName gives the names used in error messages.
TEST(JsonReaderTest, KindNames) {
  EXPECT_STREQ(JsonKindName(JsonNode::Kind::kNull), "null");
  EXPECT_STREQ(JsonKindName(JsonNode::Kind::kBool), "boolean");
  EXPECT_STREQ(JsonKindName(JsonNode::Kind::kNumber), "number");
  EXPECT_STREQ(JsonKindName(JsonNode::Kind::kString), "string");
  EXPECT_STREQ(JsonKindName(JsonNode::Kind::kArray), "array");
  EXPECT_STREQ(JsonKindName(JsonNode::Kind::kObject), "object");
}

// A duplicate key at the top level is rejected with its pointer.
TEST(JsonReaderTest, DuplicateTopLevelKey) {
  StatusOr<JsonNode> r = ParseJson(R"({"a": 1, "b": 2, "a": 3})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().field(), "/a");
  EXPECT_NE(r.status().message().find("duplicate"), std::string::npos) << r.status().message();
}

// A duplicate nested key is rejected with the full pointer, through objects and arrays.
TEST(JsonReaderTest, DuplicateNestedKey) {
  StatusOr<JsonNode> r = ParseJson(R"({"plant": {"numerator": [1], "numerator": [2]}})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().field(), "/plant/numerator");

  r = ParseJson(R"({"a": [{"x": 1}, {"y": 1, "x": 1, "x": 2}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().field(), "/a/1/x");
}

// The duplicate's pointer escapes "/" and "~" (RFC 6901).
TEST(JsonReaderTest, DuplicateKeyPointerIsEscaped) {
  StatusOr<JsonNode> r = ParseJson(R"({"a/b": {"m~n": 1, "m~n": 2}})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().field(), "/a~1b/m~0n");
}

// The same key in sibling objects is not a duplicate.
TEST(JsonReaderTest, SameKeyInSiblingsIsFine) { MustParse(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 1}, {"x": 2}]})"); }

// {"k0":0,"k1":1,…,"k10":0,…} (the value is i mod 10) with `count` distinct keys, then `extra`
// appended verbatim.
std::string ManyKeys(int count, const std::string& extra = "") {
  std::string text = "{";
  for (int i = 0; i < count; ++i) text += (i ? ",\"k" : "\"k") + std::to_string(i) + "\":" + std::to_string(i % 10);
  return text + extra + "}";
}

// A large object (80,000 keys, under 1 MiB; the duplicate check switches from a scan to a hash
// set at 16 members) is read whole, in document order.
TEST(JsonReaderTest, ManyDistinctKeysKeepDocumentOrder) {
  const std::string text = ManyKeys(80000);
  ASSERT_LT(text.size(), std::size_t{1} << 20);
  const JsonNode n = MustParse(text);
  ASSERT_EQ(n.members.size(), 80000u);
  for (int i : {0, 15, 16, 17, 40000, 79999}) {
    EXPECT_EQ(n.members[static_cast<std::size_t>(i)].first, "k" + std::to_string(i));
    EXPECT_EQ(n.members[static_cast<std::size_t>(i)].second.text, std::to_string(i % 10));
  }
  const JsonNode* found = n.Find("k54321");
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->text, "1");
}

// A duplicate is found wherever it is: at the end of 80,000 keys, and on both sides of the
// switch to the hash set (the 16th and 17th member repeating an early key), in a nested object.
TEST(JsonReaderTest, DuplicateAmongManyKeys) {
  StatusOr<JsonNode> r = ParseJson(ManyKeys(80000, ",\"k12345\":0"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().field(), "/k12345");
  for (int members : {15, 16, 17, 40}) {
    const std::string inner = ManyKeys(members, ",\"k3\":0");
    r = ParseJson("{\"outer\": [1, " + inner + "]}");
    ASSERT_FALSE(r.ok()) << members;
    EXPECT_EQ(r.status().field(), "/outer/1/k3") << members;
    MustParse("{\"outer\": [1, " + ManyKeys(members, ",\"z\":0") + "]}");
  }
}

std::string Nested(int depth) { return std::string(static_cast<std::size_t>(depth), '[') + std::string(static_cast<std::size_t>(depth), ']'); }

// Nesting up to max_depth parses; one more level is InvalidArgument naming the limit.
TEST(JsonReaderTest, DepthLimit) {
  MustParse(Nested(32));
  StatusOr<JsonNode> r = ParseJson(Nested(33));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("32"), std::string::npos) << r.status().message();

  JsonLimits tight;
  tight.max_depth = 4;
  MustParse(R"({"a": {"b": [[1]]}})", tight);
  EXPECT_FALSE(ParseJson(R"({"a": {"b": [[[1]]]}})", tight).ok());
}

// A deeply nested hostile document fails cleanly (no stack overflow).
TEST(JsonReaderTest, HostileDepthFailsCleanly) {
  StatusOr<JsonNode> r = ParseJson(std::string(100000, '['));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
}

// Text longer than max_bytes is LimitExceeded; text of exactly max_bytes is fine.
TEST(JsonReaderTest, SizeLimit) {
  JsonLimits limits;
  limits.max_bytes = 10;
  MustParse("[1,2,3,45]", limits);  // 10 bytes
  StatusOr<JsonNode> r = ParseJson("[1,2,3,456]", limits);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kLimitExceeded);
  EXPECT_NE(r.status().message().find("10"), std::string::npos) << r.status().message();

  std::string big = "[" + std::string((1 << 20), '1') + "]";  // default limit 1 MiB
  r = ParseJson(big);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kLimitExceeded);
}

// Malformed JSON is InvalidArgument and the message names the byte offset of the fault.
TEST(JsonReaderTest, MalformedMentionsByteOffset) {
  // `{"a": [1, 2,]}`: the stray "]" is byte 12 (0-based), the 13th byte read.
  StatusOr<JsonNode> r = ParseJson(R"({"a": [1, 2,]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(std::regex_search(r.status().message(), std::regex("byte 1[23]\\b"))) << r.status().message();
}

// Each kind of broken text is refused without throwing.
TEST(JsonReaderTest, MalformedVariants) {
  for (const char* text : {"", "   ", "{", "[1,", "{\"a\" 1}", "{'a': 1}", "[1] [2]", "{} x", "[01]", "[.5]", "[1.]",
                           "[NaN]", "[Infinity]", "[\"unterminated]", "[\"\\x\"]", "{\"a\":}", "[1,,2]", "tru"}) {
    StatusOr<JsonNode> r = ParseJson(text);
    EXPECT_FALSE(r.ok()) << "accepted: " << text;
    if (!r.ok()) {
      EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument) << text;
      EXPECT_NE(r.status().message().find("byte"), std::string::npos) << text << " → " << r.status().message();
    }
  }
}

// RFC 6901 reference-token escaping: "~" first becomes "~0", then "/" becomes "~1".
TEST(JsonReaderTest, JsonPointerToken) {
  EXPECT_EQ(JsonPointerToken("plant"), "plant");
  EXPECT_EQ(JsonPointerToken(""), "");
  EXPECT_EQ(JsonPointerToken("a/b"), "a~1b");
  EXPECT_EQ(JsonPointerToken("m~n"), "m~0n");
  EXPECT_EQ(JsonPointerToken("~/"), "~0~1");
  EXPECT_EQ(JsonPointerToken("~1"), "~01");  // a literal "~1" must not read back as "/"
  EXPECT_EQ(JsonPointerToken("//"), "~1~1");
}

}  // namespace
}  // namespace dob
