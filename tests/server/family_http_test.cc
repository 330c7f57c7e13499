// POST /v1/family through a real socket on 127.0.0.1: the route is registered, answers as the
// handler does, and a bad body is a problem reply that leaves the server serving.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>

#include "serving_server.h"

namespace dob {
namespace {

using Json = nlohmann::json;

TEST(FamilyHttpTest, RouteAnswersAndReportsProblems) {
  testing::ServingServer server;
  ASSERT_NE(server.port(), 0);
  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(30);

  // s³ + g s² + s + 1: Routh gives g > 1.
  auto res = client.Post("/v1/family", R"({"coefficients": [1, "g", 1, 1], "free": {"name": "g"}})",
                         "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200) << res->body;
  Json j = Json::parse(res->body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << res->body;
  ASSERT_EQ(j["stable_set"].size(), 1u);
  EXPECT_EQ(j["stable_set"][0]["from"], 1.0);
  EXPECT_TRUE(j["stable_set"][0]["to"].is_null());

  auto bad = client.Post("/v1/family", R"({"coefficients": [1, "q"]})", "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(bad->get_header_value("Content-Type"), "application/problem+json");
  EXPECT_EQ(Json::parse(bad->body, nullptr, false).value("pointer", ""), "/coefficients/1");

  auto again = client.Post("/v1/family?pretty", R"({"coefficients": [1, 2, 1]})", "application/json");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200);
  EXPECT_EQ(Json::parse(again->body, nullptr, false)["robustly_stable"], true);  // (s + 1)²

  // method "numeric" on Barmish's multilinear family, ε = 1/10: the centre fails Routh
  // (a2·a1 − a3·a0 = −1/10 by hand), so a verified witness comes back.
  auto numeric = client.Post("/v1/family",
                             R"({"coefficients": [1, "1 + q1 + q2", "1 + q1 + q2", "1/2 + 1/10 + 3*q1 + 3*q2 + 2*q1*q2"],
                                 "parameters": {"q1": [0, 1], "q2": [0, 1]}, "method": "numeric"})",
                             "application/json");
  ASSERT_TRUE(numeric);
  EXPECT_EQ(numeric->status, 200) << numeric->body;
  Json n = Json::parse(numeric->body, nullptr, false);
  EXPECT_EQ(n["robustly_stable"], false);
  EXPECT_EQ(n["method"], "numeric");
  EXPECT_TRUE(n["witness"].is_object());
  EXPECT_EQ(n["search"]["numeric"], true);
}

}  // namespace
}  // namespace dob
