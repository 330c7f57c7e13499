// Tests of server/family_handler.h without sockets: answers known by hand come back as 200
// JSON; every bad input is a problem reply with its status, media type and pointer.
#include "server/family_handler.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "polynomial/rational.h"
#include "proto/response.h"
#include "tests/deadline_bounds.h"

namespace dob {
namespace {

using Json = nlohmann::json;

Json Ok(const std::string& body, const ServiceConfig& config = {}) {
  HttpReply reply = HandleFamily(body, config);
  EXPECT_EQ(reply.status, 200) << reply.body;
  EXPECT_EQ(reply.content_type, kJsonContentType);
  return Json::parse(reply.body, nullptr, false);
}

void ExpectProblem(const std::string& body, int status, const std::string& pointer, const ServiceConfig& config = {}) {
  HttpReply reply = HandleFamily(body, config);
  EXPECT_EQ(reply.status, status) << body << "\n" << reply.body;
  EXPECT_EQ(reply.content_type, kProblemContentType);
  Json j = Json::parse(reply.body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << reply.body;
  EXPECT_EQ(j["status"], status);
  EXPECT_TRUE(j["detail"].is_string());
  if (pointer.empty()) {
    EXPECT_FALSE(j.contains("pointer")) << reply.body;
  } else {
    EXPECT_EQ(j.value("pointer", ""), pointer) << reply.body;
  }
}

// s² + q s + 1: stable for q ∈ [1, 2], not for q ∈ [−1, 1] (s coefficient must be positive).
TEST(HandleFamilyTest, BoxVerdicts) {
  Json stable = Ok(R"({"coefficients": [1, "q", 1], "parameters": {"q": [1, 2]}})");
  EXPECT_EQ(stable["robustly_stable"], true);
  Json unstable = Ok(R"({"coefficients": [1, "q", 1], "parameters": {"q": [-1, 1]}})");
  EXPECT_EQ(unstable["robustly_stable"], false);
  const std::string q = unstable["witness"]["parameters"]["q"];
  EXPECT_TRUE(q[0] == '-' || q == "0") << q;  // q <= 0
}

// s³ + g s² + s + 1 needs g > 1 (Routh); on [0, 5] the set is (1, 5].
TEST(HandleFamilyTest, FreeParameterRange) {
  Json j = Ok(R"({"coefficients": [1, "g", 1, 1], "free": {"name": "g", "range": [0, 5]}})");
  ASSERT_EQ(j["stable_set"].size(), 1u);
  EXPECT_EQ(j["stable_set"][0]["from"], 1.0);
  EXPECT_EQ(j["stable_set"][0]["from_closed"], false);
  EXPECT_EQ(j["stable_set"][0]["to"], 5.0);
  EXPECT_EQ(j["stable_set"][0]["to_closed"], true);
  // Pretty output is the same document.
  HttpReply pretty = HandleFamily(R"({"coefficients": [1, "g", 1, 1], "free": {"name": "g", "range": [0, 5]}})",
                                  ServiceConfig{}, true);
  EXPECT_NE(pretty.body.find("\n  "), std::string::npos);
}

TEST(HandleFamilyTest, BadInputIsAProblemWithItsPointer) {
  ExpectProblem(R"({"coefficients": [1, "q1 + q9"], "parameters": {"q1": [0, 1]}})", 400, "/coefficients/1");
  ExpectProblem(R"({"coefficients": [1, "q1"], "parameters": {"q1": [1, 0]}})", 400, "/parameters/q1");
  ExpectProblem(R"({"coefficients": [1, "q1"], "parameters": {"q1": [0, 1]}, "free": {"name": "q1"}})", 400,
                "/free/name");
  ExpectProblem(R"({"coefficients": []})", 400, "/coefficients");
  // The model's rule (core/family_problem.h) names the coefficient of s^2 by domain path; the
  // handler maps it to the index as written.
  ExpectProblem(R"({"coefficients": ["q1 - q1", 1, 1], "parameters": {"q1": [0, 1]}})", 400, "/coefficients/0");
  ExpectProblem(R"({"coefficients": [1, false]})", 400, "/coefficients/1");
  ExpectProblem(R"({"coefficients": [1, 1], "extra": 1})", 400, "/extra");
  ExpectProblem(R"({"coefficients": [1, 1)", 400, "");
  std::string degree = R"({"coefficients": [1)";
  for (int i = 0; i < 45; ++i) degree += ", 1";
  ExpectProblem(degree + "]}", 422, "/coefficients");
  std::string parameters = R"({"coefficients": [1, 1], "parameters": {)";
  for (int j = 0; j < 13; ++j) parameters += std::string(j ? ", " : "") + "\"q" + std::to_string(j) + "\": [0, 1]";
  ExpectProblem(parameters + "}}", 422, "/parameters");
}

// The worst-case search and the margin through the handler. Barmish's multilinear family with
// ε = 1/10 fails Routh at its centre (a2·a1 − a3·a0 = −1/10, by hand); with ε = −1/10 it is
// robustly stable (≥ 1/10 everywhere): null and the search's effort. s² + a1 s + a0 with
// a1 ∈ [1/2, 3/2], a0 ∈ [3/2, 5/2] has ρ = 2 (a1 reaches 0 first).
TEST(HandleFamilyTest, NumericSearchAndMargin) {
  Json found = Ok(R"({"coefficients": [1, "1 + q1 + q2", "1 + q1 + q2", "1/2 + 1/10 + 3*q1 + 3*q2 + 2*q1*q2"],
                      "parameters": {"q1": [0, 1], "q2": [0, 1]}, "method": "numeric"})");
  EXPECT_EQ(found["robustly_stable"], false);
  EXPECT_EQ(found["exact"], true);
  EXPECT_TRUE(found["witness"].is_object());
  Json none = Ok(R"({"coefficients": [1, "1 + q1 + q2", "1 + q1 + q2", "1/2 - 1/10 + 3*q1 + 3*q2 + 2*q1*q2"],
                     "parameters": {"q1": [0, 1], "q2": [0, 1]}, "method": "numeric"})");
  EXPECT_TRUE(none["robustly_stable"].is_null());
  EXPECT_EQ(none["reason"].get<std::string>().rfind("no counterexample found", 0), 0u);
  EXPECT_GT(none["search"]["evaluations"].get<int>(), 100);
  Json margin = Ok(R"({"coefficients": [1, "a1", "a0"], "parameters": {"a1": ["1/2", "3/2"], "a0": ["3/2", "5/2"]},
                       "margin": true})");
  EXPECT_NEAR(margin["margin"]["value"].get<double>(), 2, 1e-9);
  EXPECT_EQ(margin["margin"]["cause"], "crossing");
}

TEST(HandleFamilyTest, MethodAndMarginErrors) {
  ExpectProblem(R"({"coefficients": [1, 1], "method": "kharitonov"})", 400, "/method");
  ExpectProblem(R"({"coefficients": [1, 1], "method": null})", 400, "/method");
  ExpectProblem(R"({"coefficients": [1, 1], "margin": 1})", 400, "/margin");
  // A margin scales the box at one member: not with a free parameter.
  ExpectProblem(R"({"coefficients": [1, "g"], "free": {"name": "g"}, "margin": true})", 400, "/margin");
  HttpReply reply = HandleFamily(R"({"coefficients": [1, 1], "method": "edge"})", ServiceConfig{});
  const std::string detail = Json::parse(reply.body, nullptr, false).value("detail", "");
  EXPECT_NE(detail.find("allowed: \"auto\", \"numeric\""), std::string::npos) << reply.body;
}

// The service's limits apply: a lowered degree limit, and the body size (413).
TEST(HandleFamilyTest, ServiceLimits) {
  ServiceConfig config;
  config.analysis.limits.max_degree = 2;
  ExpectProblem(R"({"coefficients": [1, 1, 1, 1]})", 422, "/coefficients", config);
  ServiceConfig small;
  small.decode.json.max_bytes = 64;
  ExpectProblem(std::string(100, ' '), 413, "", small);
}

// A stable multilinear family in 12 parameters (s³ + 3S s² + 3S s + S, S = 1 + Σq + q1·q2 ≥ 1:
// a2·a1 = 9S² > S by hand) has no witness, so the worst-case search runs to its end: thousands of evaluations.
// With a 1 ms deadline it answers 504, not "no counterexample found".
TEST(HandleFamilyTest, WorstCaseSearchKeepsTheDeadline) {
  std::string sum = "1";
  Json params = Json::object();
  for (int j = 1; j <= 12; ++j) {
    sum += "+q" + std::to_string(j);
    params["q" + std::to_string(j)] = {0, 1};
  }
  sum += "+q1*q2";
  const std::string body =
      Json{{"coefficients", {"1", "3*(" + sum + ")", "3*(" + sum + ")", sum}}, {"parameters", params}}.dump();
  Json full = Ok(body);
  EXPECT_EQ(full["robustly_stable"], nullptr) << full.dump();
  ServiceConfig quick;
  quick.time_limit = std::chrono::milliseconds(1);
  ExpectProblem(body, 504, "", quick);
}

// The family of the issue (/tmp/fam3.json there): degree 30, the coefficient of s^k
// C(30,k)·(g+1)^(30−k) + g²·(k mod 3), q_k ∈ [−1/10, 1/10] added to the 12 lowest coefficients,
// g free over [−5, ∞). Its Hurwitz determinants in g are thousands of 29×29 minors of
// thousand-digit numbers, then a root isolation of degree 450: seconds each, and nothing but the
// deadline stops them.
std::string IssueFamily() {
  Json coefficients = Json::array();
  Json params = Json::object();
  for (int k = 30; k >= 0; --k) {
    Integer c;
    mpz_bin_uiui(c.get_mpz_t(), 30, static_cast<unsigned long>(k));
    std::string text = c.get_str() + "*(g+1)^" + std::to_string(30 - k) + " + g^2*" + std::to_string(k % 3);
    if (k < 12) {
      text += " + q" + std::to_string(k);
      params["q" + std::to_string(k)] = {"-1/10", "1/10"};
    }
    coefficients.push_back(text);
  }
  return Json{{"coefficients", coefficients}, {"parameters", params}, {"free", {{"name", "g"}, {"range", {-5, nullptr}}}}}
      .dump();
}

// It answered 504 only after 5.9 s with a 2 s deadline (25 s for a similar body in the issue):
// now within the slack of a 300 ms one.
TEST(HandleFamilyTest, DeadlineHoldsOnTheIssuesFamily) {
  const std::string body = IssueFamily();
  const auto start = std::chrono::steady_clock::now();
  const HttpReply reply = HandleFamily(body, ServiceConfig{}, Deadline::In(std::chrono::milliseconds(300)));
  const double ms = testing::MillisecondsSince(start);
  EXPECT_EQ(reply.status, 504) << reply.body.substr(0, 300);
  EXPECT_EQ(reply.content_type, kProblemContentType);
  EXPECT_GE(ms, 300.0);
  EXPECT_LT(ms, 300.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

// A client that goes away (the transport raises the flag) stops the same analysis within the
// slack too, and the problem says why.
TEST(HandleFamilyTest, CancellationStopsTheIssuesFamily) {
  const std::string body = IssueFamily();
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  const Deadline deadline = Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled);
  std::thread client([cancelled] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancelled->store(true);
  });
  const auto start = std::chrono::steady_clock::now();
  const HttpReply reply = HandleFamily(body, ServiceConfig{}, deadline);
  const double ms = testing::MillisecondsSince(start);
  client.join();
  EXPECT_EQ(reply.status, 504);
  EXPECT_NE(reply.body.find("client went away"), std::string::npos) << reply.body.substr(0, 300);
  EXPECT_LT(ms, 200.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

}  // namespace
}  // namespace dob
