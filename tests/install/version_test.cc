// The version comes from one place, CMake's project(dob_robust VERSION ...): DobVersion() must
// be it, and the OpenAPI document the server sends (proto/schema/openapi.json, embedded at build
// time) must say the same in info.version. A release that bumps one and not the other fails here.
#include "server/version.h"

#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/static_handler.h"

namespace {

TEST(Version, IsTheCMakeProjectVersion) {
  EXPECT_EQ(dob::DobVersion(), DOB_PROJECT_VERSION);
  EXPECT_TRUE(std::regex_match(std::string(dob::DobVersion()), std::regex(R"([0-9]+\.[0-9]+\.[0-9]+)")))
      << dob::DobVersion();
}

TEST(Version, ServedOpenApiDocumentHasTheSameVersion) {
  const dob::StaticReply reply = dob::HandleOpenApi();
  ASSERT_EQ(reply.status, 200);
  const nlohmann::json document = nlohmann::json::parse(reply.body);
  ASSERT_TRUE(document.contains("info") && document["info"].contains("version")) << "info.version is missing";
  EXPECT_EQ(document["info"]["version"].get<std::string>(), std::string(dob::DobVersion()))
      << "proto/schema/openapi.json's info.version differs from project(VERSION) in CMakeLists.txt";
}

}  // namespace
