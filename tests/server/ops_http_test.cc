// Tests of POST /v1/batch, POST /v1/sweep and the operations routes and hooks through real
// sockets on 127.0.0.1: streaming in order, the client going away, readiness during shutdown,
// an in-flight request finishing across Stop(), overload answered 503, metrics, CORS, request
// ids, chunked uploads refused. No timed assertion: where a test must wait for the server to
// reach a state it polls the server's own gauges, with a bound only to fail instead of hanging.
#include "server/http_server.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bad_requests.h"
#include "raw_connection.h"
#include "serving_server.h"

namespace dob {
namespace {

using testing::Json;
using testing::kPaperOuterGLower;
using testing::RawConnection;
using testing::RequestHead;
using testing::WaitFor;

// A server of its own on a free loopback port (serving_server.h), with cpp-httplib clients.
class TestServer : public testing::ServingServer {
 public:
  using ServingServer::ServingServer;
  std::unique_ptr<httplib::Client> Client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port());
    c->set_connection_timeout(5);
    c->set_read_timeout(60);
    c->set_write_timeout(60);
    return c;
  }
};

std::string PaperLine() { return Json::parse(testing::kPaperRequest).dump(); }

// The payload of a chunked body (RFC 9112 §7.1): the chunks' data joined, sizes and CRLFs gone.
std::string Dechunk(const std::string& body) {
  std::string out;
  std::size_t at = 0;
  while (at < body.size()) {
    const std::size_t eol = body.find("\r\n", at);
    if (eol == std::string::npos) break;
    const std::size_t size = std::stoul(body.substr(at, eol - at), nullptr, 16);
    if (size == 0) break;
    out.append(body, eol + 2, size);
    at = eol + 2 + size + 2;
  }
  return out;
}

std::vector<Json> NdjsonLines(const std::string& body) {
  std::vector<Json> out;
  std::istringstream in(body);
  std::string line;
  while (std::getline(in, line)) out.push_back(Json::parse(line, nullptr, false));
  return out;
}

void ExpectProblem(const httplib::Result& res, int status) {
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  EXPECT_EQ(res->status, status) << res->body.substr(0, 300);
  EXPECT_EQ(res->get_header_value("Content-Type").rfind("application/problem+json", 0), 0u);
  Json p = Json::parse(res->body, nullptr, false);
  ASSERT_TRUE(p.is_object()) << res->body;
  EXPECT_EQ(p["status"], status);
  EXPECT_TRUE(p["type"].is_string());
  EXPECT_TRUE(p["detail"].is_string());
}

double MetricValue(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  }
  return -1;
}

bool IsGoodAnswer(const std::string& http) {
  const std::size_t body = http.find("\r\n\r\n");
  if (http.rfind("HTTP/1.1 200", 0) != 0 || body == std::string::npos) return false;
  Json j = Json::parse(http.substr(body + 4), nullptr, false);
  return j.is_object() && j["g_lower"].is_number() &&
         std::fabs(j["g_lower"].get<double>() - kPaperOuterGLower) <= 1e-12 * kPaperOuterGLower;
}

// --- POST /v1/batch ---

// Lines come back in order, streamed (chunked), one per request line, with ids and line numbers.
TEST(BatchHttp, StreamsNdjsonInOrder) {
  TestServer ts(TestServer::Quiet());
  Json with_id = Json::parse(testing::kPaperRequest);
  with_id["id"] = "x1";
  const std::string body = with_id.dump() + "\n\nnot json\n" + PaperLine() + "\n";
  auto res = ts.Client()->Post("/v1/batch", body, "application/x-ndjson");
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  ASSERT_EQ(res->status, 200) << res->body.substr(0, 300);
  EXPECT_EQ(res->get_header_value("Content-Type").rfind("application/x-ndjson", 0), 0u);
  EXPECT_EQ(res->get_header_value("Transfer-Encoding"), "chunked");
  EXPECT_FALSE(res->get_header_value("X-Request-Id").empty());
  std::vector<Json> lines = NdjsonLines(res->body);
  ASSERT_EQ(lines.size(), 3u) << res->body.substr(0, 300);
  EXPECT_EQ(lines[0]["id"], "x1");
  EXPECT_EQ(lines[0]["line"], 1);
  EXPECT_NEAR(lines[0]["result"]["g_lower"].get<double>(), kPaperOuterGLower, 1e-12 * kPaperOuterGLower);
  EXPECT_EQ(lines[1]["line"], 3);
  EXPECT_EQ(lines[1]["error"]["status"], 400);
  EXPECT_EQ(lines[2]["line"], 4);
  EXPECT_TRUE(lines[2]["id"].is_null());
  EXPECT_TRUE(lines[2]["result"].is_object());
}

// Refusals of a whole batch are problems, and the connection keeps serving.
TEST(BatchHttp, Refusals) {
  HttpServerOptions options = TestServer::Quiet();
  options.service.batch.max_bytes = 4096;
  options.service.batch.max_lines = 3;
  TestServer ts(options);
  auto client = ts.Client();
  ExpectProblem(client->Post("/v1/batch", PaperLine(), "application/json"), 415);
  std::string big;
  while (big.size() <= 4096) big += PaperLine() + "\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n";
  ExpectProblem(client->Post("/v1/batch", big, "application/x-ndjson"), 413);
  std::string four;
  for (int i = 0; i < 4; ++i) four += PaperLine() + "\n";
  auto lines = client->Post("/v1/batch", four, "application/x-ndjson");
  ExpectProblem(lines, 422);
  auto ok = client->Post("/v1/batch", PaperLine(), "application/x-ndjson");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  EXPECT_EQ(NdjsonLines(ok->body).size(), 1u);
  auto get = client->Get("/v1/batch");
  ExpectProblem(get, 405);
  EXPECT_EQ(get->get_header_value("Allow"), "POST, OPTIONS");
}

// The client reads one line and leaves: the server stops scheduling lines (skipped > 0 in its
// metrics) instead of analysing the whole batch.
TEST(BatchHttp, StopsWhenTheClientGoesAway) {
  TestServer ts(TestServer::Quiet());
  std::string body;
  constexpr int kLines = 1000;
  for (int i = 0; i < kLines; ++i) body += PaperLine() + "\n";
  {
    RawConnection raw(ts.port());
    ASSERT_TRUE(raw.connected());
    ASSERT_TRUE(raw.Send(RequestHead("POST", "/v1/batch", body.size(), "application/x-ndjson") + body));
    std::string got = raw.ReadUntil([](const std::string& r) {
      const std::size_t first = r.find("\"line\":1,");
      return first != std::string::npos && r.find("}\n", first) != std::string::npos;
    });
    ASSERT_NE(got.find("\"line\":1,"), std::string::npos) << got.substr(0, 300);
  }  // closed with the rest unread
  auto client = ts.Client();
  std::string metrics;
  ASSERT_TRUE(WaitFor([&] {
    auto res = client->Get("/metrics");
    metrics = res ? res->body : "";
    return MetricValue(metrics, "dob_requests_total{route=\"/v1/batch\",status=\"200\"}") >= 1;
  })) << metrics;
  EXPECT_GT(MetricValue(metrics, "dob_batch_lines_total{outcome=\"skipped\"}"), 0) << metrics;
  EXPECT_LT(MetricValue(metrics, "dob_batch_lines_total{outcome=\"result\"}"), kLines) << metrics;
}

// --- POST /v1/sweep ---

TEST(SweepHttp, PointsAndErrors) {
  TestServer ts(TestServer::Quiet());
  auto client = ts.Client();
  Json sweep{{"base", Json::parse(testing::kPaperRequest)}, {"vary", {{"path", "/controller/pid/kp"}, {"values", {10, 11}}}}};
  auto res = client->Post("/v1/sweep", sweep.dump(), "application/json");
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  ASSERT_EQ(res->status, 200) << res->body.substr(0, 300);
  Json j = Json::parse(res->body, nullptr, false);
  ASSERT_EQ(j["points"].size(), 2u);
  EXPECT_NEAR(j["points"][0]["g_lower"].get<double>(), kPaperOuterGLower, 1e-12 * kPaperOuterGLower);
  sweep["vary"]["path"] = "/nominal";
  auto bad = client->Post("/v1/sweep", sweep.dump(), "application/json");
  ExpectProblem(bad, 400);
  EXPECT_EQ(Json::parse(bad->body, nullptr, false)["pointer"], "/vary/path");
  auto pretty = client->Post("/v1/sweep?pretty", Json{{"base", Json::parse(testing::kPaperRequest)},
                                                      {"vary", {{"path", "/controller/pid/kp"}, {"values", {10}}}}}
                                                     .dump(),
                             "application/json");
  ASSERT_TRUE(pretty);
  EXPECT_NE(pretty->body.find("\n  \""), std::string::npos);
}

// --- readiness and shutdown ---

// /readyz is 200 while serving; after BeginShutdown it is a 503 problem while every other route
// still answers.
TEST(ReadyHttp, FlipsWhenShutdownBegins) {
  TestServer ts(TestServer::Quiet());
  auto client = ts.Client();
  auto ready = client->Get("/readyz");
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->status, 200);
  EXPECT_EQ(Json::parse(ready->body, nullptr, false)["status"], "ready");
  ts.server().BeginShutdown();
  auto down = client->Get("/readyz");
  ExpectProblem(down, 503);
  EXPECT_EQ(Json::parse(down->body, nullptr, false)["type"], "urn:dob-robust:problem:unavailable");
  auto health = client->Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  auto answer = client->Post("/v1/g-lower", testing::kPaperRequest, "application/json");
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->status, 200);
  EXPECT_FALSE(ts.server().Stats().ready);
}

// A request whose body is still arriving when Stop() is called is answered in full; new
// connections are refused; Serve() returns after it.
TEST(ShutdownHttp, InFlightRequestFinishesAcrossStop) {
  TestServer ts(TestServer::Quiet(2));
  const std::string body = testing::kPaperRequest;
  RawConnection raw(ts.port());
  ASSERT_TRUE(raw.connected());
  ASSERT_TRUE(raw.Send(RequestHead("POST", "/v1/g-lower", body.size()) + body.substr(0, 40)));
  ASSERT_TRUE(WaitFor([&] { return ts.server().Stats().inflight_requests == 1; }));
  ts.server().Stop();
  EXPECT_FALSE(ts.server().Stats().ready);
  auto refused = ts.Client()->Get("/healthz");
  EXPECT_FALSE(refused) << "the listener is closed";
  ASSERT_TRUE(raw.Send(body.substr(40)));
  const std::string answer = raw.ReadToEnd();
  EXPECT_TRUE(IsGoodAnswer(answer)) << answer.substr(0, 400);
  ts.JoinAfterStop();
  EXPECT_TRUE(ts.served());
  EXPECT_EQ(ts.server().Stats().inflight_requests, 0);
}

// The same for a batch whose body is still arriving: it is answered in full, streamed as always.
TEST(ShutdownHttp, InFlightBatchFinishesAcrossStop) {
  TestServer ts(TestServer::Quiet(2));
  const std::string body = PaperLine() + "\nnot json\n" + PaperLine() + "\n";
  RawConnection raw(ts.port());
  ASSERT_TRUE(raw.connected());
  ASSERT_TRUE(raw.Send(RequestHead("POST", "/v1/batch", body.size(), "application/x-ndjson") + body.substr(0, 40)));
  ASSERT_TRUE(WaitFor([&] { return ts.server().Stats().inflight_requests == 1; }));
  ts.server().Stop();
  ASSERT_TRUE(raw.Send(body.substr(40)));
  const std::string answer = raw.ReadToEnd();
  ASSERT_EQ(answer.rfind("HTTP/1.1 200", 0), 0u) << answer.substr(0, 300);
  EXPECT_NE(answer.find("Transfer-Encoding: chunked"), std::string::npos);
  std::vector<Json> lines = NdjsonLines(Dechunk(answer.substr(answer.find("\r\n\r\n") + 4)));
  ASSERT_EQ(lines.size(), 3u) << answer.substr(0, 600);
  EXPECT_NEAR(lines[0]["result"]["g_lower"].get<double>(), kPaperOuterGLower, 1e-12 * kPaperOuterGLower);
  EXPECT_EQ(lines[1]["error"]["status"], 400);
  EXPECT_EQ(lines[2]["line"], 3);
  ts.JoinAfterStop();
  EXPECT_TRUE(ts.served());
}

// --- overload ---

// A /v1/family body whose exact analysis takes seconds: degree 30 in s, 12 interval parameters,
// a free parameter entering with degree 30 (its Hurwitz determinants are large polynomials in g).
std::string SlowFamilyBody() {
  Json coefficients = Json::array();
  for (int k = 30; k >= 0; --k) {
    // C(30, k)·(g+1)^(30−k) + g²·(k mod 3), plus q_k on the 12 lowest coefficients.
    double binomial = 1;
    for (int i = 1; i <= k; ++i) binomial = binomial * (30 - k + i) / i;
    std::string c = std::to_string(static_cast<long long>(binomial + 0.5)) + "*(g+1)^" + std::to_string(30 - k) +
                    " + g^2*" + std::to_string(k % 3);
    if (k < 12) c += " + q" + std::to_string(k);
    coefficients.push_back(c);
  }
  Json parameters = Json::object();
  for (int k = 0; k < 12; ++k) parameters["q" + std::to_string(k)] = {"-1/10", "1/10"};
  return Json{{"coefficients", coefficients}, {"parameters", parameters}, {"free", {{"name", "g"}, {"range", {-5, nullptr}}}}}
      .dump();
}

// --max-inflight counts analyses: one worker, one analysis admitted; while it runs, another
// analysis is answered 503 with Retry-After at once, while probes and scrapes are answered by
// the I/O thread; once it is done, analyses are served again.
TEST(OverloadHttp, BeyondMaxInflightIs503) {
  HttpServerOptions options = TestServer::Quiet(1);
  options.operations.max_inflight = 1;
  options.service.time_limit = std::chrono::milliseconds(1500);  // the slow family ends in a 504
  TestServer ts(options);
  const std::string slow = SlowFamilyBody();
  RawConnection busy(ts.port());
  ASSERT_TRUE(busy.connected());
  ASSERT_TRUE(busy.Send(RequestHead("POST", "/v1/family", slow.size()) + slow));
  ASSERT_TRUE(WaitFor([&] { return ts.server().Stats().analyses_running == 1; }));

  const std::string body = testing::kPaperRequest;
  auto refused = ts.Client()->Post("/v1/g-lower", body, "application/json");
  ExpectProblem(refused, 503);
  EXPECT_EQ(refused->get_header_value("Retry-After"), "1");
  EXPECT_EQ(Json::parse(refused->body, nullptr, false)["type"], "urn:dob-robust:problem:unavailable");
  EXPECT_NE(Json::parse(refused->body, nullptr, false)["detail"].get<std::string>().find("--max-inflight"),
            std::string::npos);
  EXPECT_FALSE(refused->get_header_value("X-Request-Id").empty());
  auto health = ts.Client()->Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  auto metrics = ts.Client()->Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_EQ(metrics->status, 200);
  EXPECT_GE(MetricValue(metrics->body, "dob_rejected_total{reason=\"analyses\"}"), 1);
  EXPECT_EQ(MetricValue(metrics->body, "dob_analyses{state=\"running\"}"), 1);
  EXPECT_EQ(MetricValue(metrics->body, "dob_connections{state=\"processing\"}"), 1);
  EXPECT_GE(MetricValue(metrics->body, "dob_requests_total{route=\"/v1/g-lower\",status=\"503\"}"), 1);

  const std::string answer = busy.ReadToEnd();
  EXPECT_EQ(answer.rfind("HTTP/1.1 504", 0), 0u) << answer.substr(0, 300);
  ASSERT_TRUE(WaitFor([&] { return ts.server().Stats().analyses_running == 0; }));
  auto again = ts.Client()->Post("/v1/g-lower", body, "application/json");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200);
}

// --- metrics, CORS, request ids, uploads ---

TEST(MetricsHttp, CountsByRouteAndStatus) {
  TestServer ts(TestServer::Quiet());
  auto client = ts.Client();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(client->Post("/v1/g-lower", testing::kPaperRequest, "application/json"));
  ASSERT_TRUE(client->Post("/v1/g-lower", "{", "application/json"));
  ASSERT_TRUE(client->Get("/no/such/route"));
  // A request is counted after its last byte is written, and a keep-alive connection is
  // renewed every 5 requests: a scrape on another worker may come first. Wait for the counts.
  std::string text;
  auto counted = [&] {
    auto res = client->Get("/metrics");
    if (!res || res->status != 200) return false;
    EXPECT_EQ(res->get_header_value("Content-Type"), "text/plain; version=0.0.4; charset=utf-8");
    text = res->body;
    return MetricValue(text, "dob_request_duration_seconds_count{route=\"/v1/g-lower\"}") == 4 &&
           MetricValue(text, "dob_requests_total{route=\"other\",status=\"404\"}") == 1 &&
           MetricValue(text, "dob_inflight_requests") == 1;
  };
  EXPECT_TRUE(WaitFor(counted)) << text;
  EXPECT_EQ(MetricValue(text, "dob_requests_total{route=\"/v1/g-lower\",status=\"200\"}"), 3) << text;
  EXPECT_EQ(MetricValue(text, "dob_requests_total{route=\"/v1/g-lower\",status=\"400\"}"), 1);
  EXPECT_EQ(MetricValue(text, "dob_requests_total{route=\"other\",status=\"404\"}"), 1);
  EXPECT_EQ(MetricValue(text, "dob_request_duration_seconds_count{route=\"/v1/g-lower\"}"), 4);
  EXPECT_EQ(MetricValue(text, "dob_request_duration_seconds_bucket{route=\"/v1/g-lower\",le=\"+Inf\"}"), 4);
  EXPECT_EQ(MetricValue(text, "dob_inflight_requests"), 1);  // this scrape
  EXPECT_EQ(MetricValue(text, "dob_ready"), 1);
}

TEST(CorsHttp, AllowedOriginsOnly) {
  HttpServerOptions options = TestServer::Quiet();
  options.operations.cors_origins = {"https://app.example"};
  TestServer ts(options);
  auto client = ts.Client();
  auto allowed = client->Post("/v1/g-lower", {{"Origin", "https://app.example"}}, testing::kPaperRequest, "application/json");
  ASSERT_TRUE(allowed);
  EXPECT_EQ(allowed->get_header_value("Access-Control-Allow-Origin"), "https://app.example");
  EXPECT_EQ(allowed->get_header_value("Vary"), "Origin");
  EXPECT_NE(allowed->get_header_value("Access-Control-Expose-Headers").find("X-Request-Id"), std::string::npos);
  auto other = client->Post("/v1/g-lower", {{"Origin", "https://evil.example"}}, testing::kPaperRequest, "application/json");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 200);
  EXPECT_FALSE(other->has_header("Access-Control-Allow-Origin"));
  auto error = client->Get("/nowhere", {{"Origin", "https://app.example"}});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->status, 404);
  EXPECT_EQ(error->get_header_value("Access-Control-Allow-Origin"), "https://app.example");

  auto preflight = client->Options("/v1/batch", {{"Origin", "https://app.example"},
                                                 {"Access-Control-Request-Method", "POST"},
                                                 {"Access-Control-Request-Headers", "content-type"}});
  ASSERT_TRUE(preflight);
  EXPECT_EQ(preflight->status, 204);
  EXPECT_EQ(preflight->get_header_value("Access-Control-Allow-Origin"), "https://app.example");
  EXPECT_NE(preflight->get_header_value("Access-Control-Allow-Methods").find("POST"), std::string::npos);
  EXPECT_NE(preflight->get_header_value("Access-Control-Allow-Headers").find("Content-Type"), std::string::npos);
  EXPECT_EQ(preflight->get_header_value("Access-Control-Max-Age"), "600");
  auto foreign = client->Options("/v1/batch", {{"Origin", "https://evil.example"}, {"Access-Control-Request-Method", "POST"}});
  ASSERT_TRUE(foreign);
  EXPECT_EQ(foreign->status, 204);
  EXPECT_FALSE(foreign->has_header("Access-Control-Allow-Methods"));
  EXPECT_FALSE(foreign->has_header("Access-Control-Allow-Origin"));
  ExpectProblem(client->Options("/nowhere"), 404);

  TestServer closed(TestServer::Quiet());  // the default: no CORS at all
  auto none = closed.Client()->Post("/v1/g-lower", {{"Origin", "https://app.example"}}, testing::kPaperRequest, "application/json");
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->has_header("Access-Control-Allow-Origin"));
  EXPECT_FALSE(none->has_header("Vary"));
}

// X-Request-Id: the client's (sanitised) or a fresh one, in the header of every answer and in
// the access-log line of the request.
TEST(RequestIdHttp, EchoedAndLogged) {
  std::fflush(stderr);
  char path[] = "/tmp/dob_access_log_XXXXXX";
  const int log_fd = mkstemp(path);
  ASSERT_GE(log_fd, 0);
  const int saved_stderr = dup(2);
  dup2(log_fd, 2);
  {
    HttpServerOptions options = TestServer::Quiet();
    options.access_log = true;
    TestServer ts(options);
    auto client = ts.Client();
    auto given = client->Post("/v1/g-lower", {{"X-Request-Id", "trace-42 <x>"}}, testing::kPaperRequest, "application/json");
    ASSERT_TRUE(given);
    EXPECT_EQ(given->get_header_value("X-Request-Id"), "trace-42x");
    auto fresh = client->Get("/nowhere");
    ASSERT_TRUE(fresh);
    const std::string id = fresh->get_header_value("X-Request-Id");
    EXPECT_EQ(id.size(), 32u);
    auto read_log = [&] {
      std::ifstream in(path);
      std::stringstream s;
      s << in.rdbuf();
      return s.str();
    };
    EXPECT_TRUE(WaitFor([&] {
      const std::string log = read_log();
      return log.find("\"request_id\":\"trace-42x\"") != std::string::npos &&
             log.find("\"request_id\":\"" + id + "\"") != std::string::npos;
    })) << read_log();
    // One line per request, each a JSON object with the path and status.
    std::istringstream lines(read_log());
    std::string line;
    int count = 0;
    while (std::getline(lines, line)) {
      Json j = Json::parse(line, nullptr, false);
      if (!j.is_object() || !j.contains("request_id")) continue;
      ++count;
      EXPECT_TRUE(j["path"].is_string());
      EXPECT_TRUE(j["status"].is_number());
    }
    EXPECT_EQ(count, 2);
  }
  std::fflush(stderr);
  dup2(saved_stderr, 2);
  close(saved_stderr);
  close(log_fd);
  std::remove(path);
}

// A client that asks first (Expect: 100-continue, as curl does for large bodies) gets the 413
// before it sends a body above the route's limit; within the limit it is told to go on.
TEST(UploadHttp, ExpectContinueRefusesOversizedBodiesEarly) {
  TestServer ts(TestServer::Quiet());
  RawConnection big(ts.port());
  ASSERT_TRUE(big.connected());
  ASSERT_TRUE(big.Send("POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                       "Content-Length: 2000000\r\nExpect: 100-continue\r\n\r\n"));
  const std::string refused = big.ReadUntil([](const std::string& r) {
    const std::size_t head = r.find("\r\n\r\n");
    return head != std::string::npos && r.find('}', head) != std::string::npos;
  });
  EXPECT_EQ(refused.rfind("HTTP/1.1 413", 0), 0u) << refused.substr(0, 300);
  EXPECT_NE(refused.find("application/problem+json"), std::string::npos);

  const std::string body = testing::kPaperRequest;
  RawConnection fits(ts.port());
  ASSERT_TRUE(fits.connected());
  ASSERT_TRUE(fits.Send("POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: " +
                        std::to_string(body.size()) + "\r\nConnection: close\r\nExpect: 100-continue\r\n\r\n"));
  const std::string go_on = fits.ReadUntil([](const std::string& r) { return r.find("\r\n\r\n") != std::string::npos; });
  EXPECT_EQ(go_on.rfind("HTTP/1.1 100", 0), 0u) << go_on;
  ASSERT_TRUE(fits.Send(body));
  const std::string answer = fits.ReadToEnd();
  EXPECT_NE(answer.find("HTTP/1.1 200"), std::string::npos) << answer.substr(0, 300);
  EXPECT_NE(answer.find("24.01732303617"), std::string::npos);
}

// A body without Content-Length (chunked upload) would bypass the body limits: 411.
TEST(UploadHttp, ChunkedBodyIs411) {
  TestServer ts(TestServer::Quiet());
  RawConnection raw(ts.port());
  ASSERT_TRUE(raw.connected());
  ASSERT_TRUE(raw.Send("POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                       "Transfer-Encoding: chunked\r\n\r\n5\r\nhello\r\n0\r\n\r\n"));
  // The body was left unread, so the answer says Connection: close; read just that answer.
  const std::string answer = raw.ReadUntil([](const std::string& r) {
    const std::size_t head = r.find("\r\n\r\n");
    return head != std::string::npos && r.find('}', head) != std::string::npos;
  });
  EXPECT_EQ(answer.rfind("HTTP/1.1 411", 0), 0u) << answer.substr(0, 300);
  EXPECT_NE(answer.find("application/problem+json"), std::string::npos);
  EXPECT_NE(answer.find("Connection: close"), std::string::npos);
  auto after = ts.Client()->Post("/v1/g-lower", testing::kPaperRequest, "application/json");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

// A keep-alive connection is closed after --keep-alive-requests requests (cpp-httplib's own
// default, 5, is replaced by 1000): with 3, the third answer says "Connection: close" and the
// server closes; with the default, ten requests share one connection.
TEST(KeepAliveHttp, ConnectionClosedAfterItsRequests) {
  const auto run = [](int keep_alive, int requests) {
    HttpServerOptions options = TestServer::Quiet();
    if (keep_alive > 0) options.operations.keep_alive_requests = keep_alive;
    TestServer ts(options);
    RawConnection raw(ts.port());
    EXPECT_TRUE(raw.connected());
    std::vector<bool> closes;
    for (int i = 0; i < requests; ++i) {
      if (!raw.Send("GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")) break;
      const std::string answer = raw.ReadUntil([](const std::string& r) {
        const std::size_t head = r.find("\r\n\r\n");
        return head != std::string::npos && r.find('}', head) != std::string::npos;
      });
      if (answer.rfind("HTTP/1.1 200", 0) != 0) break;
      closes.push_back(answer.find("Connection: close") != std::string::npos);
    }
    return closes;
  };
  EXPECT_EQ(run(3, 3), (std::vector<bool>{false, false, true}));
  EXPECT_EQ(run(0, 10), std::vector<bool>(10, false));
}

}  // namespace
}  // namespace dob
