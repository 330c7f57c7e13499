// Tests of proto/family_response.h: the answer's fields and their shapes (README "POST
// /v1/family"), on families whose answers are known by hand.
#include "proto/family_response.h"

#include <gtest/gtest.h>

#include <map>

#include <nlohmann/json.hpp>

#include "proto/family_request.h"

namespace dob {
namespace {

using Json = nlohmann::json;

Json Answer(const std::string& body) {
  StatusOr<FamilyRequest> p = DecodeFamilyRequest(body);
  EXPECT_TRUE(p.ok()) << p.status().message();
  if (!p.ok()) return Json();
  FamilyOptions options;
  options.method = p->method;
  options.margin = p->margin;
  StatusOr<FamilyResult> r = AnalyzeFamily(p->problem, options);
  EXPECT_TRUE(r.ok()) << r.status().message();
  if (!r.ok()) return Json();
  return Json::parse(EncodeFamilyResult(*r, WrittenDegreesOf(p->problem)).value());
}

// A parameter's origin is its pointer in the request as written: the interval at index 1 of a
// cubic multiplies s^2 ("c2").
TEST(FamilyResponseTest, ParameterOriginsArePointersIntoTheRequest) {
  Json j = Answer(R"({"coefficients": [1, [2, 3], "q", 1], "parameters": {"q": [4, 5]}})");
  ASSERT_EQ(j["parameters"].size(), 2u);
  std::map<std::string, std::string> origin;
  for (const Json& p : j["parameters"]) origin[p["name"]] = p["origin"];
  EXPECT_EQ(origin["q"], "/parameters/q");
  EXPECT_EQ(origin["c2"], "/coefficients/1");
}

// s³ + g s² + s + 1 on [0, 5]: (1, 5] by Routh (g > 1).
TEST(FamilyResponseTest, StableSetWithClosedRangeEnd) {
  Json j = Answer(R"({"coefficients": [1, "g", 1, 1], "free": {"name": "g", "range": [0, 5]}})");
  EXPECT_EQ(j["robustly_stable"], false);
  EXPECT_EQ(j["structure"], "interval");
  EXPECT_EQ(j["method"], "kharitonov");
  EXPECT_EQ(j["exact"], true);
  EXPECT_TRUE(j["reason"].is_string());
  EXPECT_EQ(j["free"]["name"], "g");
  EXPECT_EQ(j["free"]["range"], Json::parse(R"(["0", "5"])"));
  ASSERT_EQ(j["stable_set"].size(), 1u);
  const Json& iv = j["stable_set"][0];
  EXPECT_EQ(iv["from"], 1.0);
  EXPECT_EQ(iv["to"], 5.0);
  EXPECT_EQ(iv["from_closed"], false);
  EXPECT_EQ(iv["to_closed"], true);
  EXPECT_EQ(iv["from_exact"]["rational"], "1");
  EXPECT_EQ(iv["from_exact"]["polynomial"], Json::parse("[1, -1]"));
  EXPECT_EQ(iv["to_exact"]["rational"], "5");
  // The Routh bound comes from Δ2 = g·1 − 1·1 (no parameters: one member, no Kharitonov label).
  ASSERT_EQ(iv["from_conditions"].size(), 1u);
  EXPECT_EQ(iv["from_conditions"][0], "Hurwitz determinant Δ2 = 0 (roots on the imaginary axis)");
  EXPECT_TRUE(iv["to_conditions"].empty());  // a range end
  const Json& w = j["witness"];
  ASSERT_TRUE(w.is_object());
  EXPECT_TRUE(w["free_value"].is_string());
  EXPECT_TRUE(w["parameters"].is_object());
  ASSERT_EQ(w["polynomial"].size(), 4u);
  EXPECT_EQ(w["polynomial"][0], "1");
  EXPECT_EQ(w["polynomial"][1], w["free_value"]);  // descending: 1, g, 1, 1
  EXPECT_TRUE(w["violates"].is_string());
  EXPECT_TRUE(w["marginal"].is_boolean());
  ASSERT_EQ(w["roots"].size(), 3u);
  EXPECT_EQ(w["roots"][0].size(), 2u);
  EXPECT_EQ(j["degree"], 3);
  EXPECT_EQ(j["characteristic_polynomial"], Json::parse(R"(["1", "g", "1", "1"])"));
  EXPECT_TRUE(j["elapsed_ms"].is_number());
}

// An irrational end: s³ + g s² + g s + 2 needs g² > 2, so g > √2 on [0, ∞).
TEST(FamilyResponseTest, AlgebraicEndpointHasExactForms) {
  Json j = Answer(R"({"coefficients": [1, "g", "g", 2], "free": {"name": "g", "range": [0, null]}})");
  ASSERT_EQ(j["stable_set"].size(), 1u);
  const Json& iv = j["stable_set"][0];
  EXPECT_NEAR(iv["from"].get<double>(), 1.4142135623730951, 1e-16);
  EXPECT_TRUE(iv["to"].is_null());
  EXPECT_TRUE(iv["to_exact"].is_null());
  EXPECT_EQ(iv["from_exact"]["polynomial"], Json::parse("[1, 0, -2]"));
  EXPECT_EQ(iv["from_exact"]["decimal"].get<std::string>().rfind("1.41421356237309504880168872", 0), 0u);
  EXPECT_FALSE(iv["from_exact"].contains("rational"));
}

// Without a free parameter: no stable set, a witness with exact strings for every parameter.
TEST(FamilyResponseTest, BoxVerdictWithWitness) {
  Json j = Answer(R"({"coefficients": [1, "q", 1], "parameters": {"q": [-1, 1], "k": [3, 3]}})");
  EXPECT_EQ(j["robustly_stable"], false);
  EXPECT_TRUE(j["stable_set"].is_null());
  EXPECT_TRUE(j["free"].is_null());
  const Json& w = j["witness"];
  EXPECT_FALSE(w.contains("free_value"));
  EXPECT_TRUE(w["parameters"]["q"].is_string());
  EXPECT_EQ(w["parameters"]["k"], "3");  // the constant, for a complete point
}

// Multilinear and robustly stable (s² + (2 + q1q2)s + 1: every coefficient ≥ 1, by hand): the
// search finds nothing, so a null verdict, "no counterexample found" and the search's effort.
TEST(FamilyResponseTest, MultilinearWithoutCounterexampleIsNull) {
  Json j = Answer(R"({"coefficients": [1, "2 + q1*q2", 1], "parameters": {"q1": [-1, 1], "q2": [-1, 1]},
                      "free": {"name": "g"}})");
  EXPECT_TRUE(j["robustly_stable"].is_null());
  EXPECT_EQ(j["structure"], "multilinear");
  EXPECT_EQ(j["method"], "numeric");
  EXPECT_EQ(j["exact"], false);
  const std::string reason = j["reason"];
  EXPECT_EQ(reason.rfind("no counterexample found", 0), 0u) << reason;
  EXPECT_NE(reason.find("multilinear dependence: neither Kharitonov nor the Edge theorem is exact"), std::string::npos);
  EXPECT_TRUE(j["witness"].is_null());
  EXPECT_TRUE(j["stable_set"].is_null());
  const Json& s = j["search"];
  ASSERT_TRUE(s.is_object()) << j.dump();
  EXPECT_EQ(s["found"], false);
  EXPECT_GT(s["evaluations"].get<int>(), 0);
  EXPECT_TRUE(s["exact_checks"].is_number_integer());
  EXPECT_TRUE(s["solver"].is_string());
  EXPECT_LT(s["best_abscissa"].get<double>(), 0);
  EXPECT_TRUE(s["best_point"]["q1"].is_number());
  EXPECT_TRUE(s["best_point"]["q2"].is_number());
  EXPECT_EQ(s["seed"], 1);
  EXPECT_EQ(s["numeric"], true);
  // With a free parameter (here unused): the values searched, whole line.
  EXPECT_EQ(s["free_values"], Json::parse(R"(["-10", "-1", "0", "1", "10"])"));
  EXPECT_TRUE(s["best_free_value"].is_string());
  EXPECT_TRUE(s["found_at"].is_null());
  EXPECT_FALSE(j.contains("margin"));  // not asked
}

// Barmish's multilinear family (tests/solvers/family_analysis_test.cc), ε = 1/10: its centre
// (1/2, 1/2) has a2·a1 − a3·a0 = −1/10 < 0, so a member exists; the search returns one, in the
// witness shape of the exact path.
TEST(FamilyResponseTest, NumericWitnessHasTheWitnessShape) {
  Json j = Answer(R"({"coefficients": [1, "1 + q1 + q2", "1 + q1 + q2", "1/2 + 1/10 + 3*q1 + 3*q2 + 2*q1*q2"],
                      "parameters": {"q1": [0, 1], "q2": [0, 1]}, "method": "numeric"})");
  EXPECT_EQ(j["robustly_stable"], false);
  EXPECT_EQ(j["method"], "numeric");
  EXPECT_EQ(j["exact"], true);
  const Json& w = j["witness"];
  ASSERT_TRUE(w.is_object()) << j.dump();
  EXPECT_FALSE(w.contains("free_value"));
  EXPECT_TRUE(w["parameters"]["q1"].is_string());
  EXPECT_TRUE(w["parameters"]["q2"].is_string());
  EXPECT_EQ(w["polynomial"].size(), 4u);
  EXPECT_EQ(w["polynomial"][0], "1");
  EXPECT_TRUE(w["violates"].is_string());
  EXPECT_TRUE(w["marginal"].is_boolean());
  EXPECT_EQ(w["roots"].size(), 3u);
  EXPECT_EQ(j["search"]["found"], true);
  EXPECT_FALSE(j["search"].contains("free_values"));
}

// Margins (by hand in tests/solvers/family_analysis_test.cc): ρ = 2 with a crossing at
// ω ∈ [1, √3]; ρ = 2 by a degree drop, whose ω = ∞ is null; null for a multilinear family.
TEST(FamilyResponseTest, MarginShapes) {
  Json crossing = Answer(R"({"coefficients": [1, "a1", "a0"], "parameters": {"a1": ["1/2", "3/2"], "a0": ["3/2", "5/2"]},
                             "margin": true})");
  const Json& m = crossing["margin"];
  ASSERT_TRUE(m.is_object()) << crossing.dump();
  EXPECT_NEAR(m["value"].get<double>(), 2, 1e-9);
  EXPECT_EQ(m["cause"], "crossing");
  EXPECT_GE(m["frequency"].get<double>(), 1 - 1e-6);
  EXPECT_LE(m["frequency"].get<double>(), 1.7320508075688772 + 1e-6);
  EXPECT_EQ(m["numeric"], true);

  Json drop = Answer(R"({"coefficients": ["1 + q", 1], "parameters": {"q": ["-1/2", "1/2"]}, "margin": true})");
  EXPECT_NEAR(drop["margin"]["value"].get<double>(), 2, 1e-9);
  EXPECT_EQ(drop["margin"]["cause"], "degree_drop");
  EXPECT_TRUE(drop["margin"]["frequency"].is_null());

  Json zero = Answer(R"({"coefficients": [1, 1, [1, 3]], "margin": true})");
  EXPECT_NEAR(zero["margin"]["value"].get<double>(), 2, 1e-9);
  EXPECT_EQ(zero["margin"]["cause"], "zero_frequency");
  EXPECT_EQ(zero["margin"]["frequency"], 0.0);

  Json unbounded = Answer(R"({"coefficients": [1, 2, 1], "margin": true})");
  EXPECT_TRUE(unbounded["margin"]["value"].is_null());
  EXPECT_EQ(unbounded["margin"]["cause"], "unbounded");
  EXPECT_TRUE(unbounded["margin"]["frequency"].is_null());

  Json multilinear = Answer(R"({"coefficients": [1, "2 + q1*q2", 1], "parameters": {"q1": [-1, 1], "q2": [-1, 1]},
                                "margin": true})");
  ASSERT_TRUE(multilinear.contains("margin"));
  EXPECT_TRUE(multilinear["margin"].is_null());
  bool noted = false;
  for (const auto& n : multilinear["notes"]) noted = noted || n.get<std::string>().find("no margin") == 0;
  EXPECT_TRUE(noted) << multilinear["notes"].dump();
}

TEST(FamilyResponseTest, RobustlyStableHasNullReason) {
  Json j = Answer(R"({"coefficients": [1, "q", 1], "parameters": {"q": [1, 2]}})");
  EXPECT_EQ(j["robustly_stable"], true);
  EXPECT_TRUE(j["reason"].is_null());
  EXPECT_TRUE(j["witness"].is_null());
}

// Encoding refines each end of the stable set to 1e-32 under the request's deadline: one that
// has passed is DeadlineExceeded (the handler's 504), never a partial body.
TEST(FamilyResponseTest, EncodingKeepsTheDeadline) {
  StatusOr<FamilyRequest> p = DecodeFamilyRequest(R"({"coefficients": [1, "g", 1, 1], "free": {"name": "g", "range": [0, 5]}})");
  ASSERT_TRUE(p.ok());
  StatusOr<FamilyResult> r = AnalyzeFamily(p->problem, FamilyOptions{});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(EncodeFamilyResult(*r, WrittenDegreesOf(p->problem), -1, Deadline::In(std::chrono::milliseconds(0))).status().code(),
            StatusCode::kDeadlineExceeded);
  EXPECT_TRUE(EncodeFamilyResult(*r, WrittenDegreesOf(p->problem), -1, Deadline::In(std::chrono::hours(1))).ok());
}

}  // namespace
}  // namespace dob
