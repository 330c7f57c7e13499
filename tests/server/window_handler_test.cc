// Tests of server/window_handler.h without sockets, and of the route over 127.0.0.1: the README's
// window example and the refusals, each with its status and the pointer of the field as written
// (core's domain paths mapped by proto/wire_pointer.h).
#include "server/window_handler.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "proto/response.h"
#include "tests/test_files.h"

namespace dob {
namespace {

using Json = nlohmann::json;

using testing::ReadExample;

constexpr const char* kBox = R"("plant": {"numerator": [1, 9], "denominator": [[0.2, 8], [3, 15], [12, 32]]},
    "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]}, "controller": {"pid": {"kp": 10, "ki": 30, "kd": 0.5}})";

void ExpectProblem(const std::string& body, int status, const std::string& pointer, const std::string& word) {
  HttpReply reply = HandleWindow(body, ServiceConfig{});
  EXPECT_EQ(reply.status, status) << reply.body;
  EXPECT_EQ(reply.content_type, kProblemContentType) << reply.body;
  const Json j = Json::parse(reply.body, nullptr, false);
  EXPECT_EQ(j.value("pointer", ""), pointer) << reply.body;
  EXPECT_NE(j.value("detail", "").find(word), std::string::npos) << reply.body;
}

// examples/window-paper.json: the outer loop's ‖W_S·T‖∞ binds first (docs/window.md, README).
TEST(HandleWindowTest, ReadmeExample) {
  HttpReply reply = HandleWindow(ReadExample("window-paper.json"), ServiceConfig{});
  ASSERT_EQ(reply.status, 200) << reply.body;
  EXPECT_EQ(reply.content_type, kJsonContentType);
  const Json j = Json::parse(reply.body);
  EXPECT_EQ(j["summary"].get<std::string>().rfind("use g0 in (24.0173, 512.552) rad/s", 0), 0u) << j["summary"];
  ASSERT_EQ(j["constraints"].size(), 3u);  // W_S on both loops of require, the peak on the outer loop
  EXPECT_NEAR(j["constraints"][0]["stable_set"][0]["to"].get<double>(), 593.9541542653022, 1e-9);
  EXPECT_EQ(j["constraints"][2]["field"], "sensitivity_peak");
  EXPECT_TRUE(j["constraints"][2]["stable_set"][0]["to"].is_null());
}

TEST(HandleWindowTest, RefusalsPointIntoTheRequest) {
  const std::string box = std::string("{") + kBox;
  // Meaning, from core/window_problem.h (domain paths), mapped to pointers.
  ExpectProblem(box + R"(, "unstructured": {"weight": {"numerator": [2, 120], "denominator": [1, -600]}}})", 400,
                "/unstructured/weight/denominator", "not Hurwitz");
  ExpectProblem(box + R"(, "performance": {"weight": {"numerator": [1, 0, 0], "denominator": [1, 1]}}})", 400,
                "/performance/weight", "improper");
  ExpectProblem(box + R"(, "sensitivity_peak": {"limit": 0}})", 400, "/sensitivity_peak/limit", "positive");
  ExpectProblem(box + R"(, "sensitivity_peak": {"limit": 2, "loops": []}})", 400, "/sensitivity_peak/loops", "at least one");
  // The box's own rules keep their pointers: a zero leading plant coefficient, counted as written.
  ExpectProblem(R"({"plant": {"numerator": [1, 9], "denominator": [0, 1, 8, 20]},
      "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]}, "controller": {"pid": {"kp": 10}},
      "sensitivity_peak": {"limit": 2}})",
                400, "/plant/denominator/0", "leading coefficient is zero");
  // The weight's degree limit (core/window_problem.h kMaxWeightDegree = 10): 422 at its denominator.
  ExpectProblem(box + R"(, "performance": {"weight": {"numerator": [1], "denominator": [1, 11, 55, 165, 330, 462, 462, 330,
                165, 55, 11, 1]}}})",
                422, "/performance/weight/denominator", "the limit is 10");
  // What this version does not decide, and the numeric method: 422.
  ExpectProblem(box + R"(, "unstructured": {"weight": {"numerator": [1], "denominator": [1, 1]}, "form": "additive"}})", 422,
                "/unstructured/form", "not decided by this version");
  ExpectProblem(box + R"(, "method": "numeric"})", 422, "/method", "the window is exact");
}

}  // namespace
}  // namespace dob
