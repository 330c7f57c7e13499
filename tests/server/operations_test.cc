// Tests of server/operations.h without sockets: the operations flags, request ids, CORS
// decisions, route labels, the Prometheus exposition and the readiness/overload replies.
#include "server/operations.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <set>
#include <sstream>

#include "bad_requests.h"
#include "proto/response.h"
#include "server/version.h"

namespace dob {
namespace {

using testing::Json;

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { setenv(name, value, 1); }
  ~ScopedEnv() { unsetenv(name_); }

 private:
  const char* name_;
};

TEST(OperationsFlags, DefaultsFlagsAndEnvironment) {
  OperationsConfig defaults;
  EXPECT_EQ(defaults.max_inflight, 64);
  EXPECT_TRUE(defaults.cors_origins.empty());
  EXPECT_EQ(defaults.shutdown_delay_ms, 0);
  EXPECT_EQ(defaults.keep_alive_requests, 1000);

  std::vector<std::string> args = {"--port", "1", "--max-inflight", "3", "--cors-origin", "https://A.example",
                                   "--cors-origin=http://b.example:8080, https://a.example", "--shutdown-delay-ms=250",
                                   "--keep-alive-requests=7", "x"};
  OperationsConfig c;
  ASSERT_TRUE(ApplyOperationsFlags(args, c).ok());
  EXPECT_EQ(args, (std::vector<std::string>{"--port", "1", "x"}));
  EXPECT_EQ(c.max_inflight, 3);
  EXPECT_EQ(c.shutdown_delay_ms, 250);
  EXPECT_EQ(c.keep_alive_requests, 7);
  EXPECT_EQ(c.cors_origins, (std::vector<std::string>{"https://a.example", "http://b.example:8080"}));

  ScopedEnv inflight("DOB_MAX_INFLIGHT", "9");
  ScopedEnv origins("DOB_CORS_ORIGINS", "https://env.example,*");
  ScopedEnv keep_alive("DOB_KEEP_ALIVE_REQUESTS", "20");
  std::vector<std::string> none;
  OperationsConfig e;
  ASSERT_TRUE(ApplyOperationsFlags(none, e).ok());
  EXPECT_EQ(e.max_inflight, 9);
  EXPECT_EQ(e.keep_alive_requests, 20);
  EXPECT_EQ(e.cors_origins, (std::vector<std::string>{"https://env.example", "*"}));
  std::vector<std::string> flag = {"--cors-origin", "https://flag.example"};
  OperationsConfig f;
  ASSERT_TRUE(ApplyOperationsFlags(flag, f).ok());
  EXPECT_EQ(f.cors_origins, std::vector<std::string>{"https://flag.example"});  // flags win
}

// The transport's limits and timeouts: documented defaults, each settable by flag or environment.
TEST(OperationsFlags, TransportLimits) {
  OperationsConfig d;
  EXPECT_EQ(d.max_connections, 10000);
  EXPECT_EQ(d.io_threads, 1);
  EXPECT_EQ(d.header_timeout_ms, 10000);
  EXPECT_EQ(d.idle_timeout_ms, 5000);
  EXPECT_EQ(d.body_timeout_ms, 10000);
  EXPECT_EQ(d.body_min_rate, 16384);
  EXPECT_EQ(d.write_timeout_ms, 10000);
  EXPECT_EQ(d.max_header_bytes, 16384);
  EXPECT_EQ(d.max_header_fields, 100);
  EXPECT_EQ(d.body_budget_bytes, 256LL << 20);
  EXPECT_TRUE(d.allowed_hosts.empty());
  std::vector<std::string> args = {"--max-connections=50", "--io-threads", "2", "--header-timeout-ms", "300",
                                   "--idle-timeout-ms=400", "--body-timeout-ms=500", "--body-min-rate=600",
                                   "--write-timeout-ms=700", "--max-header-bytes=8192", "--max-header-fields=20",
                                   "--body-budget-bytes=4194304", "--allowed-hosts", "dob.example.org,localhost", "rest"};
  OperationsConfig c;
  ASSERT_TRUE(ApplyOperationsFlags(args, c).ok());
  EXPECT_EQ(args, std::vector<std::string>{"rest"});
  EXPECT_EQ(c.max_connections, 50);
  EXPECT_EQ(c.io_threads, 2);
  EXPECT_EQ(c.header_timeout_ms, 300);
  EXPECT_EQ(c.idle_timeout_ms, 400);
  EXPECT_EQ(c.body_timeout_ms, 500);
  EXPECT_EQ(c.body_min_rate, 600);
  EXPECT_EQ(c.write_timeout_ms, 700);
  EXPECT_EQ(c.max_header_bytes, 8192);
  EXPECT_EQ(c.max_header_fields, 20);
  EXPECT_EQ(c.body_budget_bytes, 4194304);
  EXPECT_EQ(c.allowed_hosts, "dob.example.org,localhost");
  ScopedEnv budget("DOB_BODY_BUDGET_BYTES", "8388608");
  ScopedEnv hosts("DOB_ALLOWED_HOSTS", "*");
  std::vector<std::string> none;
  OperationsConfig e;
  ASSERT_TRUE(ApplyOperationsFlags(none, e).ok());
  EXPECT_EQ(e.body_budget_bytes, 8388608);
  EXPECT_EQ(e.allowed_hosts, "*");
}

TEST(OperationsFlags, BadValuesAreNamed) {
  const std::vector<std::vector<std::string>> bad = {
      {"--max-inflight", "0"},         {"--max-inflight", "x"},          {"--max-inflight"},
      {"--cors-origin", "example.com"}, {"--cors-origin", "https://a/b"}, {"--cors-origin", "ftp://a"},
      {"--shutdown-delay-ms", "-1"},   {"--keep-alive-requests", "0"},   {"--keep-alive-requests", "1000001"},
      {"--max-connections", "0"},      {"--io-threads", "65"},           {"--header-timeout-ms", "0"},
      {"--body-min-rate", "0"},        {"--max-header-bytes", "100"},    {"--max-header-fields", "1"},
      {"--body-budget-bytes", "99999999999999999999"}, {"--write-timeout-ms", "1.5"},
  };
  for (std::vector<std::string> args : bad) {
    OperationsConfig c;
    Status s = ApplyOperationsFlags(args, c);
    EXPECT_FALSE(s.ok()) << args[0];
    EXPECT_NE(s.message().find(args[0].substr(0, 8)), std::string::npos) << s.message();
  }
}

TEST(RequestId, SanitisedAndBounded) {
  EXPECT_EQ(SanitizeRequestId("abc-123_x.y:z"), "abc-123_x.y:z");
  EXPECT_EQ(SanitizeRequestId("a b\"<script>\r\n"), "abscript");
  EXPECT_EQ(SanitizeRequestId(std::string(200, 'q')).size(), kMaxRequestIdLength);
  EXPECT_EQ(SanitizeRequestId("\"\" <>"), "");
  std::set<std::string> ids;
  for (int i = 0; i < 100; ++i) {
    std::string id = NewRequestId();
    EXPECT_EQ(id.size(), 32u);
    EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos) << id;
    EXPECT_EQ(SanitizeRequestId(id), id);
    ids.insert(id);
  }
  EXPECT_EQ(ids.size(), 100u);
}

TEST(Cors, OnlyConfiguredOrigins) {
  OperationsConfig none;
  EXPECT_EQ(CorsAllowOrigin(none, "https://a.example"), "");
  OperationsConfig some;
  some.cors_origins = {"https://a.example", "http://localhost:3000"};
  EXPECT_EQ(CorsAllowOrigin(some, "https://a.example"), "https://a.example");
  EXPECT_EQ(CorsAllowOrigin(some, "http://localhost:3000"), "http://localhost:3000");
  EXPECT_EQ(CorsAllowOrigin(some, "https://a.example.evil"), "");
  EXPECT_EQ(CorsAllowOrigin(some, "http://a.example"), "");
  EXPECT_EQ(CorsAllowOrigin(some, ""), "");
  OperationsConfig any;
  any.cors_origins = {"*"};
  EXPECT_EQ(CorsAllowOrigin(any, "https://whoever.example"), "*");
  EXPECT_EQ(CorsAllowOrigin(any, ""), "");
}

TEST(RouteLabel, BoundedSet) {
  EXPECT_EQ(RouteLabel("/v1/g-lower"), "/v1/g-lower");
  EXPECT_EQ(RouteLabel("/v1/batch"), "/v1/batch");
  EXPECT_EQ(RouteLabel("/metrics"), "/metrics");
  EXPECT_EQ(RouteLabel("/v1/g-lower/x"), "other");
  EXPECT_EQ(RouteLabel("/anything?at=all"), "other");
  EXPECT_EQ(RouteLabel(""), "other");
}

// The value of one series line "name{labels} value" in an exposition, or -1.
double Series(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  }
  return -1;
}

// Counters by route and status; histogram buckets cumulative with +Inf = count; gauges as given.
TEST(ServiceMetrics, PrometheusExposition) {
  ServiceMetrics m;
  m.RecordRequest("/v1/g-lower", 200, 0.0004);
  m.RecordRequest("/v1/g-lower", 200, 0.03);
  m.RecordRequest("/v1/g-lower", 400, 100.0);  // beyond the last bucket
  m.RecordRequest("other", 404, 0.002);
  m.AddBatchLines(5, 2, 1);
  ServiceGauges g;
  g.inflight_requests = 3;
  g.connections = {10, 2, 3, 4};
  g.connections_accepted = 40;
  g.analyses_queued = 5;
  g.analyses_running = 2;
  g.rejected = {7, 8, 9};
  g.timeouts = {1, 2, 3, 4};
  g.body_bytes_reserved = 1234;
  g.body_budget_bytes = 5678;
  g.workers = 4;
  g.ready = false;
  const std::string text = m.RenderPrometheus(g);
  EXPECT_EQ(Series(text, "dob_requests_total{route=\"/v1/g-lower\",status=\"200\"}"), 2);
  EXPECT_EQ(Series(text, "dob_requests_total{route=\"/v1/g-lower\",status=\"400\"}"), 1);
  EXPECT_EQ(Series(text, "dob_requests_total{route=\"other\",status=\"404\"}"), 1);
  EXPECT_EQ(Series(text, "dob_request_duration_seconds_bucket{route=\"/v1/g-lower\",le=\"0.001\"}"), 1);
  EXPECT_EQ(Series(text, "dob_request_duration_seconds_bucket{route=\"/v1/g-lower\",le=\"0.025\"}"), 1);
  EXPECT_EQ(Series(text, "dob_request_duration_seconds_bucket{route=\"/v1/g-lower\",le=\"0.05\"}"), 2);
  EXPECT_EQ(Series(text, "dob_request_duration_seconds_bucket{route=\"/v1/g-lower\",le=\"60\"}"), 2);
  EXPECT_EQ(Series(text, "dob_request_duration_seconds_bucket{route=\"/v1/g-lower\",le=\"+Inf\"}"), 3);
  EXPECT_EQ(Series(text, "dob_request_duration_seconds_count{route=\"/v1/g-lower\"}"), 3);
  EXPECT_NEAR(Series(text, "dob_request_duration_seconds_sum{route=\"/v1/g-lower\"}"), 100.0304, 1e-9);
  EXPECT_EQ(Series(text, "dob_inflight_requests"), 3);
  EXPECT_EQ(Series(text, "dob_connections{state=\"idle\"}"), 10);
  EXPECT_EQ(Series(text, "dob_connections{state=\"reading\"}"), 2);
  EXPECT_EQ(Series(text, "dob_connections{state=\"processing\"}"), 3);
  EXPECT_EQ(Series(text, "dob_connections{state=\"writing\"}"), 4);
  EXPECT_EQ(Series(text, "dob_connections_accepted_total"), 40);
  EXPECT_EQ(Series(text, "dob_analyses{state=\"queued\"}"), 5);
  EXPECT_EQ(Series(text, "dob_analyses{state=\"running\"}"), 2);
  EXPECT_EQ(Series(text, "dob_workers"), 4);
  EXPECT_EQ(Series(text, "dob_rejected_total{reason=\"connections\"}"), 7);
  EXPECT_EQ(Series(text, "dob_rejected_total{reason=\"analyses\"}"), 8);
  EXPECT_EQ(Series(text, "dob_rejected_total{reason=\"body_budget\"}"), 9);
  EXPECT_EQ(Series(text, "dob_timeouts_total{phase=\"header\"}"), 1);
  EXPECT_EQ(Series(text, "dob_timeouts_total{phase=\"idle\"}"), 4);
  EXPECT_EQ(Series(text, "dob_body_bytes_reserved"), 1234);
  EXPECT_EQ(Series(text, "dob_body_budget_bytes"), 5678);
  EXPECT_EQ(Series(text, "dob_batch_lines_total{outcome=\"result\"}"), 5);
  EXPECT_EQ(Series(text, "dob_batch_lines_total{outcome=\"skipped\"}"), 1);
  EXPECT_EQ(Series(text, "dob_ready"), 0);
  // Every metric has its TYPE line; every line is a comment or "name[{labels}] number".
  for (const char* type : {"# TYPE dob_requests_total counter", "# TYPE dob_request_duration_seconds histogram",
                           "# TYPE dob_inflight_requests gauge"}) {
    EXPECT_NE(text.find(type), std::string::npos) << type;
  }
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) continue;
    const std::size_t space = line.rfind(' ');
    ASSERT_NE(space, std::string::npos) << line;
    EXPECT_EQ(line.rfind("dob_", 0), 0u) << line;  // RenderPrometheus: the service's own series
    std::size_t used = 0;
    std::stod(line.substr(space + 1), &used);
    EXPECT_EQ(used, line.size() - space - 1) << line;
  }
}

TEST(Replies, ReadyMetricsOverload) {
  EXPECT_EQ(HandleReady(true).status, 200);
  EXPECT_EQ(Json::parse(HandleReady(true).body)["status"], "ready");
  HttpReply down = HandleReady(false);
  EXPECT_EQ(down.status, 503);
  EXPECT_EQ(down.content_type, kProblemContentType);
  Json p = Json::parse(down.body);
  EXPECT_EQ(p["type"], "urn:dob-robust:problem:unavailable");
  EXPECT_EQ(p["title"], "Service unavailable");
  EXPECT_EQ(p["status"], 503);

  OperationsConfig config;
  config.max_inflight = 5;
  config.retry_after_seconds = 2;
  const std::pair<RejectReason, const char*> reasons[] = {{RejectReason::kAnalyses, "--max-inflight"},
                                                          {RejectReason::kConnections, "--max-connections"},
                                                          {RejectReason::kBodyBudget, "--body-budget-bytes"}};
  for (const auto& [reason, flag] : reasons) {
    HttpReply busy = OverloadReply(config, reason);
    EXPECT_EQ(busy.status, 503);
    EXPECT_EQ(Json::parse(busy.body)["type"], "urn:dob-robust:problem:unavailable");
    EXPECT_NE(Json::parse(busy.body)["detail"].get<std::string>().find(flag), std::string::npos) << flag;
    ASSERT_EQ(busy.headers.size(), 1u);
    EXPECT_EQ(busy.headers[0], (std::pair<std::string, std::string>{"Retry-After", "2"}));
  }

  HttpReply metrics = HandleMetrics(ServiceMetrics{}, ServiceGauges{});
  EXPECT_EQ(metrics.status, 200);
  EXPECT_EQ(metrics.content_type, kPrometheusContentType);
}

// process_* with Prometheus's own names and values that match the process, and dob_build_info
// with the version --version prints.
TEST(Replies, ProcessMetricsAndBuildInfo) {
  const std::string text = HandleMetrics(ServiceMetrics{}, ServiceGauges{}).body;
  for (const char* type : {"# TYPE process_cpu_seconds_total counter", "# TYPE process_resident_memory_bytes gauge",
                           "# TYPE process_virtual_memory_bytes gauge", "# TYPE process_open_fds gauge",
                           "# TYPE process_max_fds gauge", "# TYPE process_start_time_seconds gauge",
                           "# TYPE dob_build_info gauge"}) {
    EXPECT_NE(text.find(type), std::string::npos) << type;
  }
  EXPECT_EQ(Series(text, "dob_build_info{version=\"" + std::string(DobVersion()) + "\"}"), 1);
  // The test process: some CPU used, a resident set of at least a megabyte, stdin/out/err open,
  // started within the last day.
  EXPECT_GT(Series(text, "process_resident_memory_bytes"), 1 << 20);
  EXPECT_GE(Series(text, "process_virtual_memory_bytes"), Series(text, "process_resident_memory_bytes"));
  EXPECT_GE(Series(text, "process_open_fds"), 3);
  EXPECT_GE(Series(text, "process_max_fds"), Series(text, "process_open_fds"));
  EXPECT_GE(Series(text, "process_cpu_seconds_total"), 0);
  const double now = static_cast<double>(std::time(nullptr));
  EXPECT_GT(Series(text, "process_start_time_seconds"), now - 86400);
  EXPECT_LE(Series(text, "process_start_time_seconds"), now + 1);
  // Opening a file shows in process_open_fds.
  const double before = ReadProcessStats().open_fds;
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(ReadProcessStats().open_fds, before + 1);
  std::fclose(f);
}

}  // namespace
}  // namespace dob
