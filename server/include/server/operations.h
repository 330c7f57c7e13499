// Operating dob-server (docs/operations.md): the transport's limits and timeouts, overload,
// readiness, metrics, CORS, request ids. Everything here is plain data and functions that tests
// call without sockets; server/src/http_server.cc applies them to every connection and request.
//
// Conventions:
// - Overload: at most OperationsConfig::max_inflight analyses (g-lower, family and sweep
//   requests and batch lines, queued for a worker or running) at once; a request that would
//   start one more is answered 503 (a problem, `Retry-After: <retry_after_seconds>`). Beyond
//   max_connections open connections a new one is answered 503 at once and closed; beyond
//   body_budget_bytes of request bodies held across all connections, a request with a body is
//   503 before its body is read. GET /healthz, /readyz and /metrics are answered by the I/O
//   thread itself, never queued behind analyses and never refused for load.
// - Readiness: GET /readyz is 200 {"status":"ready"} while serving, 503 (a problem) from the
//   moment shutdown begins; GET /healthz stays 200 until the listener closes.
// - Metrics: GET /metrics, Prometheus text exposition format 0.0.4 (RenderPrometheus lists the
//   series). `route` is one of kRoutes or "other", so the label set is bounded whatever clients
//   send.
// - CORS: only for the origins configured (none by default): a request whose Origin is allowed
//   gets `Access-Control-Allow-Origin: <that origin>` (or `*` when "*" is configured) and
//   `Vary: Origin`; a preflight OPTIONS on a route is 204 with the allowed methods and headers.
// - Request ids: X-Request-Id from the client, sanitised (SanitizeRequestId), or a fresh random
//   one; echoed in the response header and in the JSON access-log line.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "server/handlers.h"

namespace dob {

struct OperationsConfig {
  // Analyses queued for a worker or running at once, 1…100000. Beyond: 503.
  int max_inflight = 64;
  int retry_after_seconds = 1;  // the Retry-After of a 503 for overload
  // Open connections, 1…1000000 (and at most what the process's descriptor limit allows).
  // Beyond: 503 at once, then close. Idle connections cost a socket and a few hundred bytes.
  int max_connections = 10000;
  int io_threads = 1;  // threads that own the connections (1…64); analyses run on the workers
  // Per-phase timeouts (milliseconds). header: from a request's first byte to the end of its
  // header (408, then close). idle: a kept connection with no request (closed silently).
  // body: the body must arrive within body_timeout_ms plus one second per body_min_rate bytes
  // received (a rate floor; 408, then close). write: each write of an answer must progress
  // within write_timeout_ms (else the connection is closed).
  int header_timeout_ms = 10000;
  int idle_timeout_ms = 5000;
  int body_timeout_ms = 10000;
  int body_min_rate = 16384;  // bytes per second, ≥ 1
  int write_timeout_ms = 10000;
  // Header limits (431 beyond): bytes of the request line and header fields, and fields.
  int max_header_bytes = 16384;
  int max_header_fields = 100;
  // Request bodies held at once across all connections (reserved from Content-Length before a
  // body is read, released when its request is done). Beyond: 503 with Retry-After.
  long long body_budget_bytes = 256LL << 20;
  // --allowed-hosts as given ("" = the default: the bound address and localhost, or any host
  // when bound to a wildcard address); server/http_routes.h parses it.
  std::string allowed_hosts;
  // Allowed CORS origins: exact "scheme://host[:port]" (lower-cased), or "*" for any. Empty: no
  // CORS headers at all (the default: a browser page of another origin cannot call the API).
  std::vector<std::string> cors_origins;
  // On SIGTERM: how long /readyz answers 503 while the server still serves, before the listener
  // closes and in-flight requests finish (give a load balancer time to notice). 0…600000.
  int shutdown_delay_ms = 0;
  // Requests one keep-alive connection may send before the server closes it (1…1000000).
  int keep_alive_requests = 1000;
  Status Validate() const;
};

// Applies the environment (DOB_MAX_INFLIGHT, DOB_CORS_ORIGINS as a comma list, ... : one
// DOB_<NAME> per flag), then consumes the operations flags from `args` ("--name value" or
// "--name=value"), leaving the rest in order: --max-inflight, --cors-origin (repeatable, or a
// comma list), --shutdown-delay-ms, --keep-alive-requests, --max-connections, --io-threads,
// --header-timeout-ms, --idle-timeout-ms, --body-timeout-ms, --body-min-rate,
// --write-timeout-ms, --max-header-bytes, --max-header-fields, --body-budget-bytes,
// --allowed-hosts. InvalidArgument names a bad value (an origin must be "*" or
// http(s)://host[:port]).
Status ApplyOperationsFlags(std::vector<std::string>& args, OperationsConfig& config);
std::string OperationsFlagsHelp();  // text for --help

// --- request ids ---
inline constexpr std::size_t kMaxRequestIdLength = 64;
// The usable part of a client's X-Request-Id: letters, digits and "-_.:/+=@" kept in order,
// everything else dropped, cut at kMaxRequestIdLength. "" when nothing is left.
std::string SanitizeRequestId(std::string_view header);
// 32 random hex digits (128 bits); thread-safe.
std::string NewRequestId();

// --- CORS ---
inline constexpr const char* kCorsAllowMethods = "GET, POST, OPTIONS";
inline constexpr const char* kCorsAllowHeaders = "Content-Type, X-Request-Id";
inline constexpr const char* kCorsExposeHeaders = "X-Request-Id, Retry-After";
inline constexpr int kCorsMaxAgeSeconds = 600;
// The Access-Control-Allow-Origin value for a request's Origin header: the origin itself when
// configured, "*" when "*" is, "" when the origin is not allowed (or absent).
std::string CorsAllowOrigin(const OperationsConfig& config, std::string_view origin);

// --- routes and metrics ---
inline constexpr std::array<std::string_view, 9> kRoutes = {"/v1/g-lower", "/v1/family", "/v1/batch",
                                                           "/v1/sweep",   "/healthz",   "/readyz",
                                                           "/metrics",    "/",          "/openapi.json"};
// The metrics label of a path: itself when it is one of kRoutes, else "other".
std::string_view RouteLabel(std::string_view path);

inline constexpr std::array<double, 15> kDurationBuckets = {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25,
                                                            0.5,   1,      2.5,   5,    10,    30,    60};

// The states a connection is in (dob_connections{state}).
enum class ConnectionState { kIdle, kReading, kProcessing, kWriting };
inline constexpr std::array<std::string_view, 4> kConnectionStateNames = {"idle", "reading", "processing", "writing"};
// Why a request or connection was refused for load (dob_rejected_total{reason}).
enum class RejectReason { kConnections, kAnalyses, kBodyBudget };
inline constexpr std::array<std::string_view, 3> kRejectReasonNames = {"connections", "analyses", "body_budget"};
// Which phase timed out (dob_timeouts_total{phase}).
enum class TimeoutPhase { kHeader, kBody, kWrite, kIdle };
inline constexpr std::array<std::string_view, 4> kTimeoutPhaseNames = {"header", "body", "write", "idle"};

// Gauges and counters owned by the transport, passed in when rendering.
struct ServiceGauges {
  int inflight_requests = 0;                 // requests from their first byte to their last
  std::array<int, 4> connections{};          // by ConnectionState
  long long connections_accepted = 0;        // since start
  int analyses_queued = 0;                   // waiting for a worker
  int analyses_running = 0;                  // on a worker
  std::array<long long, 3> rejected{};       // by RejectReason, since start
  std::array<long long, 4> timeouts{};       // by TimeoutPhase, since start
  long long body_bytes_reserved = 0;         // request bodies held now
  long long body_budget_bytes = 0;           // the budget (--body-budget-bytes)
  int workers = 0;                           // analysis worker threads
  bool ready = true;
};

// Request counts and durations; thread-safe (one mutex, held for a map update). Memory is
// bounded: routes × statuses seen, each a fixed-size histogram.
class ServiceMetrics {
 public:
  // `route` must outlive the metrics: a RouteLabel() result or a string literal.
  void RecordRequest(std::string_view route, int status, double seconds);
  void AddBatchLines(std::size_t results, std::size_t errors, std::size_t skipped);
  // The exposition text (HELP/TYPE lines, every series).
  std::string RenderPrometheus(const ServiceGauges& gauges) const;

 private:
  struct Histogram {
    std::array<std::uint64_t, kDurationBuckets.size()> buckets{};  // counts per bucket (not cumulative)
    std::uint64_t count = 0;
    double sum = 0;
  };
  mutable std::mutex mutex_;
  // Keyed by the route label's own storage (RouteLabel's views into kRoutes, or literals), so
  // that counting a request allocates nothing.
  std::map<std::pair<std::string_view, int>, std::uint64_t> requests_;
  std::map<std::string_view, Histogram> durations_;
  std::uint64_t batch_results_ = 0, batch_errors_ = 0, batch_skipped_ = 0;
};

inline constexpr const char* kPrometheusContentType = "text/plain; version=0.0.4; charset=utf-8";

// The process's own figures for the process_* series (Linux /proc/self; zero where unreadable).
struct ProcessStats {
  double cpu_seconds = 0;       // user + system
  long long resident_bytes = 0;
  long long virtual_bytes = 0;
  long long open_fds = 0;
  long long max_fds = 0;        // the soft RLIMIT_NOFILE
  double start_time_seconds = 0;  // since the Unix epoch
};
ProcessStats ReadProcessStats();

// GET /readyz: 200 {"status":"ready"} or 503 (a problem: shutting down).
HttpReply HandleReady(bool ready);
// GET /metrics: the service's series (RenderPrometheus), then process_* (Prometheus's
// process-collector names: process_cpu_seconds_total, process_resident_memory_bytes,
// process_virtual_memory_bytes, process_open_fds, process_max_fds, process_start_time_seconds)
// and dob_build_info{version}.
HttpReply HandleMetrics(const ServiceMetrics& metrics, const ServiceGauges& gauges);
// The 503 for a load limit, with its Retry-After header.
HttpReply OverloadReply(const OperationsConfig& config, RejectReason reason);

}  // namespace dob
