// Tests of proto/window_request.h and proto/window_response.h: what a window body decodes to,
// what it refuses with which pointer, and the answer's members (docs/api.md "POST /v1/window").
#include "proto/window_request.h"
#include "proto/window_response.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace dob {
namespace {

using Json = nlohmann::json;

constexpr const char* kBox = R"("plant": {"numerator": [1, 9], "denominator": [[0.2, 8], [3, 15], [12, 32]]},
    "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]}, "controller": {"pid": {"kp": 10, "ki": 30, "kd": 0.5}})";

std::string Body(const std::string& extra) { return std::string("{") + kBox + extra + "}"; }

TEST(DecodeWindowRequestTest, ConstraintsAndTheirDefaults) {
  StatusOr<WindowRequest> r = DecodeWindowRequest(Body(R"(, "require": ["outer"],
      "unstructured": {"weight": {"numerator": [2, 120], "denominator": [1, 600]}, "form": "multiplicative", "delta": "complex"},
      "performance": {"weight": {"numerator": [0.5, 10], "denominator": [1, 0.5]}, "robust": true, "loops": ["inner", "outer"]},
      "noise": {"weight": {"numerator": [1], "denominator": [1, 100]}, "loops": ["inner"]},
      "sensitivity_peak": {"limit": "3/2"})"));
  ASSERT_TRUE(r.ok()) << r.status().message() << " at " << r.status().field();
  ASSERT_EQ(r->constraints.size(), 4u);  // in the order unstructured, performance, noise, sensitivity_peak
  const auto* u = std::get_if<UnmodelledDynamics>(&r->constraints[0].kind);
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->weight.numerator, Polynomial({120, 2}));  // ascending
  EXPECT_EQ(r->constraints[0].loops, std::vector<Loop>{Loop::kOuter});  // the body's require
  const auto* p = std::get_if<NominalPerformance>(&r->constraints[1].kind);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->weight.denominator, Polynomial({MakeRational(1, 2), 1}));  // 0.5 read as 1/2
  EXPECT_EQ(r->constraints[1].loops, (std::vector<Loop>{Loop::kInner, Loop::kOuter}));
  EXPECT_TRUE(p->robust);
  const auto* n = std::get_if<SensorNoise>(&r->constraints[2].kind);
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->weight.denominator, Polynomial({100, 1}));
  EXPECT_EQ(r->constraints[2].loops, std::vector<Loop>{Loop::kInner});
  const auto* m = std::get_if<SensitivityPeak>(&r->constraints[3].kind);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->limit, MakeRational(3, 2));
  EXPECT_TRUE(DecodeWindowRequest(Body("")).ok());  // no constraint: the box's set alone
}

TEST(DecodeWindowRequestTest, RefusalsNameTheField) {
  const std::vector<std::tuple<std::string, StatusCode, std::string>> cases = {
      {R"(, "unstructured": {"weight": {"numerator": [1], "denominator": [[1, 2], 1]}})", StatusCode::kInvalidArgument,
       "/unstructured/weight/denominator/0"},
      {R"(, "unstructured": {"weight": {"numerator": [0, 1], "denominator": [1, 1]}})", StatusCode::kInvalidArgument,
       "/unstructured/weight/numerator/0"},
      {R"(, "unstructured": {"weight": {"numerator": [1]}})", StatusCode::kInvalidArgument, "/unstructured/weight/denominator"},
      {R"(, "unstructured": {"weight": {"numerator": [1], "denominator": [1, 1]}, "form": "additive"})",
       StatusCode::kUnsupported, "/unstructured/form"},
      {R"(, "unstructured": {"weight": {"numerator": [1], "denominator": [1, 1]}, "delta": [-0.2, 1]})",
       StatusCode::kUnsupported, "/unstructured/delta"},
      {R"(, "unstructured": {"weight": {"numerator": [1], "denominator": [1, 1]}, "delta": "real"})",
       StatusCode::kInvalidArgument, "/unstructured/delta"},
      {R"(, "performance": {"weight": {"numerator": [1], "denominator": [1, 1]}, "loops": ["middle"]})",
       StatusCode::kInvalidArgument, "/performance/loops/0"},
      {R"(, "sensitivity_peak": {"limit": "two"})", StatusCode::kInvalidArgument, "/sensitivity_peak/limit"},
      {R"(, "performance": {"weight": {"numerator": [1], "denominator": [1, 1]}, "robust": 1})", StatusCode::kInvalidArgument,
       "/performance/robust"},
      {R"(, "sensitivity_peak": {"limit": 2, "extra": 1})", StatusCode::kInvalidArgument, "/sensitivity_peak/extra"},
      {R"(, "noise": {"weight": {"numerator": [1], "denominator": [1, 1]}, "robust": true})", StatusCode::kInvalidArgument,
       "/noise/robust"},
      {R"(, "at_g0": [10])", StatusCode::kInvalidArgument, "/at_g0"},
      {R"(, "plots": true)", StatusCode::kInvalidArgument, "/plots"},
      {R"(, "unknown": 1)", StatusCode::kInvalidArgument, "/unknown"},
  };
  for (const auto& [extra, code, pointer] : cases) {
    StatusOr<WindowRequest> r = DecodeWindowRequest(Body(extra));
    ASSERT_FALSE(r.ok()) << extra;
    EXPECT_EQ(r.status().code(), code) << extra << ": " << r.status().message();
    EXPECT_EQ(r.status().field(), pointer) << extra << ": " << r.status().message();
  }
}

// An unknown field is refused with the window's own allowed fields, the constraints among them.
TEST(DecodeWindowRequestTest, UnknownFieldNamesTheWindowsFields) {
  StatusOr<WindowRequest> r = DecodeWindowRequest(Body(R"(, "perfomance": {})"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().field(), "/perfomance");
  EXPECT_NE(r.status().message().find("\"performance\", \"noise\", \"sensitivity_peak\""), std::string::npos)
      << r.status().message();
}

// The answer's members, for the box with W_S on the inner loop (its bound: docs/window.md §2).
TEST(EncodeWindowResultTest, Members) {
  StatusOr<WindowRequest> r = DecodeWindowRequest(
      Body(R"(, "unstructured": {"weight": {"numerator": [2, 120], "denominator": [1, 600]}, "loops": ["inner"]})"));
  ASSERT_TRUE(r.ok());
  StatusOr<WindowResult> result = AnalyzeWindow({r->base.problem, r->constraints}, r->base.options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  const Json j = Json::parse(EncodeWindowResult(*result).value());
  for (const char* key : {"window", "recommended", "exact", "window_is", "joint", "g_lower", "g_lower_exact", "box",
                          "constraints", "summary", "elapsed_ms"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["window_is"], "exact");
  EXPECT_EQ(j["joint"], false);
  ASSERT_EQ(j["window"].size(), 2u);
  const Json& last = j["window"][1];
  EXPECT_EQ(last["to_conditions"][0]["source"], "gain_bound");
  EXPECT_EQ(last["to_conditions"][0]["condition"], "gain_peak");
  EXPECT_EQ(last["to_conditions"][0]["loop"], "inner");
  EXPECT_EQ(last["to_conditions"][0]["constraint"], "unmodelled dynamics, ‖W·T‖∞ < 1");
  EXPECT_EQ(last["from_conditions"][0]["source"], "kharitonov");  // the box's g_lower binds below
  // The end is the larger root of g0⁴ − 393600 g0² + 1.44·10¹⁰, in g0² a quadratic: the exact form
  // carries it (up to the primitive integer scaling).
  EXPECT_EQ(last["to_exact"]["polynomial"], Json::parse("[1, 0, -393600, 0, 14400000000]"));
  EXPECT_EQ(j["recommended"]["to"], last["to"]);
  EXPECT_EQ(j["recommended"]["rule"].get<std::string>().rfind("the window's interval with the largest finite upper end", 0), 0u);
  ASSERT_EQ(j["constraints"].size(), 1u);
  EXPECT_EQ(j["constraints"][0]["field"], "unstructured");
  EXPECT_EQ(j["box"]["stable_set_is"], "exact");
  EXPECT_EQ(EncodeWindowResult(*result, -1, Deadline::In(std::chrono::milliseconds(0))).status().code(),
            StatusCode::kDeadlineExceeded);
}

}  // namespace
}  // namespace dob
