// Tests of server/http_routes.h without sockets: the route table, the checks at the door in
// their order, Host allow-lists (DNS rebinding), media types, problem kinds.
#include "server/http_routes.h"

#include <gtest/gtest.h>

#include <set>

#include "bad_requests.h"
#include "proto/response.h"

namespace dob {
namespace {

using testing::Json;

RequestHead Head(const std::string& method, const std::string& target, const std::string& content_type = "",
                 std::optional<std::uint64_t> length = std::nullopt) {
  RequestHead h;
  h.method = method;
  h.target = target;
  h.host = "127.0.0.1:8080";
  h.has_host = true;
  h.content_type = content_type;
  h.content_length = length;
  return h;
}

struct Door {
  ServiceConfig service;
  OperationsConfig operations;
  DoorConfig config;
  Door() {
    operations.cors_origins = {"https://app.example"};
    config.service = &service;
    config.operations = &operations;
    config.hosts = DefaultAllowedHosts("127.0.0.1");
  }
  DoorDecision Check(const RequestHead& h) const { return CheckRequestHead(h, config); }
};

Json ProblemOf(const HttpReply& reply) {
  EXPECT_EQ(reply.content_type, kProblemContentType);
  Json p = Json::parse(reply.body, nullptr, false);
  EXPECT_TRUE(p.is_object()) << reply.body;
  EXPECT_EQ(p["status"], reply.status);
  return p;
}

std::string HeaderOf(const HttpReply& reply, const std::string& name) {
  for (const auto& [n, v] : reply.headers) {
    if (n == name) return v;
  }
  return "";
}

TEST(RouteTable, PathsAreUniqueAndFound) {
  std::set<std::string_view> paths;
  for (const Route& r : kRouteTable) {
    EXPECT_TRUE(paths.insert(r.path).second) << r.path;
    EXPECT_EQ(FindRoute(r.path), &r);
    EXPECT_TRUE(r.method == "GET" || r.method == "POST") << r.path;
  }
  EXPECT_EQ(FindRoute("/v1/g-lower/"), nullptr);
  EXPECT_EQ(FindRoute("/V1/G-LOWER"), nullptr);
  EXPECT_EQ(FindRoute(""), nullptr);
}

TEST(RequestHead, PathQueryAndFlags) {
  RequestHead h = Head("POST", "/v1/g-lower?a=1&pretty");
  EXPECT_EQ(h.path(), "/v1/g-lower");
  EXPECT_EQ(h.query(), "a=1&pretty");
  EXPECT_TRUE(h.HasQueryFlag("pretty"));
  EXPECT_TRUE(h.HasQueryFlag("a"));
  EXPECT_FALSE(h.HasQueryFlag("pre"));
  EXPECT_TRUE(Head("GET", "/v1/sweep?pretty=1").HasQueryFlag("pretty"));
  EXPECT_EQ(Head("GET", "/healthz").query(), "");
}

// A good request passes with its route and limit; probes need no media type.
TEST(CheckRequestHead, AdmitsGoodRequests) {
  Door door;
  DoorDecision d = door.Check(Head("POST", "/v1/g-lower", "application/json", 250));
  ASSERT_FALSE(d.refusal);
  ASSERT_NE(d.route, nullptr);
  EXPECT_EQ(d.route->id, RouteId::kGLower);
  EXPECT_EQ(d.body_limit, door.service.decode.json.max_bytes);
  EXPECT_FALSE(d.expect_continue);
  d = door.Check(Head("POST", "/v1/batch", "application/x-ndjson", 100));
  ASSERT_FALSE(d.refusal);
  EXPECT_EQ(d.body_limit, door.service.batch.max_bytes);
  d = door.Check(Head("GET", "/healthz"));
  ASSERT_FALSE(d.refusal);
  EXPECT_EQ(d.route->kind, RouteKind::kProbe);
  d = door.Check(Head("HEAD", "/"));
  ASSERT_FALSE(d.refusal);
  EXPECT_TRUE(d.head_only);
  RequestHead expect = Head("POST", "/v1/family", "application/json", 10);
  expect.expect = "100-Continue";
  d = door.Check(expect);
  ASSERT_FALSE(d.refusal);
  EXPECT_TRUE(d.expect_continue);
}

// JSON routes take application/json or any +json type, with parameters; not text/plain, form
// encodings or none (a CORS "simple" request could start analyses otherwise).
TEST(CheckRequestHead, JsonRoutesNeedAJsonMediaType) {
  Door door;
  for (const char* ok : {"application/json", "application/json; charset=utf-8", "Application/JSON",
                         "application/vnd.dob+json", "application/problem+json ; charset=UTF-8"}) {
    for (const char* path : {"/v1/g-lower", "/v1/family", "/v1/sweep"}) {
      EXPECT_FALSE(door.Check(Head("POST", path, ok, 10)).refusal) << ok << " " << path;
    }
  }
  for (const char* bad : {"", "text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x",
                          "application/jsonx", "+json", "application/x-ndjson", "json"}) {
    DoorDecision d = door.Check(Head("POST", "/v1/g-lower", bad, 10));
    ASSERT_TRUE(d.refusal) << bad;
    EXPECT_EQ(d.refusal->status, 415) << bad;
    EXPECT_EQ(ProblemOf(*d.refusal)["type"], "urn:dob-robust:problem:unsupported-media-type");
    EXPECT_TRUE(d.close) << "the body was not read";
  }
  DoorDecision batch = door.Check(Head("POST", "/v1/batch", "application/json", 10));
  ASSERT_TRUE(batch.refusal);
  EXPECT_EQ(batch.refusal->status, 415);
}

TEST(CheckRequestHead, UnknownPathIs404ListingEveryRoute) {
  Door door;
  DoorDecision d = door.Check(Head("GET", "/nowhere"));
  ASSERT_TRUE(d.refusal);
  EXPECT_EQ(d.refusal->status, 404);
  Json p = ProblemOf(*d.refusal);
  EXPECT_EQ(p["type"], "urn:dob-robust:problem:not-found");
  EXPECT_EQ(p["title"], "Not found");
  const std::string detail = p["detail"];
  for (const Route& r : kRouteTable) {
    EXPECT_NE(detail.find(std::string(r.method) + " " + std::string(r.path)), std::string::npos) << r.path;
  }
  EXPECT_FALSE(d.close) << "no body: the connection stays";
  EXPECT_TRUE(door.Check(Head("GET", "/nowhere", "", 5)).close) << "an unread body closes it";
}

TEST(CheckRequestHead, WrongMethodIs405WithAllow) {
  Door door;
  const struct {
    const char* method;
    const char* path;
    const char* allow;
  } cases[] = {{"POST", "/healthz", "GET, HEAD, OPTIONS"},
               {"PUT", "/v1/g-lower", "POST, OPTIONS"},
               {"GET", "/v1/batch", "POST, OPTIONS"},
               {"DELETE", "/", "GET, HEAD, OPTIONS"},
               {"HEAD", "/v1/sweep", "POST, OPTIONS"},
               {"BREW", "/metrics", "GET, HEAD, OPTIONS"}};
  for (const auto& c : cases) {
    DoorDecision d = door.Check(Head(c.method, c.path, "application/json"));
    ASSERT_TRUE(d.refusal) << c.method << " " << c.path;
    EXPECT_EQ(d.refusal->status, 405);
    EXPECT_EQ(ProblemOf(*d.refusal)["type"], "urn:dob-robust:problem:method-not-allowed");
    EXPECT_EQ(HeaderOf(*d.refusal, "Allow"), c.allow) << c.method << " " << c.path;
  }
}

// OPTIONS is answered at the door: 204 with Allow; the preflight headers only for an allowed origin.
TEST(CheckRequestHead, OptionsIsThePreflight) {
  Door door;
  RequestHead h = Head("OPTIONS", "/v1/g-lower");
  h.origin = "https://app.example";
  h.access_control_request_method = "POST";
  DoorDecision d = door.Check(h);
  ASSERT_TRUE(d.refusal);
  EXPECT_EQ(d.refusal->status, 204);
  EXPECT_FALSE(d.close);
  EXPECT_EQ(HeaderOf(*d.refusal, "Allow"), "POST, OPTIONS");
  EXPECT_EQ(HeaderOf(*d.refusal, "Access-Control-Max-Age"), "600");
  h.origin = "https://evil.example";
  d = door.Check(h);
  EXPECT_EQ(HeaderOf(*d.refusal, "Access-Control-Allow-Methods"), "");
  EXPECT_EQ(door.Check(Head("OPTIONS", "/nowhere")).refusal->status, 404);
}

TEST(CheckRequestHead, FramingAndExpectations) {
  Door door;
  RequestHead chunked = Head("POST", "/v1/g-lower", "application/json");
  chunked.transfer_encoding = "chunked";
  DoorDecision d = door.Check(chunked);
  ASSERT_TRUE(d.refusal);
  EXPECT_EQ(d.refusal->status, 411);
  EXPECT_EQ(ProblemOf(*d.refusal)["type"], "urn:dob-robust:problem:length-required");
  EXPECT_TRUE(d.close);
  RequestHead expect = Head("POST", "/v1/g-lower", "application/json", 10);
  expect.expect = "202-accepted";
  d = door.Check(expect);
  ASSERT_TRUE(d.refusal);
  EXPECT_EQ(d.refusal->status, 417);
  EXPECT_EQ(ProblemOf(*d.refusal)["type"], "urn:dob-robust:problem:expectation-failed");
  RequestHead old = Head("GET", "/healthz");
  old.version = 20;
  EXPECT_EQ(door.Check(old).refusal->status, 505);
  RequestHead no_host = Head("GET", "/healthz");
  no_host.has_host = false;
  no_host.host.clear();
  d = door.Check(no_host);
  ASSERT_TRUE(d.refusal);
  EXPECT_EQ(d.refusal->status, 400);
  no_host.version = 10;  // HTTP/1.0 needs no Host
  EXPECT_FALSE(door.Check(no_host).refusal);
}

// The declared length against the route's limit, before any body byte is read.
TEST(CheckRequestHead, DeclaredBodyAboveTheRouteLimitIs413) {
  Door door;
  door.service.decode.json.max_bytes = 1000;
  door.service.batch.max_bytes = 5000;
  EXPECT_FALSE(door.Check(Head("POST", "/v1/g-lower", "application/json", 1000)).refusal);
  DoorDecision d = door.Check(Head("POST", "/v1/g-lower", "application/json", 1001));
  ASSERT_TRUE(d.refusal);
  EXPECT_EQ(d.refusal->status, 413);
  Json p = ProblemOf(*d.refusal);
  EXPECT_EQ(p["type"], "urn:dob-robust:problem:payload-too-large");
  EXPECT_NE(p["detail"].get<std::string>().find("--max-body-bytes"), std::string::npos);
  EXPECT_TRUE(d.close);
  EXPECT_FALSE(door.Check(Head("POST", "/v1/batch", "application/x-ndjson", 5000)).refusal);
  d = door.Check(Head("POST", "/v1/batch", "application/x-ndjson", 5001));
  ASSERT_TRUE(d.refusal);
  EXPECT_NE(ProblemOf(*d.refusal)["detail"].get<std::string>().find("--max-batch-bytes"), std::string::npos);
  d = door.Check(Head("POST", "/v1/sweep", "application/json", 1ull << 62));
  ASSERT_TRUE(d.refusal);
  EXPECT_EQ(d.refusal->status, 413);
}

// DNS rebinding: a page of evil.example whose name resolves to 127.0.0.1 sends Host: evil.example.
TEST(AllowedHosts, DefaultsAndParsing) {
  const AllowedHosts local = DefaultAllowedHosts("127.0.0.1");
  EXPECT_FALSE(local.any);
  for (const char* ok : {"127.0.0.1", "127.0.0.1:8080", "localhost", "LOCALHOST:80", "localhost.", " localhost "}) {
    EXPECT_TRUE(HostAllowed(local, ok)) << ok;
  }
  for (const char* bad : {"evil.example", "evil.example:8080", "127.0.0.2", "localhost.evil.example", "", ":8080",
                          "[::1]", "127.0.0.1.evil.example", "localhost:80x", "localhost@evil.example"}) {
    EXPECT_FALSE(HostAllowed(local, bad)) << bad;
  }
  const AllowedHosts v6 = DefaultAllowedHosts("::1");
  EXPECT_TRUE(HostAllowed(v6, "[::1]:8080"));
  EXPECT_TRUE(HostAllowed(v6, "localhost"));
  EXPECT_FALSE(HostAllowed(v6, "[::2]:8080"));
  for (const char* wildcard : {"0.0.0.0", "::", "[::]", ""}) {
    const AllowedHosts any = DefaultAllowedHosts(wildcard);
    EXPECT_TRUE(any.any) << wildcard;
    EXPECT_TRUE(HostAllowed(any, "whatever.example:1"));
  }
  StatusOr<AllowedHosts> named = ParseAllowedHosts("dob.example.org, Localhost:8080,[::1]");
  ASSERT_TRUE(named.ok()) << named.status().message();
  EXPECT_EQ(named->names, (std::vector<std::string>{"dob.example.org", "localhost", "::1"}));
  EXPECT_TRUE(HostAllowed(*named, "DOB.example.org:443"));
  EXPECT_FALSE(HostAllowed(*named, "127.0.0.1"));
  StatusOr<AllowedHosts> star = ParseAllowedHosts("*");
  ASSERT_TRUE(star.ok());
  EXPECT_TRUE(star->any);
  for (const char* bad : {"", "a,,b", "a b", "http://a", "a/b"}) {
    StatusOr<AllowedHosts> p = ParseAllowedHosts(bad);
    EXPECT_FALSE(p.ok()) << bad;
    if (!p.ok()) {
      EXPECT_NE(p.status().message().find("--allowed-hosts"), std::string::npos);
    }
  }
}

TEST(CheckRequestHead, HostNotAllowedIs421) {
  Door door;
  RequestHead h = Head("POST", "/v1/g-lower", "application/json", 10);
  h.host = "evil.example";
  DoorDecision d = door.Check(h);
  ASSERT_TRUE(d.refusal);
  EXPECT_EQ(d.refusal->status, 421);
  Json p = ProblemOf(*d.refusal);
  EXPECT_EQ(p["type"], "urn:dob-robust:problem:misdirected-request");
  EXPECT_NE(p["detail"].get<std::string>().find("--allowed-hosts"), std::string::npos);
  door.config.hosts = DefaultAllowedHosts("0.0.0.0");
  EXPECT_FALSE(door.Check(h).refusal);
}

// The Host check comes before the route, the route before the method, the method before the
// media type, the media type before the size: each request is refused for its first fault.
TEST(CheckRequestHead, ChecksRunInOrder) {
  Door door;
  door.service.decode.json.max_bytes = 100;
  RequestHead h = Head("PUT", "/nowhere", "text/plain", 1000);
  h.host = "evil.example";
  EXPECT_EQ(door.Check(h).refusal->status, 421);
  h.host = "localhost";
  EXPECT_EQ(door.Check(h).refusal->status, 404);
  h.target = "/v1/g-lower";
  EXPECT_EQ(door.Check(h).refusal->status, 405);
  h.method = "POST";
  EXPECT_EQ(door.Check(h).refusal->status, 415);
  h.content_type = "application/json";
  EXPECT_EQ(door.Check(h).refusal->status, 413);
  h.content_length = 100;
  EXPECT_FALSE(door.Check(h).refusal);
}

TEST(TransportProblem, EveryKindHasItsStatusAndType) {
  const std::pair<ProblemKind, const char*> kinds[] = {
      {ProblemKind::kBadRequest, "bad-request"},
      {ProblemKind::kNotFound, "not-found"},
      {ProblemKind::kMethodNotAllowed, "method-not-allowed"},
      {ProblemKind::kRequestTimeout, "request-timeout"},
      {ProblemKind::kLengthRequired, "length-required"},
      {ProblemKind::kPayloadTooLarge, "payload-too-large"},
      {ProblemKind::kUnsupportedMediaType, "unsupported-media-type"},
      {ProblemKind::kExpectationFailed, "expectation-failed"},
      {ProblemKind::kMisdirected, "misdirected-request"},
      {ProblemKind::kHeaderTooLarge, "header-fields-too-large"},
      {ProblemKind::kUnavailable, "unavailable"},
      {ProblemKind::kVersionNotSupported, "http-version-not-supported"}};
  std::set<int> statuses;
  for (const auto& [kind, slug] : kinds) {
    const HttpReply r = TransportProblem(kind, "why");
    EXPECT_EQ(r.status, HttpStatusOf(kind));
    EXPECT_TRUE(statuses.insert(r.status).second) << r.status;
    Json p = ProblemOf(r);
    EXPECT_EQ(p["type"], std::string("urn:dob-robust:problem:") + slug) << r.status;
    EXPECT_EQ(p["detail"], "why");
  }
}

}  // namespace
}  // namespace dob
