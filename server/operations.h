// Operating dob-server (README "Operations"): overload, readiness, metrics, CORS, request ids.
// Everything here is plain data and functions that tests call without sockets; the cpp-httplib
// glue that applies them to every request lives in http_ops.cc (server/detail/http_ops.h).
//
// Conventions:
// - Overload: at most OperationsConfig::max_inflight connections are admitted at once (waiting
//   for a worker thread or being served). A connection beyond that is not queued: its request is
//   answered 503 (a problem, `Retry-After: <retry_after_seconds>`, `Connection: close`) at once by a
//   thread of its own, except GET /healthz, /readyz and /metrics, which are still answered there
//   (probes and scrapes never queue behind analyses and are never refused).
// - Readiness: GET /readyz is 200 {"status":"ready"} while serving, 503 (a problem) from the
//   moment shutdown begins; GET /healthz stays 200 until the listener closes.
// - Metrics: GET /metrics, Prometheus text exposition format 0.0.4: dob_requests_total{route,
//   status}, dob_request_duration_seconds{route} (histogram, kDurationBuckets, from the request
//   line read to the last byte written, so a streamed batch counts whole), dob_inflight_requests,
//   dob_admitted_connections, dob_queued_connections, dob_rejected_connections_total,
//   dob_batch_lines_total{outcome}, dob_ready. `route` is one of kRoutes or "other", so the
//   label set is bounded whatever clients send.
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
  // Connections admitted at once (queued for a worker or being served), 1…100000. Beyond: 503.
  int max_inflight = 64;
  int retry_after_seconds = 1;  // the Retry-After of a 503 for overload
  // Allowed CORS origins: exact "scheme://host[:port]" (lower-cased), or "*" for any. Empty: no
  // CORS headers at all (the default: a browser page of another origin cannot call the API).
  std::vector<std::string> cors_origins;
  // On SIGTERM: how long /readyz answers 503 while the server still serves, before the listener
  // closes and in-flight requests finish (give a load balancer time to notice). 0…600000.
  int shutdown_delay_ms = 0;
  // Requests one keep-alive connection may send before the server closes it (1…1000000).
  // cpp-httplib's own default is 5, which makes a busy client reconnect every 5 requests; a
  // connection holds a worker thread while open, so with more connections than --threads a
  // lower value shares the workers more evenly. An idle connection is closed after 5 s.
  int keep_alive_requests = 1000;
  Status Validate() const;
};

// Applies DOB_MAX_INFLIGHT, DOB_CORS_ORIGINS (comma list), DOB_SHUTDOWN_DELAY_MS and
// DOB_KEEP_ALIVE_REQUESTS, then consumes --max-inflight N, --cors-origin O (repeatable, or a
// comma list), --shutdown-delay-ms N and --keep-alive-requests N from `args` ("--name value" or "--name=value"), leaving the rest in
// order. InvalidArgument names a bad value (an origin must be "*" or http(s)://host[:port]).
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

// Gauges owned by the transport, passed in when rendering.
struct ServiceGauges {
  int inflight_requests = 0;
  int admitted_connections = 0;
  int queued_connections = 0;
  long rejected_connections = 0;
  bool ready = true;
};

// Request counts and durations; thread-safe (one mutex, held for a map update). Memory is
// bounded: routes × statuses seen, each a fixed-size histogram.
class ServiceMetrics {
 public:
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
  std::map<std::pair<std::string, int>, std::uint64_t> requests_;
  std::map<std::string, Histogram> durations_;
  std::uint64_t batch_results_ = 0, batch_errors_ = 0, batch_skipped_ = 0;
};

inline constexpr const char* kPrometheusContentType = "text/plain; version=0.0.4; charset=utf-8";

// GET /readyz: 200 {"status":"ready"} or 503 (a problem: shutting down).
HttpReply HandleReady(bool ready);
// GET /metrics.
HttpReply HandleMetrics(const ServiceMetrics& metrics, const ServiceGauges& gauges);
// The 503 for an admitted-connection limit (its Retry-After header is the transport's job).
HttpReply OverloadReply(const OperationsConfig& config);

}  // namespace dob
