// POST /v1/window through a real socket on 127.0.0.1: the route is registered and answers as the
// handler does, a bad body is a problem reply with its pointer, and the server keeps serving.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>

#include "serving_server.h"
#include "tests/test_files.h"

namespace dob {
namespace {

using Json = nlohmann::json;

TEST(WindowHttpTest, RouteAnswersAndReportsProblems) {
  testing::ServingServer server;
  ASSERT_NE(server.port(), 0);
  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(30);
  auto res = client.Post("/v1/window", testing::ReadExample("window-paper.json"), "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200) << res->body;
  const Json j = Json::parse(res->body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << res->body;
  EXPECT_NEAR(j["recommended"]["to"].get<double>(), 512.5515595243816, 1e-9);

  auto bad = client.Post("/v1/window",
                         R"({"plant": {"numerator": [1], "denominator": [1, 1]}, "nominal": {"numerator": [1],
                             "denominator": [1, 1]}, "controller": {"pid": {"kp": 1}}, "sensitivity_peak": {"limit": -1}})",
                         "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(bad->get_header_value("Content-Type"), "application/problem+json");
  EXPECT_EQ(Json::parse(bad->body, nullptr, false).value("pointer", ""), "/sensitivity_peak/limit");

  auto again = client.Post("/v1/window?pretty", testing::ReadExample("window-paper.json"), "application/json");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200);
}

}  // namespace
}  // namespace dob
