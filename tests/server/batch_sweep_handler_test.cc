// Tests of server/batch_handler.h and server/sweep_handler.h without sockets: a batch answers
// every line in input order (slow, fast and bad lines mixed), echoes ids and line numbers,
// skips blank lines and keeps its limits; a sweep answers every point like POST /v1/g-lower.
// Reference values: the paper's bounds (docs/ARCHITECTURE.md §7), not the code's own output.
#include "server/batch_handler.h"
#include "server/sweep_handler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bad_requests.h"
#include "tests/test_files.h"

namespace dob {
namespace {

using testing::Json;
using testing::kPaperOuterGLower;

constexpr double kAffineOuterGLower = 165.181709412870;  // docs/ARCHITECTURE.md §7, edge theorem

std::string Compact(const std::string& json_text) { return Json::parse(json_text).dump(); }
std::string PaperLine() { return Compact(testing::kPaperRequest); }
std::string AffineLine() { return Compact(testing::ReadExample("paper-affine.json")); }
std::string WithId(const std::string& line, const Json& id) {
  Json j = Json::parse(line);
  Json out = Json::object();
  out["id"] = id;
  for (auto& [k, v] : j.items()) out[k] = v;
  return out.dump();
}

std::vector<Json> OutputLines(const HttpReply& reply) {
  std::vector<Json> out;
  std::size_t start = 0;
  while (start < reply.body.size()) {
    std::size_t end = reply.body.find('\n', start);
    EXPECT_NE(end, std::string::npos) << "every output line ends with a newline";
    if (end == std::string::npos) break;
    out.push_back(Json::parse(reply.body.substr(start, end - start), nullptr, false));
    start = end + 1;
  }
  return out;
}

HttpReply Batch(const std::string& body, const ServiceConfig& config = {}) {
  return HandleBatch(body, kNdjsonContentType, config);
}

// --- batch ---

// A slow line (the affine case, Edge theorem, tens of ms) first, fast and bad lines after it:
// the output keeps input order, echoes ids as given (string, number, absent) and numbers lines
// as in the input, blank lines included in the count but not answered.
TEST(HandleBatch, MixedLinesKeepInputOrder) {
  const std::string body = AffineLine() + "\n" +            // 1: slow
                           WithId(PaperLine(), "a") + "\n" +  // 2: fast, string id
                           "{\"plant\": \n" +                 // 3: malformed
                           "\n" +                             // 4: blank
                           WithId(PaperLine(), 7) + "\r\n" +  // 5: number id, CRLF
                           "   \n" +                          // 6: blank
                           testing::PaperWith([](Json& j) {
                             j["id"] = "bad";
                             j["gain"] = 2;
                           }) +
                           "\n";  // 7: unknown field
  ServiceConfig config;
  config.batch.workers = 2;
  HttpReply reply = Batch(body, config);
  ASSERT_EQ(reply.status, 200) << reply.body;
  EXPECT_EQ(reply.content_type, kNdjsonContentType);
  std::vector<Json> lines = OutputLines(reply);
  ASSERT_EQ(lines.size(), 5u) << reply.body;
  const std::vector<int> numbers = {1, 2, 3, 5, 7};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ASSERT_TRUE(lines[i].is_object()) << i;
    EXPECT_EQ(lines[i]["line"], numbers[i]);
    EXPECT_EQ(lines[i].contains("result") + lines[i].contains("error"), 1) << lines[i].dump().substr(0, 200);
  }
  EXPECT_TRUE(lines[0]["id"].is_null());
  EXPECT_NEAR(lines[0]["result"]["g_lower"].get<double>(), kAffineOuterGLower, 1e-9);
  EXPECT_EQ(lines[1]["id"], "a");
  EXPECT_NEAR(lines[1]["result"]["g_lower"].get<double>(), kPaperOuterGLower, 1e-12 * kPaperOuterGLower);
  EXPECT_TRUE(lines[2]["id"].is_null());
  EXPECT_EQ(lines[2]["error"]["status"], 400);
  EXPECT_EQ(lines[3]["id"], 7);
  EXPECT_NEAR(lines[3]["result"]["g_lower"].get<double>(), kPaperOuterGLower, 1e-12 * kPaperOuterGLower);
  EXPECT_EQ(lines[4]["id"], "bad");
  EXPECT_EQ(lines[4]["error"]["status"], 400);
  EXPECT_EQ(lines[4]["error"]["pointer"], "/gain");
}

// A line's result is exactly what POST /v1/g-lower answers for it, minus the timing.
TEST(HandleBatch, ResultIsTheGLowerResponse) {
  HttpReply single = HandleGLower(PaperLine(), ServiceConfig{});
  ASSERT_EQ(single.status, 200);
  std::vector<Json> lines = OutputLines(Batch(PaperLine() + "\n"));
  ASSERT_EQ(lines.size(), 1u);
  Json expected = Json::parse(single.body), got = lines[0]["result"];
  expected.erase("elapsed_ms");
  got.erase("elapsed_ms");
  EXPECT_EQ(got, expected);
}

// The same batch on 1 and on 3 workers gives the same lines.
TEST(HandleBatch, WorkerCountDoesNotChangeTheOutput) {
  std::string body;
  for (int i = 0; i < 12; ++i) {
    body += (i % 4 == 3 ? std::string("not json") : WithId(PaperLine(), i)) + "\n";
  }
  auto strip = [](std::vector<Json> lines) {
    for (Json& l : lines) {
      if (l.contains("result")) l["result"].erase("elapsed_ms");
    }
    return lines;
  };
  ServiceConfig one, three;
  one.batch.workers = 1;
  three.batch.workers = 3;
  three.batch.window = 2;  // raised to the worker count
  EXPECT_EQ(strip(OutputLines(Batch(body, one))), strip(OutputLines(Batch(body, three))));
}

// Each line has its own deadline: a line that runs out of time is a 504 error line, and the
// lines after it are answered.
TEST(HandleBatch, DeadlineIsPerLine) {
  ServiceConfig config;
  config.time_limit = std::chrono::milliseconds(1);  // the affine case needs tens of ms
  std::vector<Json> lines = OutputLines(Batch(WithId(AffineLine(), "slow") + "\n{]\n" + WithId(AffineLine(), "again") + "\n", config));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["id"], "slow");
  EXPECT_EQ(lines[0]["error"]["status"], 504);
  EXPECT_EQ(lines[1]["error"]["status"], 400);
  EXPECT_EQ(lines[2]["id"], "again");
  EXPECT_EQ(lines[2]["error"]["status"], 504);
}

// A line above the body limit is that line's 413; a limit of the analysis is its 422.
TEST(HandleBatch, PerLineLimits) {
  ServiceConfig config;
  config.decode.json.max_bytes = 1024;
  std::string big = PaperLine();
  big.insert(big.size() - 1, std::string(2000, ' '));
  const std::string degree = testing::PaperWith([](Json& j) {
    j["plant"]["denominator"] = Json::array({1});
    for (int i = 0; i < 45; ++i) j["plant"]["denominator"].push_back(0);
    j["plant"]["denominator"].push_back(1);
  });
  std::vector<Json> lines = OutputLines(Batch(big + "\n" + degree + "\n" + PaperLine() + "\n", config));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["error"]["status"], 413);
  EXPECT_EQ(lines[1]["error"]["status"], 422);
  EXPECT_NE(lines[1]["error"]["detail"].get<std::string>().find("degree"), std::string::npos);
  EXPECT_TRUE(lines[2].contains("result"));
}

// Refusals of the whole batch: media type (415), bytes (413), lines (422, blank lines not
// counted). Each is a problem.
TEST(HandleBatch, WholeBatchLimits) {
  const std::string two = PaperLine() + "\n\n\n" + PaperLine() + "\n";
  for (const char* type : {"application/json", "text/plain", ""}) {
    HttpReply r = HandleBatch(two, type, ServiceConfig{});
    EXPECT_EQ(r.status, 415) << type;
    EXPECT_EQ(r.content_type, kProblemContentType);
    EXPECT_EQ(Json::parse(r.body)["type"], "urn:dob-robust:problem:unsupported-media-type");
  }
  EXPECT_EQ(HandleBatch(two, "application/x-ndjson; charset=utf-8", ServiceConfig{}).status, 200);

  ServiceConfig lines2;
  lines2.batch.max_lines = 2;
  EXPECT_EQ(Batch(two, lines2).status, 200);
  HttpReply three = Batch(two + PaperLine() + "\n", lines2);
  EXPECT_EQ(three.status, 422);
  EXPECT_NE(Json::parse(three.body)["detail"].get<std::string>().find("--max-batch-lines"), std::string::npos);

  ServiceConfig bytes;
  bytes.batch.max_bytes = two.size();
  EXPECT_EQ(Batch(two, bytes).status, 200);
  HttpReply over = Batch(two + " ", bytes);
  EXPECT_EQ(over.status, 413);
  EXPECT_EQ(over.content_type, kProblemContentType);
}

// Only blank lines: an empty answer.
TEST(HandleBatch, EmptyBatch) {
  for (const char* body : {"", "\n", " \r\n\t\n"}) {
    HttpReply r = Batch(body);
    EXPECT_EQ(r.status, 200);
    EXPECT_EQ(r.body, "");
  }
}

// RunBatch stops when its output goes away: no further line is started, so at most the
// look-ahead window of lines is analysed beyond the ones written.
TEST(RunBatch, StopsWhenTheOutputCloses) {
  std::string body;
  for (int i = 0; i < 200; ++i) body += PaperLine() + "\n";
  ServiceConfig config;
  config.batch.workers = 2;
  config.batch.window = 4;
  std::vector<BatchLine> lines;
  ASSERT_FALSE(PrepareBatch(body, std::nullopt, config, lines).has_value());
  int written = 0;
  BatchStats stats = RunBatch(lines, config, [&](std::string_view) { return ++written < 3; });
  EXPECT_TRUE(stats.stopped);
  EXPECT_EQ(written, 3);
  EXPECT_EQ(stats.results, 3u);
  EXPECT_GE(stats.skipped, 200u - 3u - 4u);
}

// --- sweep ---

Json SweepBody(const Json& vary, const std::string& base = testing::kPaperRequest) {
  return Json{{"base", Json::parse(base)}, {"vary", vary}};
}

// Each point's fields are those of the g-lower response for the same request; kp = 10 is the
// paper's design (g_lower 24.0173230361747).
TEST(HandleSweep, PointsMatchGLowerResponses) {
  HttpReply reply = HandleSweep(SweepBody(Json{{"path", "/controller/pid/kp"}, {"values", {10, "12", 8.5}}}).dump(), ServiceConfig{});
  ASSERT_EQ(reply.status, 200) << reply.body;
  EXPECT_EQ(reply.content_type, kJsonContentType);
  Json j = Json::parse(reply.body);
  EXPECT_EQ(j["path"], "/controller/pid/kp");
  EXPECT_EQ(j["scale"], "values");
  EXPECT_TRUE(j["values_exact"].get<bool>());
  EXPECT_TRUE(j["elapsed_ms"].is_number());
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_NEAR(j["points"][0]["g_lower"].get<double>(), kPaperOuterGLower, 1e-12 * kPaperOuterGLower);
  const std::vector<std::string> values = {"10", "12", "8.5"};
  for (std::size_t i = 0; i < 3; ++i) {
    const Json& p = j["points"][i];
    EXPECT_EQ(p["value"], values[i]);
    const std::string request = testing::PaperWith([&](Json& r) { r["controller"]["pid"]["kp"] = Json::parse(values[i]); });
    Json single = Json::parse(HandleGLower(request, ServiceConfig{}).body);
    for (const char* key : {"g_lower", "g_lower_exact", "stable_set", "exact", "conservative", "stable_set_is", "decided"}) {
      EXPECT_EQ(p[key], single[key]) << i << " " << key;
    }
    // What a study needs beside the bound: what limits it and each loop's own bound.
    ASSERT_EQ(p["limited_by"].size(), single["limited_by"].size()) << i;
    for (std::size_t c = 0; c < p["limited_by"].size(); ++c) {
      EXPECT_EQ(p["limited_by"][c]["loop"], single["limited_by"][c]["loop"]);
      EXPECT_EQ(p["limited_by"][c]["description"], single["limited_by"][c]["description"]);
    }
    for (const char* loop : {"inner", "outer"}) {
      EXPECT_EQ(p["loops"][loop]["g_lower"], single["loops"][loop]["g_lower"]) << i << " " << loop;
      EXPECT_EQ(p["loops"][loop]["g_lower_exact"], single["loops"][loop]["g_lower_exact"]) << i << " " << loop;
      EXPECT_EQ(p["loops"][loop]["method"], single["loops"][loop]["method"]) << i << " " << loop;
    }
    EXPECT_FALSE(p.contains("error"));
  }
}

// A conservative method's points say so: Kharitonov on the hull of the affine paper example finds
// no bound, which a point reports as not decided, never as an exact empty set.
TEST(HandleSweep, ConservativePointsAreUndecided) {
  const std::string base = Json::parse(testing::ReadExample("paper-affine.json")).dump();
  Json request = SweepBody(Json{{"path", "/controller/pid/kp"}, {"values", {10}}}, base);
  request["base"]["method"] = "kharitonov";
  HttpReply reply = HandleSweep(request.dump(), ServiceConfig{});
  ASSERT_EQ(reply.status, 200) << reply.body;
  const Json p = Json::parse(reply.body)["points"][0];
  EXPECT_TRUE(p["g_lower"].is_null());
  EXPECT_TRUE(p["conservative"].get<bool>());
  EXPECT_EQ(p["stable_set_is"], "subset");
  EXPECT_FALSE(p["decided"].get<bool>());
  EXPECT_NE(p["undecided_reason"].get<std::string>().find("\"edge\""), std::string::npos);
  EXPECT_FALSE(p["loops"]["outer"]["decided"].get<bool>());
}

// A bound of an interval can be swept; a value that makes the interval backwards fails that
// point (400, pointer below /base) and the sweep goes on.
TEST(HandleSweep, IntervalBoundAndFailingPoint) {
  HttpReply reply = HandleSweep(
      SweepBody(Json{{"path", "/plant/denominator/0/1"}, {"values", {8, "1/10", 4}}}).dump(), ServiceConfig{});
  ASSERT_EQ(reply.status, 200) << reply.body;
  Json j = Json::parse(reply.body);
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_NEAR(j["points"][0]["g_lower"].get<double>(), kPaperOuterGLower, 1e-12 * kPaperOuterGLower);
  EXPECT_EQ(j["points"][1]["value"], "1/10");
  EXPECT_EQ(j["points"][1]["error"]["status"], 400);
  EXPECT_EQ(j["points"][1]["error"]["pointer"], "/base/plant/denominator/0");
  EXPECT_FALSE(j["points"][1].contains("g_lower"));
  EXPECT_TRUE(j["points"][2]["g_lower"].is_number());
}

// A point the analysis refuses (here the model's written-degree rule, core/model.h, as a domain
// path) names its field below /base too, counted in the wire's descending order.
TEST(HandleSweep, AnalysisRefusalPointsBelowBase) {
  HttpReply reply = HandleSweep(SweepBody(Json{{"path", "/plant/numerator/0"}, {"values", {1, 0}}}).dump(), ServiceConfig{});
  ASSERT_EQ(reply.status, 200) << reply.body;
  Json j = Json::parse(reply.body);
  ASSERT_EQ(j["points"].size(), 2u);
  EXPECT_TRUE(j["points"][0]["g_lower"].is_number());
  EXPECT_EQ(j["points"][1]["error"]["status"], 400);
  EXPECT_EQ(j["points"][1]["error"]["pointer"], "/base/plant/numerator/0");
  EXPECT_NE(j["points"][1]["error"]["detail"].get<std::string>().find("leading coefficient is zero"), std::string::npos);
}

// Grids: a linear one is exact and ordered; a log one says it is numeric.
TEST(HandleSweep, Grids) {
  Json linear = Json::parse(HandleSweep(SweepBody(Json{{"path", "/controller/pid/ki"}, {"from", 20}, {"to", 30}, {"steps", 4}}).dump(),
                                        ServiceConfig{})
                                .body);
  ASSERT_EQ(linear["points"].size(), 5u);
  EXPECT_EQ(linear["points"][1]["value"], "45/2");
  EXPECT_EQ(linear["points"][4]["value"], "30");
  EXPECT_NEAR(linear["points"][4]["g_lower"].get<double>(), kPaperOuterGLower, 1e-12 * kPaperOuterGLower);
  Json log = Json::parse(HandleSweep(SweepBody(Json{{"path", "/controller/pid/kp"}, {"from", 1}, {"to", 100}, {"steps", 2}, {"scale", "log"}}).dump(),
                                     ServiceConfig{})
                             .body);
  EXPECT_EQ(log["scale"], "log");
  EXPECT_FALSE(log["values_exact"].get<bool>());
  ASSERT_EQ(log["points"].size(), 3u);
  EXPECT_NEAR(log["points"][1]["value_number"].get<double>(), 10.0, 1e-12);
}

// The deadline applies to each point: every point of the affine case under 1 ms is a 504 error
// point and the sweep itself answers 200.
TEST(HandleSweep, DeadlineIsPerPoint) {
  ServiceConfig config;
  config.time_limit = std::chrono::milliseconds(1);
  HttpReply reply =
      HandleSweep(SweepBody(Json{{"path", "/controller/pid/kp"}, {"values", {10, 20}}}, testing::ReadExample("paper-affine.json")).dump(),
                  config);
  ASSERT_EQ(reply.status, 200) << reply.body;
  Json j = Json::parse(reply.body);
  for (const Json& p : j["points"]) EXPECT_EQ(p["error"]["status"], 504);
}

// A sweep that cannot run as a whole is a problem with the pointer; an oversized body is 413.
TEST(HandleSweep, Refusals) {
  HttpReply bad = HandleSweep(SweepBody(Json{{"path", "/controller/pid/kx"}, {"values", {1}}}).dump(), ServiceConfig{});
  EXPECT_EQ(bad.status, 400);
  EXPECT_EQ(bad.content_type, kProblemContentType);
  EXPECT_EQ(Json::parse(bad.body)["pointer"], "/vary/path");
  HttpReply steps = HandleSweep(SweepBody(Json{{"path", "/controller/pid/kp"}, {"from", 1}, {"to", 2}, {"steps", 5000}}).dump(),
                                ServiceConfig{});
  EXPECT_EQ(steps.status, 422);
  EXPECT_EQ(Json::parse(steps.body)["pointer"], "/vary/steps");
  ServiceConfig small;
  small.decode.json.max_bytes = 100;
  EXPECT_EQ(HandleSweep(SweepBody(Json{{"path", "/controller/pid/kp"}, {"values", {1}}}).dump(), small).status, 413);
}

// A numeric base gives numeric points (no exact forms).
TEST(HandleSweep, NumericMethod) {
  const std::string base = testing::PaperWith([](Json& j) { j["method"] = "numeric"; });
  Json j = Json::parse(HandleSweep(SweepBody(Json{{"path", "/controller/pid/kp"}, {"values", {10}}}, base).dump(), ServiceConfig{}).body);
  ASSERT_EQ(j["points"].size(), 1u);
  EXPECT_NEAR(j["points"][0]["g_lower"].get<double>(), kPaperOuterGLower, 1e-8 * kPaperOuterGLower);
  EXPECT_TRUE(j["points"][0]["g_lower_exact"].is_null());
  EXPECT_FALSE(j["points"][0]["exact"].get<bool>());
}

}  // namespace
}  // namespace dob
