// server/problem.h: the one Status → HTTP table and the kind of each problem; the document's
// shape is proto's (tests/proto/response_test.cc).
#include "server/problem.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace dob {
namespace {

using json = nlohmann::json;

TEST(ProblemTest, Rfc9457Fields) {
  json p = json::parse(EncodeProblem(InvalidArgument("interval minimum 8 exceeds its maximum 1/5", "/plant/denominator/0")));
  EXPECT_TRUE(p["type"].is_string());
  EXPECT_FALSE(p["type"].get<std::string>().empty());
  EXPECT_TRUE(p["title"].is_string());
  EXPECT_FALSE(p["title"].get<std::string>().empty());
  EXPECT_EQ(p["status"], 400);
  EXPECT_EQ(p["detail"], "interval minimum 8 exceeds its maximum 1/5");
  EXPECT_EQ(p["pointer"], "/plant/denominator/0");
}

// Without a known field there is no pointer member; an explicit HTTP status is used as given.
TEST(ProblemTest, NoPointerAndExplicitStatus) {
  json p = json::parse(EncodeProblem(LimitExceeded("the body exceeds the limit"), 413));
  EXPECT_FALSE(p.contains("pointer"));
  EXPECT_EQ(p["status"], 413);
  EXPECT_EQ(p["detail"], "the body exceeds the limit");
}

// Different codes give different problem types and titles.
TEST(ProblemTest, TypesDistinguishCodes) {
  json a = json::parse(EncodeProblem(InvalidArgument("a")));
  json b = json::parse(EncodeProblem(LimitExceeded("b")));
  json c = json::parse(EncodeProblem(Unsupported("c")));
  EXPECT_NE(a["type"], b["type"]);
  EXPECT_NE(b["type"], c["type"]);
  EXPECT_NE(a["title"], c["title"]);
  EXPECT_EQ(b["status"], 422);
  EXPECT_EQ(c["status"], 422);
}

// Invalid UTF-8 echoed from a request still yields a parseable problem.
TEST(ProblemTest, InvalidUtf8Survives) {
  std::string text = EncodeProblem(InvalidArgument("unknown field \"\xff\xfe\"", "/\xc3"));
  EXPECT_TRUE(json::accept(text)) << text;
}

// The one status → HTTP table.
TEST(ProblemTest, HttpStatusForTable) {
  EXPECT_EQ(HttpStatusFor(Status::Ok()), 200);
  EXPECT_EQ(HttpStatusFor(InvalidArgument("x")), 400);
  EXPECT_EQ(HttpStatusFor(LimitExceeded("x")), 422);
  EXPECT_EQ(HttpStatusFor(Unsupported("x")), 422);
  EXPECT_EQ(HttpStatusFor(Status(StatusCode::kDeadlineExceeded, "x")), 504);
  EXPECT_EQ(HttpStatusFor(InternalError("x")), 500);
}

// The transport's own refusals name their kind; an explicit type wins.
TEST(ProblemTest, TransportKinds) {
  EXPECT_EQ(ProblemTypeFor(InvalidArgument("x"), 404).slug, "not-found");
  EXPECT_EQ(ProblemTypeFor(InvalidArgument("x"), 431).title, "Request header fields too large");
  EXPECT_EQ(ProblemTypeFor(InvalidArgument("x"), 400).slug, "invalid-argument");  // a 400 keeps the Status's
  EXPECT_EQ(ProblemTypeFor(InvalidArgument("x"), 400, "bad-request").slug, "bad-request");
  EXPECT_EQ(ProblemTypeFor(Status(StatusCode::kDeadlineExceeded, "x"), 504).title, "Deadline exceeded");
}

}  // namespace
}  // namespace dob
