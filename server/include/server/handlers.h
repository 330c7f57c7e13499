// HTTP handlers as plain functions: decode → Analyze → encode. Tests call them without
// sockets; server_main.cc only wires them to cpp-httplib routes.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "proto/request.h"
#include "proto/response.h"
#include "server/problem.h"
#include "solvers/analyze.h"

namespace dob {

struct HttpReply {
  HttpReply(int status_code = 200, std::string type = {}, std::string text = {})
      : status(status_code), content_type(std::move(type)), body(std::move(text)) {}
  int status = 200;
  std::string content_type;  // "" for a reply without a body (204, 304)
  std::string body;
  // Header fields the route adds (Allow, Retry-After, ETag, ...); the transport adds its own
  // (Content-Length, Connection, X-Request-Id, CORS).
  std::vector<std::pair<std::string, std::string>> headers;
};

// POST /v1/batch, POST /v1/sweep and dob-analyze --batch (server/batch_handler.h): how much one
// batch may hold and how many threads analyse its lines (or a sweep's points) at once. Each line
// or point is one analysis under the usual limits and deadline (AnalysisOptions::deadline).
struct BatchLimits {
  std::size_t max_lines = 10000;      // non-blank lines of one batch (422 beyond)
  std::size_t max_bytes = 64u << 20;  // body of one batch (413 beyond); each line ≤ DecodeLimits
  int workers = 2;                    // analysis threads per batch or sweep, 1…64
  std::size_t window = 16;            // lines analysed ahead of the output (bounds memory)
  // The time limit of one whole batch or sweep request (--batch-deadline-ms), from its first
  // byte to its last: lines or points not finished by then are answered 504, each on its own.
  std::chrono::milliseconds time_limit{300000};
};

// Everything a handler needs to know about limits; one per server, read-only while serving.
struct ServiceConfig {
  DecodeLimits decode;       // body size, JSON depth, number text
  AnalysisOptions analysis;  // degree, parameters (method and deadline come from the request)
  // The time limit of one request (--deadline-ms): its Deadline is this much after its first
  // byte; a batch line's or sweep point's own analysis gets at most this much too.
  std::chrono::milliseconds time_limit{10000};
  BatchLimits batch;         // POST /v1/batch, POST /v1/sweep
  Status Validate() const;
};

// POST /v1/g-lower: decode → Analyze → encode, all under `deadline` (the request's own, from
// its first byte; 504 once it passes). `pretty` indents the JSON. The overload without a
// deadline starts one of config.time_limit now (the CLI, tests).
HttpReply HandleGLower(std::string_view body, const ServiceConfig& config, const Deadline& deadline, bool pretty = false);
HttpReply HandleGLower(std::string_view body, const ServiceConfig& config, bool pretty = false);

// The same for an already decoded request (a batch line): Analyze → encode. 200 with the
// response, or the problem of the Status (HttpStatusFor).
HttpReply HandleGLowerRequest(const GLowerRequest& request, const ServiceConfig& config, const Deadline& deadline,
                              bool pretty = false);

// The analysis options of a request under the service's limits (method, at_g0, margins,
// cross_check from the request; limits from the config) and its deadline.
AnalysisOptions AnalysisOptionsFor(const GLowerRequest& request, const ServiceConfig& config, const Deadline& deadline);

// GET /healthz.
HttpReply HandleHealth();

// A problem reply for a Status (used for 404, 413 and exceptions too).
HttpReply ProblemReply(const Status& status, int http_status);
inline HttpReply ProblemReply(const Status& status) { return ProblemReply(status, HttpStatusFor(status)); }

// The 413 for a JSON body above --max-body-bytes (config.decode.json.max_bytes); nullopt when it
// fits. The HTTP layer refuses a declared oversized body before reading it; this is the same
// limit for callers that hand a body in directly (the CLI, tests).
std::optional<HttpReply> OversizedBodyReply(std::string_view body, const ServiceConfig& config);

// CLI exit status: 0 answer, 2 invalid input or unsupported request, 3 limit or deadline,
// 1 internal fault.
int ExitCodeFor(const Status& status);

}  // namespace dob
