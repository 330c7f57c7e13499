// Tests of proto/batch.h (NDJSON lines: splitting, ids, encoding) and proto/sweep.h (sweep
// decoding, JSON pointers, grids, point substitution). Reference values are written by hand.
#include "proto/batch.h"
#include "proto/sweep.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <string>

namespace dob {
namespace {

using Json = nlohmann::ordered_json;

const char* kPaper = R"({"plant": {"numerator": [1, 9], "denominator": [[0.2, 8], [3, 15], [12, 32]]},
 "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]},
 "controller": {"pid": {"kp": 10, "ki": 30, "kd": 0.5}}, "dob": {"order": 1}})";

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  return text;
}

// --- batch lines ---

// Blank and white-space lines are skipped, "\r\n" is a line break, numbers count every line.
TEST(SplitBatchLines, SkipsBlankLinesAndKeepsLineNumbers) {
  std::vector<BatchLine> lines = SplitBatchLines("a\n\n  \t\r\nb\r\nc");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].number, 1);
  EXPECT_EQ(lines[0].text, "a");
  EXPECT_EQ(lines[1].number, 4);
  EXPECT_EQ(lines[1].text, "b");
  EXPECT_EQ(lines[2].number, 5);
  EXPECT_EQ(lines[2].text, "c");
  EXPECT_TRUE(SplitBatchLines("").empty());
  EXPECT_TRUE(SplitBatchLines("\n\n \n").empty());
  EXPECT_EQ(SplitBatchLines("x\n").size(), 1u);  // a final newline adds no line
}

// A string id is echoed as a JSON string (escaped), a number as written; the id is removed
// before decoding, so the request itself decodes.
TEST(DecodeBatchLine, IdsAreEchoedAndRemoved) {
  Json line = Json::parse(kPaper);
  line["id"] = "run \"7\"/β";
  BatchLineRequest a = DecodeBatchLine(line.dump());
  ASSERT_TRUE(a.request.ok()) << a.request.status().message();
  EXPECT_EQ(Json::parse(a.id_json), "run \"7\"/β");

  std::string text = OneLine(kPaper);
  text.insert(1, "\"id\": 1.50e3, ");
  BatchLineRequest b = DecodeBatchLine(text);
  ASSERT_TRUE(b.request.ok()) << b.request.status().message();
  EXPECT_EQ(b.id_json, "1.50e3");

  BatchLineRequest none = DecodeBatchLine(OneLine(kPaper));
  ASSERT_TRUE(none.request.ok());
  EXPECT_EQ(none.id_json, "null");
}

// An id of another kind is an error at /id; an unknown field still fails with its own pointer
// (and keeps the id); a line that is not JSON has no id.
TEST(DecodeBatchLine, BadLines) {
  for (const char* id : {"null", "true", "[1]", "{\"a\": 1}"}) {
    std::string text = OneLine(kPaper);
    text.insert(1, std::string("\"id\": ") + id + ", ");
    BatchLineRequest r = DecodeBatchLine(text);
    ASSERT_FALSE(r.request.ok()) << id;
    EXPECT_EQ(r.request.status().field(), "/id") << id;
    EXPECT_EQ(r.id_json, "null");
  }
  Json unknown = Json::parse(kPaper);
  unknown["id"] = "u";
  unknown["gain"] = 1;
  BatchLineRequest u = DecodeBatchLine(unknown.dump());
  ASSERT_FALSE(u.request.ok());
  EXPECT_EQ(u.request.status().field(), "/gain");
  EXPECT_EQ(u.id_json, "\"u\"");

  BatchLineRequest broken = DecodeBatchLine("{\"id\": \"x\", ");
  EXPECT_FALSE(broken.request.ok());
  EXPECT_EQ(broken.id_json, "null");
  EXPECT_FALSE(DecodeBatchLine("[1, 2]").request.ok());  // not an object
}

TEST(EncodeBatchLine, Shape) {
  EXPECT_EQ(EncodeBatchResult("\"a\"", 3, "{\"g_lower\":1}"), R"({"id":"a","line":3,"result":{"g_lower":1}})");
  EXPECT_EQ(EncodeBatchError("null", 12, "{\"status\":400}"), R"({"id":null,"line":12,"error":{"status":400}})");
}

TEST(IsNdjsonContentType, ParametersAndCase) {
  EXPECT_TRUE(IsNdjsonContentType("application/x-ndjson"));
  EXPECT_TRUE(IsNdjsonContentType("Application/X-NDJSON; charset=utf-8"));
  EXPECT_TRUE(IsNdjsonContentType(" application/x-ndjson ;charset=utf-8"));
  EXPECT_FALSE(IsNdjsonContentType("application/json"));
  EXPECT_FALSE(IsNdjsonContentType("application/x-ndjsonx"));
  EXPECT_FALSE(IsNdjsonContentType(""));
}

// --- JSON pointers ---

TEST(FindByPointer, Rfc6901) {
  StatusOr<JsonNode> doc = ParseJson(R"({"a": {"b/c": [10, 20], "m~n": 3, "": 4}})");
  ASSERT_TRUE(doc.ok());
  EXPECT_EQ(FindByPointer(*doc, ""), &*doc);
  ASSERT_NE(FindByPointer(*doc, "/a/b~1c/1"), nullptr);
  EXPECT_EQ(FindByPointer(*doc, "/a/b~1c/1")->text, "20");
  EXPECT_EQ(FindByPointer(*doc, "/a/m~0n")->text, "3");
  EXPECT_EQ(FindByPointer(*doc, "/a/")->text, "4");
  EXPECT_EQ(FindByPointer(*doc, "/a/b~1c/01"), nullptr);  // leading zero
  EXPECT_EQ(FindByPointer(*doc, "/a/b~1c/2"), nullptr);   // past the end
  EXPECT_EQ(FindByPointer(*doc, "/a/b~1c/-"), nullptr);
  EXPECT_EQ(FindByPointer(*doc, "/a/x"), nullptr);
  EXPECT_EQ(FindByPointer(*doc, "a"), nullptr);     // not a pointer
  EXPECT_EQ(FindByPointer(*doc, "/a/m~2n"), nullptr);  // bad escape
}

// --- sweeps ---

std::string Sweep(const Json& vary, const std::string& base = kPaper) {
  return Json{{"base", Json::parse(base)}, {"vary", vary}}.dump();
}

TEST(DecodeSweepRequest, ValuesAreExactAndKeepTheirText) {
  StatusOr<SweepRequest> s = DecodeSweepRequest(Sweep(Json::parse(R"({"path": "/controller/pid/kp", "values": [10, "1/5", 0.2]})")));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->scale, "values");
  EXPECT_TRUE(s->values_exact);
  ASSERT_EQ(s->values.size(), 3u);
  EXPECT_EQ(s->values[0].value, 10);
  EXPECT_EQ(s->values[1].value, Rational(1, 5));
  EXPECT_EQ(s->values[2].value, Rational(1, 5));
  EXPECT_EQ(s->values[1].text, "1/5");
  EXPECT_EQ(s->values[2].text, "0.2");
}

// A linear grid between exact ends is exact: 1/3, 2/3, 1.
TEST(DecodeSweepRequest, LinearGridIsExact) {
  StatusOr<SweepRequest> s =
      DecodeSweepRequest(Sweep(Json::parse(R"({"path": "/plant/denominator/0/1", "from": "1/3", "to": 1, "steps": 2})")));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->scale, "linear");
  ASSERT_EQ(s->values.size(), 3u);
  EXPECT_EQ(s->values[0].text, "1/3");
  EXPECT_EQ(s->values[1].text, "2/3");
  EXPECT_EQ(s->values[2].text, "1");
  EXPECT_EQ(s->values[1].value, Rational(2, 3));
}

// A log grid keeps its ends exactly as written; inner points are decimals (numeric).
TEST(DecodeSweepRequest, LogGridIsNumericInside) {
  StatusOr<SweepRequest> s = DecodeSweepRequest(
      Sweep(Json::parse(R"({"path": "/controller/pid/kp", "from": 1, "to": "1e4", "steps": 4, "scale": "log"})")));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->scale, "log");
  EXPECT_FALSE(s->values_exact);
  ASSERT_EQ(s->values.size(), 5u);
  EXPECT_EQ(s->values[0].text, "1");
  EXPECT_EQ(s->values[4].text, "1e4");
  EXPECT_EQ(s->values[4].value, 10000);
  for (int k = 1; k < 4; ++k) {
    EXPECT_NEAR(ToDouble(s->values[static_cast<std::size_t>(k)].value), std::pow(10.0, k), 1e-9 * std::pow(10.0, k));
    EXPECT_EQ(ParseRational(s->values[static_cast<std::size_t>(k)].text).value(), s->values[static_cast<std::size_t>(k)].value);
  }
}

struct BadSweep {
  const char* name;
  std::string body;
  StatusCode code;
  const char* pointer;
};

TEST(DecodeSweepRequest, ErrorsPointAtTheField) {
  Json with_plots = Json::parse(kPaper);
  with_plots["plots"] = true;
  Json bad_base = Json::parse(kPaper);
  bad_base["plant"]["numerator"] = "x";
  Json many = Json::array();
  for (int i = 0; i < 1002; ++i) many.push_back(i);
  const std::vector<BadSweep> cases = {
      {"malformed", "{\"base\": ", StatusCode::kInvalidArgument, ""},
      {"unknown member", Json{{"base", Json::parse(kPaper)}, {"vary", {{"path", "/controller/pid/kp"}, {"values", {1}}}}, {"x", 1}}.dump(),
       StatusCode::kInvalidArgument, "/x"},
      {"no base", Json{{"vary", {{"path", "/controller/pid/kp"}, {"values", {1}}}}}.dump(), StatusCode::kInvalidArgument, "/base"},
      {"bad base", Sweep(Json{{"path", "/controller/pid/kp"}, {"values", {1}}}, bad_base.dump()), StatusCode::kInvalidArgument,
       "/base/plant/numerator"},
      {"base asks for plots", Sweep(Json{{"path", "/controller/pid/kp"}, {"values", {1}}}, with_plots.dump()),
       StatusCode::kInvalidArgument, "/base/plots"},
      {"no vary", Json{{"base", Json::parse(kPaper)}}.dump(), StatusCode::kInvalidArgument, "/vary"},
      {"no path", Sweep(Json{{"values", {1}}}), StatusCode::kInvalidArgument, "/vary/path"},
      {"path not found", Sweep(Json{{"path", "/controller/pid/kx"}, {"values", {1}}}), StatusCode::kInvalidArgument, "/vary/path"},
      {"path not a pointer", Sweep(Json{{"path", "controller/pid/kp"}, {"values", {1}}}), StatusCode::kInvalidArgument, "/vary/path"},
      {"path at an interval", Sweep(Json{{"path", "/plant/denominator/0"}, {"values", {1}}}), StatusCode::kInvalidArgument,
       "/vary/path"},
      {"path at an object", Sweep(Json{{"path", "/controller/pid"}, {"values", {1}}}), StatusCode::kInvalidArgument, "/vary/path"},
      {"path is not a string", Sweep(Json{{"path", 3}, {"values", {1}}}), StatusCode::kInvalidArgument, "/vary/path"},
      {"empty values", Sweep(Json{{"path", "/controller/pid/kp"}, {"values", Json::array()}}), StatusCode::kInvalidArgument,
       "/vary/values"},
      {"too many values", Sweep(Json{{"path", "/controller/pid/kp"}, {"values", many}}), StatusCode::kLimitExceeded, "/vary/values"},
      {"bad value", Sweep(Json{{"path", "/controller/pid/kp"}, {"values", {1, "abc"}}}), StatusCode::kInvalidArgument,
       "/vary/values/1"},
      {"values and a grid", Sweep(Json{{"path", "/controller/pid/kp"}, {"values", {1}}, {"steps", 2}}), StatusCode::kInvalidArgument,
       "/vary/steps"},
      {"no steps", Sweep(Json{{"path", "/controller/pid/kp"}, {"from", 1}, {"to", 2}}), StatusCode::kInvalidArgument, "/vary/steps"},
      {"steps 0", Sweep(Json{{"path", "/controller/pid/kp"}, {"from", 1}, {"to", 2}, {"steps", 0}}), StatusCode::kInvalidArgument,
       "/vary/steps"},
      {"steps 1.5", Sweep(Json{{"path", "/controller/pid/kp"}, {"from", 1}, {"to", 2}, {"steps", 1.5}}),
       StatusCode::kInvalidArgument, "/vary/steps"},
      {"steps a string", Sweep(Json{{"path", "/controller/pid/kp"}, {"from", 1}, {"to", 2}, {"steps", "3"}}),
       StatusCode::kInvalidArgument, "/vary/steps"},
      {"steps 1001", Sweep(Json{{"path", "/controller/pid/kp"}, {"from", 1}, {"to", 2}, {"steps", 1001}}),
       StatusCode::kLimitExceeded, "/vary/steps"},
      {"bad scale", Sweep(Json{{"path", "/controller/pid/kp"}, {"from", 1}, {"to", 2}, {"steps", 2}, {"scale", "cubic"}}),
       StatusCode::kInvalidArgument, "/vary/scale"},
      {"log from 0", Sweep(Json{{"path", "/controller/pid/kp"}, {"from", 0}, {"to", 2}, {"steps", 2}, {"scale", "log"}}),
       StatusCode::kInvalidArgument, "/vary/from"},
      {"log to negative", Sweep(Json{{"path", "/controller/pid/kp"}, {"from", 1}, {"to", -2}, {"steps", 2}, {"scale", "log"}}),
       StatusCode::kInvalidArgument, "/vary/to"},
      {"bad from", Sweep(Json{{"path", "/controller/pid/kp"}, {"from", "one"}, {"to", 2}, {"steps", 2}}),
       StatusCode::kInvalidArgument, "/vary/from"},
      {"unknown vary member", Sweep(Json{{"path", "/controller/pid/kp"}, {"values", {1}}, {"step", 2}}),
       StatusCode::kInvalidArgument, "/vary/step"},
  };
  for (const BadSweep& c : cases) {
    StatusOr<SweepRequest> s = DecodeSweepRequest(c.body);
    ASSERT_FALSE(s.ok()) << c.name;
    EXPECT_EQ(s.status().code(), c.code) << c.name << ": " << s.status().message();
    EXPECT_EQ(s.status().field(), c.pointer) << c.name << ": " << s.status().message();
    EXPECT_GT(s.status().message().size(), 15u) << c.name;
  }
}

// A point is base with the value written at the path; a value that breaks the request fails
// with a pointer below /base.
TEST(DecodeSweepPoint, SubstitutesExactlyAndPointsBelowBase) {
  StatusOr<SweepRequest> s =
      DecodeSweepRequest(Sweep(Json::parse(R"({"path": "/plant/denominator/0/0", "values": ["1/10", 9]})")));
  ASSERT_TRUE(s.ok()) << s.status().message();
  StatusOr<GLowerRequest> good = DecodeSweepPoint(*s, s->values[0]);
  ASSERT_TRUE(good.ok()) << good.status().message();
  // descending [[1/10, 8], ...] → the leading coefficient (s^2) is the last ascending entry
  EXPECT_EQ(good->problem.plant.denominator.ascending.back().lo, Rational(1, 10));
  StatusOr<GLowerRequest> bad = DecodeSweepPoint(*s, s->values[1]);  // [9, 8]: min above max
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().field(), "/base/plant/denominator/0");

  StatusOr<SweepRequest> order = DecodeSweepRequest(Sweep(Json::parse(R"({"path": "/dob/order", "values": [2, "1/2"]})")));
  ASSERT_TRUE(order.ok()) << order.status().message();
  StatusOr<GLowerRequest> two = DecodeSweepPoint(*order, order->values[0]);
  ASSERT_TRUE(two.ok()) << two.status().message();
  EXPECT_EQ(two->problem.dob.order, 2);
  StatusOr<GLowerRequest> half = DecodeSweepPoint(*order, order->values[1]);
  ASSERT_FALSE(half.ok());
  EXPECT_EQ(half.status().field(), "/base/dob/order");
}

TEST(EncodeSweep, CompactAndPrettyAgree) {
  StatusOr<SweepRequest> s = DecodeSweepRequest(Sweep(Json::parse(R"({"path": "/controller/pid/kp", "values": [1]})")));
  ASSERT_TRUE(s.ok());
  std::vector<std::string> points = {EncodeSweepPointError(s->values[0], R"({"status":504,"title":"Deadline exceeded"})")};
  Json compact = Json::parse(EncodeSweep(*s, points, 1.5));
  Json pretty = Json::parse(EncodeSweep(*s, points, 1.5, 2));
  EXPECT_EQ(compact, pretty);
  EXPECT_EQ(compact["path"], "/controller/pid/kp");
  EXPECT_EQ(compact["points"][0]["value"], "1");
  EXPECT_EQ(compact["points"][0]["error"]["status"], 504);
  EXPECT_EQ(compact["elapsed_ms"], 1.5);
}

// Batch lines, sweeps and sweep points are decoded (and points encoded) under the request's
// deadline: one that has passed is DeadlineExceeded.
TEST(DecodeSweepRequest, DecodingAndEncodingKeepTheDeadline) {
  const Deadline passed = Deadline::In(std::chrono::milliseconds(0));
  EXPECT_EQ(DecodeBatchLine(OneLine(kPaper), {}, passed).request.status().code(), StatusCode::kDeadlineExceeded);
  const std::string body = Sweep(Json::parse(R"({"path": "/controller/pid/kp", "values": [10]})"));
  EXPECT_EQ(DecodeSweepRequest(body, {}, passed).status().code(), StatusCode::kDeadlineExceeded);
  StatusOr<SweepRequest> s = DecodeSweepRequest(body);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(DecodeSweepPoint(*s, s->values[0], {}, passed).status().code(), StatusCode::kDeadlineExceeded);
  StatusOr<GLowerRequest> point = DecodeSweepPoint(*s, s->values[0]);
  ASSERT_TRUE(point.ok());
  StatusOr<AnalysisResult> result = Analyze(point->problem, AnalysisOptions{});
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(EncodeSweepPoint(s->values[0], *result, passed).status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_TRUE(EncodeSweepPoint(s->values[0], *result).ok());
}

}  // namespace
}  // namespace dob
