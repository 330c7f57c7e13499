// The HTTP transport of dob-server: an event-driven HTTP/1.1 server on Boost.Beast / Asio behind
// a small interface, so that no Asio or Beast header leaks into code that includes this one.
//
// Threads: `operations.io_threads` I/O threads (default 1; the thread calling Serve() is one of
// them) own every connection — accepting, reading, parsing, the checks at the door
// (server/http_routes.h), timeouts, writing — and answer the probes (/healthz, /readyz,
// /metrics, GET /, /openapi.json) themselves. Analyses run on a pool of `threads` workers. A
// connection costs no thread while it is idle, reading or writing; an analysis costs a worker
// only while it runs. So with 1,000 idle or slow connections open the process still has only
// its workers, its I/O threads and the caller's own.
//
// Per request (docs/operations.md): one Deadline from its first byte (base/deadline.h),
// --deadline-ms for g-lower and family, --batch-deadline-ms for batch and sweep; it is
// cancelled when the client goes away, so the analysis stops at its next check. Keep-alive and
// pipelining: requests on a connection are answered one at a time, in order. Each answer is one
// gathered write (head and body together). Limits: header bytes and fields (431), per-phase
// timeouts (408 for header and body, close for idle and write), per-route body limits checked
// against Content-Length before the body is read (413), a shared body budget and the analyses in
// flight (503 with Retry-After), open connections (503 at once, then close).
#pragma once

#include <array>
#include <memory>
#include <string>

#include "server/handlers.h"
#include "server/operations.h"

namespace dob {

struct HttpServerOptions {
  ServiceConfig service;
  // Analysis worker threads, 1…256 (--threads). They bound the analyses running at once; the
  // CPU cores bound the throughput.
  int threads = 4;
  bool access_log = true;       // one JSON line per request on stderr
  OperationsConfig operations;  // limits, timeouts, CORS, allowed hosts (server/operations.h)
};

// What the server is doing now (the gauges of GET /metrics).
struct HttpServerStats {
  int inflight_requests = 0;          // requests from their first byte to their last
  std::array<int, 4> connections{};   // by ConnectionState (idle, reading, processing, writing)
  int analyses_queued = 0;
  int analyses_running = 0;
  std::array<long long, 3> rejected{};  // by RejectReason
  long long body_bytes_reserved = 0;
  bool ready = true;                  // false once BeginShutdown() or Stop() was called
  int open_connections() const { return connections[0] + connections[1] + connections[2] + connections[3]; }
};

class HttpServer final {
 public:
  explicit HttpServer(HttpServerOptions options);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds host:port and starts listening; port 0 picks a free port. Returns the bound port.
  // InvalidArgument for a bad --allowed-hosts or an address that cannot be bound.
  StatusOr<int> Bind(const std::string& host, int port);
  // Serves until Stop(); returns false if the listener failed.
  bool Serve();
  // From now on GET /readyz answers 503; everything else is still served. Safe from any thread.
  void BeginShutdown();
  // BeginShutdown(), then stops accepting and closes idle connections; requests already begun
  // (reading, queued, running, writing; a batch to its end unless its client leaves) finish,
  // and Serve() returns after them. Safe from any thread.
  void Stop();
  HttpServerStats Stats() const;  // safe from any thread
  bool WaitUntilRunning(int timeout_ms) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dob
