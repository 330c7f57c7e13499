// The HTTP layer against clients that are slow, idle, malicious or gone (server/http_server.h),
// through real sockets on 127.0.0.1: slowloris, 1,000 idle connections, header floods, pipelining,
// malformed framing, the door's refusals, the connection cap, the body budget, per-phase
// timeouts, a client that leaves a sweep or cannot keep up with a batch.
//
// Waiting is done by polling the server's own gauges (WaitFor), with bounds that only turn a hang
// into a failure. The few time bounds asserted are the behaviour itself ("answered at once",
// "within the header timeout"), each far from what the server needs (an answer at once comes in
// well under a millisecond; the bounds are hundreds of milliseconds), and scaled under the
// sanitizers.
#include "server/http_server.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <malloc.h>

#include <atomic>
#include <chrono>
#include <fstream>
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

using testing::BodyOf;
using testing::FieldOf;
using testing::Json;
using testing::RawConnection;
using testing::RequestHead;
using testing::StatusOf;
using testing::WaitFor;
using Clock = std::chrono::steady_clock;

#if defined(__SANITIZE_ADDRESS__)
constexpr int kSlow = 10;  // the sanitizers' slowdown, for the few bounds below
#else
constexpr int kSlow = 1;
#endif

double MsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

int ThreadCount() {
  int n = 0;
  if (DIR* d = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(d)) n += e->d_name[0] != '.';
    closedir(d);
  }
  return n;
}

// What the allocator holds from the system (arenas and mmapped blocks), in KiB: what the server's
// release of large bodies controls. The kernel's resident count also follows its own choices
// (transparent huge pages back a touched arena page with 2 MiB), so it is not asserted on here.
long HeldFromSystemKiB() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<long>((m.arena + m.hblkhd) / 1024);
}

long ResidentKiB() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

std::string Get(const std::string& path, const std::string& extra = "") {
  return "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + extra + "\r\n";
}

std::string PostPaper(bool close = false) {
  const std::string body = testing::kPaperRequest;
  return RequestHead("POST", "/v1/g-lower", body.size(), "application/json", close) + body;
}

// One request on a fresh connection; the whole answer.
std::string Exchange(int port, const std::string& request) {
  RawConnection c(port);
  EXPECT_TRUE(c.connected());
  EXPECT_TRUE(c.Send(request));
  return c.ReadAnswer();
}

bool IsPaperAnswer(const std::string& answer) {
  Json j = Json::parse(BodyOf(answer), nullptr, false);
  return StatusOf(answer) == 200 && j.is_object() && j["g_lower"].is_number() &&
         std::fabs(j["g_lower"].get<double>() - testing::kPaperOuterGLower) < 1e-9;
}

double Metric(int port, const std::string& series) {
  const std::string text = BodyOf(Exchange(port, Get("/metrics")));
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  }
  return -1;
}

HttpServerOptions Options(int workers = 2) {
  HttpServerOptions o = testing::ServingServer::Quiet(workers);
  return o;
}

// --- slow and idle clients ---

// Slowloris: 8 connections dribble a request header at 1 byte per 100 ms (ten times the issue's
// rate, so the test is short). Meanwhile /healthz and analyses answer at once, and when the
// header timeout passes each dribbler gets a 408 and is closed.
TEST(SlowClients, SlowlorisNeitherStallsProbesNorAnalyses) {
  HttpServerOptions options = Options();
  options.operations.header_timeout_ms = 1500;
  testing::ServingServer server(options);
  std::vector<std::unique_ptr<RawConnection>> slow;
  for (int i = 0; i < 8; ++i) {
    slow.push_back(std::make_unique<RawConnection>(server.port()));
    ASSERT_TRUE(slow.back()->connected());
  }
  const std::string dribble = "POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
  std::atomic<bool> stop{false};
  std::thread dribbler([&] {
    for (std::size_t i = 0; !stop && i < 1000; ++i) {
      for (auto& c : slow) c->Send(std::string(1, i < dribble.size() ? dribble[i] : 'x'));
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().connections[1] == 8; }));  // all reading
  for (int i = 0; i < 5; ++i) {
    const auto t = Clock::now();
    const std::string health = Exchange(server.port(), Get("/healthz"));
    EXPECT_EQ(StatusOf(health), 200);
    EXPECT_LT(MsSince(t), 200 * kSlow) << "a probe waits behind slow clients";
    EXPECT_TRUE(IsPaperAnswer(Exchange(server.port(), PostPaper())));
  }
  // The header timeout: 408, then close, for each of the eight.
  for (auto& c : slow) {
    const std::string answer = c->ReadToEnd(5000 * kSlow);
    EXPECT_EQ(StatusOf(answer), 408) << answer.substr(0, 200);
    EXPECT_NE(BodyOf(answer).find("urn:dob-robust:problem:request-timeout"), std::string::npos);
    EXPECT_TRUE(c->closed_by_peer());
  }
  stop = true;
  dribbler.join();
  EXPECT_EQ(Metric(server.port(), "dob_timeouts_total{phase=\"header\"}"), 8);
}

// 1,000 idle connections cost no thread: the process has the workers, the I/O thread, and the
// test's own main thread (the issue allows two besides workers and I/O threads), and a probe
// and an analysis still answer at once.
TEST(SlowClients, ThousandIdleConnectionsCostNoThreads) {
  HttpServerOptions options = Options(3);
  testing::ServingServer server(options);
  std::vector<std::unique_ptr<RawConnection>> idle;
  for (int i = 0; i < 1000; ++i) {
    idle.push_back(std::make_unique<RawConnection>(server.port()));
    ASSERT_TRUE(idle.back()->connected()) << i;
  }
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().connections[0] == 1000; }))
      << server.server().Stats().connections[0];
  EXPECT_LE(ThreadCount(), options.threads + options.operations.io_threads + 2);
  const auto t = Clock::now();
  EXPECT_EQ(StatusOf(Exchange(server.port(), Get("/healthz"))), 200);
  EXPECT_LT(MsSince(t), 200 * kSlow);
  EXPECT_TRUE(IsPaperAnswer(Exchange(server.port(), PostPaper())));
  EXPECT_EQ(Metric(server.port(), "dob_connections{state=\"idle\"}"), 1000);
  idle.clear();
  EXPECT_TRUE(WaitFor([&] { return server.server().Stats().open_connections() == 0; }));
}

// An idle kept connection is closed after --idle-timeout-ms, silently.
TEST(SlowClients, IdleConnectionClosedAfterTheIdleTimeout) {
  HttpServerOptions options = Options();
  options.operations.idle_timeout_ms = 300;
  testing::ServingServer server(options);
  RawConnection c(server.port());
  ASSERT_TRUE(c.Send(Get("/healthz")));
  EXPECT_EQ(StatusOf(c.ReadAnswer()), 200);
  const auto t = Clock::now();
  EXPECT_TRUE(c.WaitForClose(5000 * kSlow));
  EXPECT_GE(MsSince(t), 250);
  EXPECT_EQ(Metric(server.port(), "dob_timeouts_total{phase=\"idle\"}"), 1);
}

// The body's rate floor: a body that stops arriving is a 408 once its allowance is spent.
TEST(SlowClients, StalledBodyIs408) {
  HttpServerOptions options = Options();
  options.operations.body_timeout_ms = 400;
  options.operations.body_min_rate = 1000;
  testing::ServingServer server(options);
  const std::string body = testing::kPaperRequest;
  RawConnection c(server.port());
  const auto t = Clock::now();
  ASSERT_TRUE(c.Send(RequestHead("POST", "/v1/g-lower", body.size()) + body.substr(0, 10)));
  const std::string answer = c.ReadToEnd(5000 * kSlow);
  EXPECT_EQ(StatusOf(answer), 408) << answer.substr(0, 300);
  EXPECT_GE(MsSince(t), 350);
  EXPECT_NE(BodyOf(answer).find("rate floor"), std::string::npos);
  EXPECT_EQ(Metric(server.port(), "dob_timeouts_total{phase=\"body\"}"), 1);
}

// --- header limits ---

// A header flood (here 300,000 lines, 4.5 MB) is refused 431 after the header limit, without
// reading the rest into memory.
TEST(HeaderLimits, FloodIs431WithFlatMemory) {
  testing::ServingServer server(Options());
  EXPECT_TRUE(IsPaperAnswer(Exchange(server.port(), PostPaper())));  // warm: the first answer allocates
  const long before = ResidentKiB();
  RawConnection c(server.port());
  ASSERT_TRUE(c.Send("GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n"));
  std::string lines;
  for (int i = 0; i < 10000; ++i) lines += "X-Flood-" + std::to_string(i) + ": y\r\n";
  bool refused_early = false;
  for (int i = 0; i < 30 && !refused_early; ++i) refused_early = !c.Send(lines);  // the server closes on us
  const std::string answer = c.ReadUntil([](const std::string& r) { return RawConnection::AnswerLength(r) != std::string::npos; });
  EXPECT_EQ(StatusOf(answer), 431) << answer.substr(0, 300);
  EXPECT_NE(BodyOf(answer).find("header-fields-too-large"), std::string::npos);
  EXPECT_LT(ResidentKiB() - before, 8 * 1024) << "RSS grew by more than 8 MiB";
  EXPECT_EQ(StatusOf(Exchange(server.port(), Get("/healthz"))), 200);
}

// Bytes and fields are counted apart: 101 short fields are refused, 100 pass; one field beyond
// --max-header-bytes is refused.
TEST(HeaderLimits, FieldCountAndBytes) {
  testing::ServingServer server(Options());
  std::string fields;
  for (int i = 0; i < 99; ++i) fields += "X-" + std::to_string(i) + ": 1\r\n";  // + Host = 100
  EXPECT_EQ(StatusOf(Exchange(server.port(), Get("/healthz", fields))), 200);
  const std::string answer = Exchange(server.port(), Get("/healthz", fields + "X-100: 1\r\n"));
  EXPECT_EQ(StatusOf(answer), 431);
  EXPECT_NE(BodyOf(answer).find("--max-header-fields"), std::string::npos);
  const std::string big = Exchange(server.port(), Get("/healthz", "X-Big: " + std::string(17000, 'a') + "\r\n"));
  EXPECT_EQ(StatusOf(big), 431);
  EXPECT_NE(BodyOf(big).find("--max-header-bytes"), std::string::npos);
}

// A large body's memory goes back to the system once its request is done: after three 24 MiB
// batches (blank lines: nothing to analyse) the allocator holds about what it held before.
TEST(HeaderLimits, LargeBodiesAreReleasedAfterUse) {
  HttpServerOptions options = Options();
  options.service.batch.max_bytes = 32u << 20;
  testing::ServingServer server(options);
  EXPECT_TRUE(IsPaperAnswer(Exchange(server.port(), PostPaper())));
  const long before = HeldFromSystemKiB();
  for (int i = 0; i < 3; ++i) {
    RawConnection c(server.port());
    const std::size_t size = 24u << 20;
    ASSERT_TRUE(c.Send(RequestHead("POST", "/v1/batch", size, "application/x-ndjson")));
    const std::string chunk(1 << 20, '\n');  // the test's own memory stays small
    for (std::size_t sent = 0; sent < size; sent += chunk.size()) ASSERT_TRUE(c.Send(chunk));
    ASSERT_EQ(StatusOf(c.ReadToEnd()), 200);
  }
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().body_bytes_reserved == 0; }));
  EXPECT_LT(HeldFromSystemKiB() - before, 12 * 1024) << "the allocator kept more than 12 MiB of 72 MiB of bodies";
}

// --- keep-alive and pipelining ---

// Three requests in one write, an analysis in the middle: three answers, in order, on the one
// connection, and a fourth sent afterwards is answered too.
TEST(Pipelining, AnswersInOrder) {
  testing::ServingServer server(Options());
  RawConnection c(server.port());
  ASSERT_TRUE(c.Send(Get("/healthz") + PostPaper() + Get("/nowhere")));
  std::string all = c.ReadUntil([](const std::string& r) { return RawConnection::SplitAnswers(r).size() >= 3; });
  std::vector<std::string> answers = RawConnection::SplitAnswers(all);
  ASSERT_EQ(answers.size(), 3u) << all.substr(0, 500);
  EXPECT_EQ(StatusOf(answers[0]), 200);
  EXPECT_EQ(BodyOf(answers[0]), R"({"status":"ok"})");
  EXPECT_TRUE(IsPaperAnswer(answers[1]));
  EXPECT_EQ(StatusOf(answers[2]), 404);
  ASSERT_TRUE(c.Send(Get("/readyz")));
  EXPECT_EQ(StatusOf(c.ReadAnswer()), 200);
  EXPECT_FALSE(c.closed_by_peer());
}

// Requests split at every byte still parse; HTTP/1.0 closes unless asked to keep alive.
TEST(Pipelining, ByteByByteAndHttp10) {
  testing::ServingServer server(Options());
  RawConnection c(server.port());
  const std::string request = PostPaper();
  for (char b : request) ASSERT_TRUE(c.Send(std::string(1, b)));
  EXPECT_TRUE(IsPaperAnswer(c.ReadAnswer()));
  RawConnection old(server.port());
  ASSERT_TRUE(old.Send("GET /healthz HTTP/1.0\r\n\r\n"));
  const std::string answer = old.ReadToEnd(5000);
  EXPECT_EQ(answer.rfind("HTTP/1.0 200", 0), 0u) << answer;
  EXPECT_TRUE(old.closed_by_peer());
  RawConnection kept(server.port());
  ASSERT_TRUE(kept.Send("GET /healthz HTTP/1.0\r\nConnection: keep-alive\r\n\r\n"));
  EXPECT_EQ(StatusOf(kept.ReadAnswer()), 200);
  ASSERT_TRUE(kept.Send("GET /healthz HTTP/1.0\r\nConnection: keep-alive\r\n\r\n"));
  EXPECT_EQ(StatusOf(kept.ReadAnswer()), 200);
}

// --- malformed framing and the door, over the wire ---

// Each is answered at once (not after a timeout) and the connection closed where the stream
// cannot be trusted; the server keeps serving.
TEST(Framing, ErrorsAreAnsweredAtOnce) {
  testing::ServingServer server(Options());
  const struct {
    const char* name;
    std::string bytes;
    int status;
  } cases[] = {
      {"space before the colon", "POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length : 2\r\n\r\n{}", 400},
      {"negative length", "POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: -1\r\n\r\n", 400},
      {"two lengths", "POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: 2\r\nContent-Length: 2\r\n\r\n{}", 400},
      {"oversize declared, no body", "POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: 900000000\r\n\r\n", 413},
      {"chunked upload", "POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n", 411},
      {"unknown expectation", "POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: 2\r\nExpect: tea\r\n\r\n", 417},
      {"HTTP/2.0", "GET /healthz HTTP/2.0\r\nHost: 127.0.0.1\r\n\r\n", 505},
      {"no Host", "GET /healthz HTTP/1.1\r\n\r\n", 400},
      {"two Hosts", "GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nHost: evil.example\r\n\r\n", 400},
      {"foreign Host", "GET /healthz HTTP/1.1\r\nHost: evil.example\r\n\r\n", 421},
      {"POST /healthz", "POST /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\n\r\n", 405},
      {"PUT /v1/g-lower", "PUT /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\n\r\n", 405},
      {"garbage", "\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03 TLS hello\r\n\r\n", 400},
      {"form post", "POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/x-www-form-urlencoded\r\nContent-Length: 2\r\n\r\n{}", 415},
  };
  for (const auto& c : cases) {
    RawConnection raw(server.port());
    ASSERT_TRUE(raw.connected());
    const auto t = Clock::now();
    ASSERT_TRUE(raw.Send(c.bytes)) << c.name;
    const std::string answer = raw.ReadAnswer(5000 * kSlow);
    EXPECT_EQ(StatusOf(answer), c.status) << c.name << ": " << answer.substr(0, 300);
    EXPECT_LT(MsSince(t), 300 * kSlow) << c.name << " waited for a timeout";
    EXPECT_EQ(FieldOf(answer, "Content-Type"), "application/problem+json") << c.name;
    Json p = Json::parse(BodyOf(answer), nullptr, false);
    EXPECT_EQ(p["status"], c.status) << c.name;
    if (c.status == 405) {
      EXPECT_FALSE(FieldOf(answer, "Allow").empty()) << c.name;
    }
  }
  EXPECT_TRUE(IsPaperAnswer(Exchange(server.port(), PostPaper())));
}

// "Connection: close" is written once, whatever closes the connection.
TEST(Framing, ConnectionCloseOnce) {
  testing::ServingServer server(Options());
  for (const std::string& request : {PostPaper(true), std::string("GET /nowhere HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n"),
                                     std::string("POST /v1/g-lower HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 5\r\n\r\nhello")}) {
    const std::string answer = Exchange(server.port(), request);
    const std::string head = answer.substr(0, answer.find("\r\n\r\n"));
    std::size_t count = 0;
    for (std::size_t at = head.find("Connection:"); at != std::string::npos; at = head.find("Connection:", at + 1)) ++count;
    EXPECT_EQ(count, 1u) << head;
    EXPECT_EQ(FieldOf(answer, "Connection"), "close") << head;
  }
}

// HEAD: the GET answer's head and length, no body. The dashboard carries its security headers.
TEST(Framing, HeadAndSecurityHeaders) {
  testing::ServingServer server(Options());
  RawConnection c(server.port());
  ASSERT_TRUE(c.Send("HEAD / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n" + Get("/healthz")));
  const std::string both = c.ReadUntil([](const std::string& r) { return r.find("{\"status\":\"ok\"}") != std::string::npos; });
  const std::size_t second = both.find("HTTP/1.1 200", 1);
  ASSERT_NE(second, std::string::npos) << both.substr(0, 400);
  const std::string head = both.substr(0, second);
  EXPECT_EQ(StatusOf(head), 200);
  EXPECT_GT(std::stoul(FieldOf(head, "Content-Length")), 10000u);
  EXPECT_EQ(BodyOf(head), "") << "HEAD has no body";
  const std::string csp = FieldOf(head, "Content-Security-Policy");
  EXPECT_NE(csp.find("default-src 'none'"), std::string::npos) << csp;
  EXPECT_NE(csp.find("frame-ancestors 'none'"), std::string::npos) << csp;
  EXPECT_NE(csp.find("script-src 'sha256-"), std::string::npos) << csp;
  EXPECT_EQ(FieldOf(head, "X-Content-Type-Options"), "nosniff");
  EXPECT_EQ(FieldOf(head, "X-Frame-Options"), "DENY");
  EXPECT_EQ(FieldOf(both.substr(second), "X-Content-Type-Options"), "nosniff");
}

// --- load limits ---

// Beyond --max-connections a new connection is answered 503 at once and closed; a slot freed
// is taken again.
TEST(LoadLimits, ConnectionCapIs503AtOnce) {
  HttpServerOptions options = Options();
  options.operations.max_connections = 4;
  testing::ServingServer server(options);
  std::vector<std::unique_ptr<RawConnection>> held;
  for (int i = 0; i < 4; ++i) held.push_back(std::make_unique<RawConnection>(server.port()));
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().connections[0] == 4; }));
  RawConnection extra(server.port());
  const std::string refused = extra.ReadToEnd(5000 * kSlow);
  EXPECT_EQ(StatusOf(refused), 503) << refused.substr(0, 300);
  EXPECT_EQ(FieldOf(refused, "Retry-After"), "1");
  EXPECT_NE(BodyOf(refused).find("--max-connections"), std::string::npos);
  EXPECT_TRUE(extra.closed_by_peer());
  held.pop_back();
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().open_connections() == 3; }));
  EXPECT_EQ(StatusOf(Exchange(server.port(), Get("/healthz"))), 200);
  held.clear();
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().open_connections() == 0; }));
  EXPECT_EQ(Metric(server.port(), "dob_rejected_total{reason=\"connections\"}"), 1);
}

// The body budget is shared: while one connection holds a reservation (its body still
// arriving), another whose body would exceed the budget is 503 before sending it.
TEST(LoadLimits, SharedBodyBudget) {
  HttpServerOptions options = Options();
  options.operations.body_budget_bytes = 6000;
  testing::ServingServer server(options);
  const std::string body = testing::kPaperRequest;
  RawConnection first(server.port());
  const std::string head = RequestHead("POST", "/v1/batch", 5900, "application/x-ndjson");
  ASSERT_TRUE(first.Send(head + "x"));
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().body_bytes_reserved == 5900; }));
  const std::string refused = Exchange(server.port(), RequestHead("POST", "/v1/g-lower", body.size()) + body);
  EXPECT_EQ(StatusOf(refused), 503) << refused.substr(0, 300);
  EXPECT_EQ(FieldOf(refused, "Retry-After"), "1");
  EXPECT_NE(BodyOf(refused).find("--body-budget-bytes"), std::string::npos);
  first.Close();
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().body_bytes_reserved == 0; }));
  EXPECT_TRUE(IsPaperAnswer(Exchange(server.port(), PostPaper())));
  EXPECT_EQ(Metric(server.port(), "dob_rejected_total{reason=\"body_budget\"}"), 1);
}

// --- clients that leave ---

// A sweep of many slow points stops computing when its client leaves: no analysis runs a moment
// later, and the request is counted as 499 (the client closed it).
TEST(Departures, SweepStopsWhenTheClientLeaves) {
  testing::ServingServer server(Options(2));
  Json base = Json::parse(testing::kPaperRequest);
  base["plant"]["numerator"] = {{"0.9", "1.1"}, {8, 10}};  // affine: tens of ms per point
  Json values = Json::array();
  for (int i = 0; i < 400; ++i) values.push_back(5 + i);
  const std::string body = Json{{"base", base}, {"vary", {{"path", "/controller/pid/kp"}, {"values", values}}}}.dump();
  {
    RawConnection c(server.port());
    ASSERT_TRUE(c.Send(RequestHead("POST", "/v1/sweep", body.size()) + body));
    ASSERT_TRUE(WaitFor([&] { return server.server().Stats().analyses_running > 0; }));
  }  // gone, the sweep far from done (400 points × tens of ms on 2 workers)
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().analyses_running == 0 && server.server().Stats().analyses_queued == 0; },
                      2000 * kSlow))
      << "the sweep went on computing for its departed client";
  EXPECT_TRUE(WaitFor([&] { return Metric(server.port(), "dob_requests_total{route=\"/v1/sweep\",status=\"499\"}") == 1; }));
}

// A /v1/family body whose exact analysis takes seconds (degree 30, 12 parameters, a free
// parameter of degree 30).
std::string SlowFamilyBody() {
  Json coefficients = Json::array();
  for (int k = 30; k >= 0; --k) {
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

// One analysis whose client leaves is cancelled: the worker is free again long before the
// deadline (60 s here), and the request is counted 499, not answered 504 to nobody.
TEST(Departures, AnalysisCancelledWhenTheClientLeaves) {
  HttpServerOptions options = Options(1);
  options.service.time_limit = std::chrono::milliseconds(60000);
  testing::ServingServer server(options);
  const std::string body = SlowFamilyBody();
  {
    RawConnection c(server.port());
    ASSERT_TRUE(c.Send(RequestHead("POST", "/v1/family", body.size()) + body));
    ASSERT_TRUE(WaitFor([&] { return server.server().Stats().analyses_running == 1; }));
  }
  EXPECT_TRUE(WaitFor([&] { return server.server().Stats().analyses_running == 0; }, 5000 * kSlow))
      << "the analysis went on for its departed client";
  EXPECT_TRUE(WaitFor([&] { return Metric(server.port(), "dob_requests_total{route=\"/v1/family\",status=\"499\"}") == 1; }));
  EXPECT_EQ(Metric(server.port(), "dob_requests_total{route=\"/v1/family\",status=\"504\"}"), -1);
}

// A client that stops reading a batch's answer: the writes stall, the write timeout closes the
// connection, and the batch stops scheduling lines.
TEST(Departures, BatchStopsWhenItsReaderStalls) {
  HttpServerOptions options = Options(2);
  options.operations.write_timeout_ms = 500;
  testing::ServingServer server(options);
  std::string body;
  const std::string line = Json::parse(testing::kPaperRequest).dump() + "\n";
  for (int i = 0; i < 3000; ++i) body += line;
  RawConnection c(server.port(), 4096);  // a small receive buffer, never read
  ASSERT_TRUE(c.Send(RequestHead("POST", "/v1/batch", body.size(), "application/x-ndjson") + body));
  ASSERT_TRUE(WaitFor([&] { return Metric(server.port(), "dob_timeouts_total{phase=\"write\"}") == 1; }, 30000 * kSlow));
  ASSERT_TRUE(WaitFor([&] { return server.server().Stats().analyses_running == 0; }));
  EXPECT_GT(Metric(server.port(), "dob_batch_lines_total{outcome=\"skipped\"}"), 1000);
}

// The request's deadline runs from its first byte: a body that arrives too late for it is a
// 408 even though each byte came within the rate floor.
TEST(Departures, DeadlineCountsFromTheFirstByte) {
  HttpServerOptions options = Options();
  options.service.time_limit = std::chrono::milliseconds(600);
  testing::ServingServer server(options);
  const std::string body = testing::kPaperRequest;
  RawConnection c(server.port());
  ASSERT_TRUE(c.Send(RequestHead("POST", "/v1/g-lower", body.size())));
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  c.Send(body);
  const std::string answer = c.ReadToEnd(5000 * kSlow);
  EXPECT_EQ(StatusOf(answer), 408) << answer.substr(0, 300);
  EXPECT_NE(BodyOf(answer).find("deadline"), std::string::npos);
}

}  // namespace
}  // namespace dob
