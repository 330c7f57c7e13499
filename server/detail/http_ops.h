// Private to server/ (the layering test keeps other modules out of server/detail/): the
// cpp-httplib 0.11 glue that applies server/operations.h to every request. http_server.cc
// wires these members to the server's hooks; nothing here decides an answer on its own.
//
// How the hooks divide the work (cpp-httplib calls them on the worker thread that serves the
// connection, in this order, for every request):
//   NewTaskQueue()  the accept loop hands each connection to an AdmissionQueue: `threads`
//                   workers for at most max_inflight admitted connections; a connection beyond
//                   that goes to one rejection thread, whose requests PreRouting answers 503.
//                   cpp-httplib 0.11's TaskQueue::enqueue returns void and cannot refuse, and
//                   the connection's socket is only reachable through the request, so the
//                   refusal is an answer, not a dropped connection.
//   ExpectContinue() for a client that asks before sending its body (Expect: 100-continue, as
//                   curl does for large bodies): 413 at once when Content-Length exceeds the
//                   route's limit, 503 on the rejection thread, so the body is never sent.
//   PreRouting()    starts the request's context (id, clock, in-flight count); answers 503 on
//                   the rejection thread (Retry-After, Connection: close; probes still served)
//                   and 411 for a body without Content-Length (chunked uploads would bypass the
//                   body limits). Both leave the body unread, so the connection must close.
//   PostRouting()   X-Request-Id and CORS headers on every answer, errors included; from a
//                   connection's second answer on, corks its socket when the body is written
//                   whole (TCP_CORK: head and body leave as one segment, see http_ops.cc).
//   Log()           after the last byte: uncorks (sends the answer), metrics, the JSON
//                   access-log line, in-flight count.
// Thread safety: every member may be called from any server thread at once.
#pragma once

#include <httplib.h>

#include <atomic>

#include "server/handlers.h"
#include "server/operations.h"

namespace dob::detail {

// Writes a reply into a cpp-httplib response.
void SendReply(httplib::Response& res, const HttpReply& reply);

class HttpOperations {
 public:
  HttpOperations(OperationsConfig config, bool access_log);

  // A new AdmissionQueue (cpp-httplib owns it and calls shutdown() when the listener stops).
  httplib::TaskQueue* NewTaskQueue(int threads);
  httplib::Server::HandlerResponse PreRouting(const httplib::Request& req, httplib::Response& res);
  void PostRouting(const httplib::Request& req, httplib::Response& res);
  void Log(const httplib::Request& req, const httplib::Response& res);
  // The status for "Expect: 100-continue": 100 to go on, else the final answer written into res.
  int ExpectContinue(const httplib::Request& req, httplib::Response& res, const ServiceConfig& config);

  // OPTIONS on a route: 204 with Allow, and the preflight headers for an allowed origin; 404 for
  // an unknown path.
  void Preflight(const httplib::Request& req, httplib::Response& res);
  // POST /v1/batch: the refusal (415/413/422) or a chunked NDJSON stream fed by RunBatch; the
  // batch stops scheduling lines once the client cannot be written to. Once shutdown has begun
  // the batch is answered whole instead (cpp-httplib calls no provider after stop()); a batch
  // that starts streaming in the instant between the two can still be cut off.
  void StreamBatch(const httplib::Request& req, httplib::Response& res, const ServiceConfig& config);

  ServiceGauges Gauges() const;
  const ServiceMetrics& metrics() const { return metrics_; }
  void SetReady(bool ready) { ready_ = ready; }
  bool ready() const { return ready_; }

 private:
  void BeginRequest(const httplib::Request& req);

  OperationsConfig config_;
  bool access_log_;
  ServiceMetrics metrics_;
  std::atomic<bool> ready_{true};
  std::atomic<int> inflight_{0};   // requests between PreRouting and Log
  std::atomic<int> admitted_{0};   // connections queued or being served (AdmissionQueue)
  std::atomic<int> queued_{0};     // of those, waiting for a worker
  std::atomic<long> rejected_{0};  // connections sent to the rejection thread
};

}  // namespace dob::detail
