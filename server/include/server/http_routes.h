// The door of dob-server: the route table and every check a request passes before its body is
// read or any analysis starts (docs/api.md "Checks at the door"). Plain data and functions that tests
// and the raw-HTTP fuzz harness call without sockets; server/src/http_server.cc applies them.
//
// Conventions:
// - A request is described by its head (RequestHead): the request line and the few fields the
//   service reads. Field names are matched case-insensitively, values kept as sent.
// - Checks run in one order, each once (CheckRequestHead): version, Host (421), route (404),
//   method (405 with Allow; OPTIONS is answered here), upload framing (411 for
//   Transfer-Encoding, 417 for an Expect other than 100-continue), media type (415), declared
//   size against the route's limit (413). Admission (503: analyses in flight, the shared body
//   budget) is the transport's, since only it knows the load.
// - Every refusal is an RFC 9457 problem whose `type` names the kind of error
//   (urn:dob-robust:problem:not-found, method-not-allowed, ...; see ProblemKind).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/handlers.h"
#include "server/operations.h"

namespace dob {

// What the transport read of a request before its body.
struct RequestHead {
  std::string method;  // as sent ("POST", "GET", ...)
  std::string target;  // as sent, path and query
  int version = 11;    // 10 for HTTP/1.0, 11 for HTTP/1.1
  // The fields the service reads; empty when absent. A repeated field keeps its first value,
  // except Content-Length and Host, which a second time make the request malformed.
  std::string host, content_type, origin, request_id, if_none_match, expect, transfer_encoding;
  std::string access_control_request_method;
  std::optional<std::uint64_t> content_length;
  bool has_host = false;
  bool keep_alive = true;  // HTTP/1.1 without "Connection: close", or 1.0 with keep-alive
  int fields = 0;          // header fields counted

  std::string_view path() const;   // the target up to '?'
  std::string_view query() const;  // after '?', "" when none
  bool HasQueryFlag(std::string_view name) const;  // "?pretty", "?a&pretty=1"
};

enum class RouteId { kGLower, kFamily, kWindow, kBatch, kSweep, kHealthz, kReadyz, kMetrics, kDashboard, kOpenApi };

// How a route's requests are served.
enum class RouteKind {
  kProbe,     // answered by the I/O thread at once (/healthz, /readyz, /metrics, GET /, /openapi.json)
  kAnalysis,  // one analysis on the worker pool (g-lower, family, window, sweep)
  kBatch,     // NDJSON lines on the worker pool, streamed back (batch)
};

struct Route {
  RouteId id;
  std::string_view path;
  std::string_view method;   // "POST" or "GET" (GET routes also take HEAD)
  RouteKind kind;
  std::string_view summary;  // for the 404 problem's list
};

inline constexpr std::array<Route, 10> kRouteTable = {{
    {RouteId::kGLower, "/v1/g-lower", "POST", RouteKind::kAnalysis, "robustly stable g0 of a DOb loop"},
    {RouteId::kFamily, "/v1/family", "POST", RouteKind::kAnalysis, "robust stability of a polynomial family"},
    {RouteId::kWindow, "/v1/window", "POST", RouteKind::kAnalysis, "the bandwidth window: g0 that meet every constraint"},
    {RouteId::kBatch, "/v1/batch", "POST", RouteKind::kBatch, "NDJSON g-lower requests, streamed answers"},
    {RouteId::kSweep, "/v1/sweep", "POST", RouteKind::kAnalysis, "one g-lower request at many values"},
    {RouteId::kHealthz, "/healthz", "GET", RouteKind::kProbe, "liveness"},
    {RouteId::kReadyz, "/readyz", "GET", RouteKind::kProbe, "readiness"},
    {RouteId::kMetrics, "/metrics", "GET", RouteKind::kProbe, "Prometheus metrics"},
    {RouteId::kDashboard, "/", "GET", RouteKind::kProbe, "the dashboard"},
    {RouteId::kOpenApi, "/openapi.json", "GET", RouteKind::kProbe, "the OpenAPI document"},
}};

// The route of a path, nullptr when none.
const Route* FindRoute(std::string_view path);

// The kinds of problem the transport answers, with their HTTP status and type slug.
enum class ProblemKind {
  kBadRequest,            // 400 bad-request: malformed request line, header or framing
  kNotFound,              // 404 not-found
  kMethodNotAllowed,      // 405 method-not-allowed (with Allow)
  kRequestTimeout,        // 408 request-timeout
  kLengthRequired,        // 411 length-required
  kPayloadTooLarge,       // 413 payload-too-large
  kUnsupportedMediaType,  // 415 unsupported-media-type
  kExpectationFailed,     // 417 expectation-failed
  kMisdirected,           // 421 misdirected-request (Host not allowed)
  kHeaderTooLarge,        // 431 header-fields-too-large
  kUnavailable,           // 503 unavailable (with Retry-After)
  kVersionNotSupported,   // 505 http-version-not-supported
};
int HttpStatusOf(ProblemKind kind);
// The problem reply for a transport refusal: type urn:dob-robust:problem:<slug>, the title
// of the HTTP status, `detail`.
HttpReply TransportProblem(ProblemKind kind, const std::string& detail);

// Which hosts a request may name in its Host header (DNS rebinding: a page of evil.example
// whose name is made to resolve to 127.0.0.1 would otherwise reach a local server).
struct AllowedHosts {
  bool any = false;                // bound to a wildcard address, or "*" given
  std::vector<std::string> names;  // lower-case host names or addresses, without port
};
// The default for a server bound to `bind_address`: any host for a wildcard address ("0.0.0.0",
// "::", ""), otherwise the address itself and "localhost".
AllowedHosts DefaultAllowedHosts(const std::string& bind_address);
// Parses --allowed-hosts: a comma list of host names or addresses ("*" for any), ports ignored.
// InvalidArgument for an empty or malformed entry.
StatusOr<AllowedHosts> ParseAllowedHosts(std::string_view list);
// True when the Host header's value (host[:port], an IPv6 literal in brackets) names an allowed
// host. An empty value is not allowed.
bool HostAllowed(const AllowedHosts& allowed, std::string_view host_header);

// What the door needs to know besides the head.
struct DoorConfig {
  const ServiceConfig* service = nullptr;      // body limits
  const OperationsConfig* operations = nullptr;  // CORS
  AllowedHosts hosts;
};

// The outcome of the door for one head: either a refusal (answer it, then close the connection
// when `close`, since its body was not read) or the route, with the body limit that applies.
struct DoorDecision {
  std::optional<HttpReply> refusal;
  bool close = false;             // the refusal leaves the body unread: close after it
  const Route* route = nullptr;   // set when admitted
  bool head_only = false;         // a HEAD request: answer without the body
  std::size_t body_limit = 0;     // bytes the body may have (Content-Length already checked)
  bool expect_continue = false;   // send "100 Continue" before reading the body
};

// The checks described at the top of this header, in that order. Cost: a few string
// comparisons. An OPTIONS request on a route is answered here (204 with Allow and, for an
// allowed origin, the CORS preflight headers), as a "refusal" that keeps the connection.
DoorDecision CheckRequestHead(const RequestHead& head, const DoorConfig& config);

// The 404 problem: lists every route.
HttpReply NotFoundReply(const RequestHead& head);

}  // namespace dob
