#include "server/detail/http_ops.h"

#include <dirent.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <chrono>
#include <cstdint>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "proto/batch.h"
#include "proto/response.h"
#include "server/batch_handler.h"

namespace dob::detail {
namespace {

// What the serving thread knows about its connection and its current request. cpp-httplib
// serves a connection, and each request on it, on one thread from start to end, so
// thread-local state is per connection / per request. AdmissionQueue resets the connection's.
constexpr int kSocketUnknown = -1, kSocketNotFound = -2;
struct ConnectionContext {
  bool reject_lane = false;  // admitted beyond max_inflight: answer 503
  bool unread_body = false;  // a refusal left the body unread: what follows is not a request
  bool answered = false;     // a response was begun on this connection (PostRouting)
  int socket = kSocketUnknown;  // its descriptor, once looked up (FindConnectionSocket)
};
struct RequestContext {
  bool active = false;
  std::chrono::steady_clock::time_point start;
  std::string id;
  std::size_t streamed_bytes = 0;  // chunked bodies (res.body stays empty)
  bool corked = false;             // TCP_CORK set for this response (PostRouting → Log)
};
thread_local ConnectionContext t_connection;
thread_local RequestContext t_request;

// One response, one TCP segment. cpp-httplib 0.11 writes a response with two send()s, the head
// and then the body; with TCP_NODELAY each leaves as a segment of its own, and the client is
// woken twice. Corking the socket from PostRouting (just before the head) to Log (just after the
// body) sends both as one: measured 4–5 % less server CPU per analysis under load. Only bodies
// written whole are corked: a streamed batch must leave line by line, and "100 Continue" is
// written before routing, uncorked.
//
// cpp-httplib does not hand its handlers the socket, so it is found once per connection among
// the process's descriptors: the TCP socket whose two ends are the request's local and remote
// addresses (exactly one: a connection is its address pair). That costs a descriptor scan, so it
// is done from a connection's second response on: a client that keeps its connection (batch
// scripts, dashboards, load) pays it once, a one-request client never.
std::string NumericHost(const sockaddr_storage& a, socklen_t length, int* port) {
  char host[NI_MAXHOST], service[NI_MAXSERV];
  if (getnameinfo(reinterpret_cast<const sockaddr*>(&a), length, host, sizeof host, service, sizeof service,
                  NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
    return "";
  }
  *port = std::atoi(service);
  return host;
}

int FindConnectionSocket(const httplib::Request& req) {
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return kSocketNotFound;
  int found = kSocketNotFound;
  const int listing = dirfd(dir);
  while (const dirent* entry = readdir(dir)) {
    char* end = nullptr;
    const long fd = std::strtol(entry->d_name, &end, 10);
    if (end == entry->d_name || *end != '\0' || fd == listing) continue;
    sockaddr_storage peer{}, local{};
    socklen_t peer_length = sizeof peer, local_length = sizeof local;
    if (getpeername(static_cast<int>(fd), reinterpret_cast<sockaddr*>(&peer), &peer_length) != 0) continue;
    if (peer.ss_family != AF_INET && peer.ss_family != AF_INET6) continue;
    if (getsockname(static_cast<int>(fd), reinterpret_cast<sockaddr*>(&local), &local_length) != 0) continue;
    int peer_port = -1, local_port = -1;
    if (NumericHost(peer, peer_length, &peer_port) != req.remote_addr || peer_port != req.remote_port) continue;
    if (NumericHost(local, local_length, &local_port) != req.local_addr || local_port != req.local_port) continue;
    found = static_cast<int>(fd);
    break;
  }
  closedir(dir);
  return found;
}

void SetCork(int socket, bool on) {
  const int value = on ? 1 : 0;
  setsockopt(socket, IPPROTO_TCP, TCP_CORK, &value, sizeof value);
}

// `threads` workers serve admitted connections in arrival order; one more thread serves the
// connections refused for overload (PreRouting answers them), so a refusal never waits behind
// an analysis. A queue of closures cannot drop a connection without leaking its socket: the
// rejection lane itself is unbounded, but each of its requests costs one header read.
class AdmissionQueue final : public httplib::TaskQueue {
 public:
  AdmissionQueue(int threads, int max_inflight, std::atomic<int>& admitted, std::atomic<int>& queued,
                 std::atomic<long>& rejected, std::atomic<int>& inflight)
      : max_inflight_(max_inflight), admitted_(admitted), queued_(queued), rejected_(rejected), inflight_(inflight) {
    for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { Run(jobs_, false); });
    rejecter_ = std::thread([this] { Run(rejects_, true); });
  }
  ~AdmissionQueue() override { shutdown(); }

  void enqueue(std::function<void()> fn) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (admitted_ >= max_inflight_) {
        ++rejected_;
        rejects_.push_back(std::move(fn));
      } else {
        ++admitted_;
        ++queued_;
        jobs_.push_back(std::move(fn));
      }
    }
    changed_.notify_all();
  }

  void shutdown() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (shut_down_) return;
      shut_down_ = true;
    }
    changed_.notify_all();
    for (auto& t : workers_) t.join();
    rejecter_.join();
  }

 private:
  void Run(std::deque<std::function<void()>>& queue, bool reject_lane) {
    for (;;) {
      std::function<void()> fn;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return shut_down_ || !queue.empty(); });
        if (queue.empty()) return;  // shut down and drained
        fn = std::move(queue.front());
        queue.pop_front();
        if (!reject_lane) --queued_;
      }
      t_connection = ConnectionContext{reject_lane, false};
      fn();  // process_and_close_socket: every request of the connection, then close
      t_connection = ConnectionContext{};
      if (t_request.active) {  // a request cpp-httplib never logged: keep the gauge true
        t_request.active = false;
        --inflight_;
      }
      t_request.corked = false;  // its socket is closed
      if (!reject_lane) --admitted_;
    }
  }

  const int max_inflight_;
  std::atomic<int>& admitted_;
  std::atomic<int>& queued_;
  std::atomic<long>& rejected_;
  std::atomic<int>& inflight_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_, rejects_;
  bool shut_down_ = false;
  std::vector<std::thread> workers_;
  std::thread rejecter_;
};

std::string JsonEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

bool HasBody(const httplib::Request& req) {
  return req.has_header("Transfer-Encoding") || req.get_header_value<std::uint64_t>("Content-Length") > 0;
}

}  // namespace

void SendReply(httplib::Response& res, const HttpReply& reply) {
  res.status = reply.status;
  res.set_content(reply.body, reply.content_type.c_str());
}

HttpOperations::HttpOperations(OperationsConfig config, bool access_log)
    : config_(std::move(config)), access_log_(access_log) {}

httplib::TaskQueue* HttpOperations::NewTaskQueue(int threads) {
  return new AdmissionQueue(threads, config_.max_inflight, admitted_, queued_, rejected_, inflight_);
}

void HttpOperations::BeginRequest(const httplib::Request& req) {
  if (!t_request.active) ++inflight_;
  t_request.active = true;
  t_request.start = std::chrono::steady_clock::now();
  t_request.id = SanitizeRequestId(req.get_header_value("X-Request-Id"));
  if (t_request.id.empty()) t_request.id = NewRequestId();
  t_request.streamed_bytes = 0;
}

httplib::Server::HandlerResponse HttpOperations::PreRouting(const httplib::Request& req, httplib::Response& res) {
  using Handled = httplib::Server::HandlerResponse;
  BeginRequest(req);
  if (t_connection.reject_lane) {
    const bool probe = req.method == "GET" && (req.path == "/healthz" || req.path == "/readyz" || req.path == "/metrics");
    if (!probe) {
      SendReply(res, OverloadReply(config_));
      res.set_header("Retry-After", std::to_string(config_.retry_after_seconds));
      res.set_header("Connection", "close");
      t_connection.unread_body = t_connection.unread_body || HasBody(req);
      return Handled::Handled;
    }
  }
  if (req.has_header("Transfer-Encoding")) {
    SendReply(res, ProblemReply(InvalidArgument("send the body with a Content-Length: chunked uploads are not accepted "
                                                "(they would bypass the body limits)"),
                                411));
    res.set_header("Connection", "close");
    t_connection.unread_body = true;
    return Handled::Handled;
  }
  return Handled::Unhandled;
}

int HttpOperations::ExpectContinue(const httplib::Request& req, httplib::Response& res, const ServiceConfig& config) {
  if (t_connection.reject_lane) {
    SendReply(res, OverloadReply(config_));
    res.set_header("Retry-After", std::to_string(config_.retry_after_seconds));
    return res.status;
  }
  const std::size_t limit = req.path == "/v1/batch" ? config.batch.max_bytes : config.decode.json.max_bytes;
  const std::uint64_t length = req.get_header_value<std::uint64_t>("Content-Length");
  if (length > limit) {
    SendReply(res, ProblemReply(LimitExceeded("the body has " + std::to_string(length) + " bytes; the limit of " + req.path +
                                              " is " + std::to_string(limit)),
                                413));
    return res.status;
  }
  return 100;
}

void HttpOperations::PostRouting(const httplib::Request& req, httplib::Response& res) {
  if (!t_request.active) {
    if (t_connection.unread_body) return;  // the rest of a refused body, not a request
    BeginRequest(req);                     // refused before routing (bad request line, ...)
  }
  res.set_header("X-Request-Id", t_request.id);
  const bool kept_connection = std::exchange(t_connection.answered, true);
  if (kept_connection && !res.body.empty()) {
    if (t_connection.socket == kSocketUnknown) t_connection.socket = FindConnectionSocket(req);
    if (t_connection.socket >= 0) {
      SetCork(t_connection.socket, true);
      t_request.corked = true;
    }
  }
  if (!config_.cors_origins.empty()) {
    const std::string allow = CorsAllowOrigin(config_, req.get_header_value("Origin"));
    if (!allow.empty()) {
      res.set_header("Access-Control-Allow-Origin", allow);
      res.set_header("Access-Control-Expose-Headers", kCorsExposeHeaders);
    }
    if (allow != "*") res.set_header("Vary", "Origin");
  }
}

void HttpOperations::Log(const httplib::Request& req, const httplib::Response& res) {
  if (t_request.corked) {  // the whole response is written: send it
    SetCork(t_connection.socket, false);
    t_request.corked = false;
  }
  if (!t_request.active) return;  // the rest of a refused body (PostRouting skipped it too)
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_request.start).count();
  const std::string_view route = RouteLabel(req.path);
  metrics_.RecordRequest(route, res.status, seconds);
  if (access_log_) {
    std::fprintf(stderr,
                 "{\"method\":\"%s\",\"path\":\"%s\",\"status\":%d,\"bytes_in\":%zu,\"bytes_out\":%zu,"
                 "\"request_id\":\"%s\",\"ms\":%.3f}\n",
                 JsonEscape(req.method).c_str(), JsonEscape(req.path).c_str(), res.status, req.body.size(),
                 res.body.size() + t_request.streamed_bytes, JsonEscape(t_request.id).c_str(), seconds * 1000);
  }
  --inflight_;
  t_request.active = false;
}

void HttpOperations::Preflight(const httplib::Request& req, httplib::Response& res) {
  if (RouteLabel(req.path) == "other") {
    res.status = 404;  // the error handler writes the problem
    return;
  }
  res.status = 204;
  res.set_header("Allow", kCorsAllowMethods);
  if (!CorsAllowOrigin(config_, req.get_header_value("Origin")).empty() &&
      req.has_header("Access-Control-Request-Method")) {
    res.set_header("Access-Control-Allow-Methods", kCorsAllowMethods);
    res.set_header("Access-Control-Allow-Headers", kCorsAllowHeaders);
    res.set_header("Access-Control-Max-Age", std::to_string(kCorsMaxAgeSeconds));
  }
}

void HttpOperations::StreamBatch(const httplib::Request& req, httplib::Response& res, const ServiceConfig& config) {
  auto lines = std::make_shared<std::vector<BatchLine>>();
  const std::string content_type = req.get_header_value("Content-Type");
  if (std::optional<HttpReply> refusal = PrepareBatch(req.body, std::string_view(content_type), config, *lines)) {
    SendReply(res, *refusal);
    return;
  }
  if (!ready_) {
    // Shutting down: cpp-httplib would not call a content provider once the listener is closed
    // (the answer would be cut off), so the batch runs here and is sent whole.
    HttpReply whole{200, kNdjsonContentType, ""};
    BatchStats stats = RunBatch(*lines, config, [&](std::string_view line) {
      whole.body.append(line).push_back('\n');
      return true;
    });
    metrics_.AddBatchLines(stats.results, stats.errors, stats.skipped);
    SendReply(res, whole);
    return;
  }
  // The lines are views into req.body, which cpp-httplib keeps alive until the response is
  // written (the provider runs inside that write, on this thread).
  res.status = 200;
  // cpp-httplib does not catch exceptions from a provider (it runs outside routing): none leaves.
  res.set_chunked_content_provider(kNdjsonContentType, [lines, &config, this](std::size_t, httplib::DataSink& sink) {
    try {
      std::string buffer;
      BatchStats stats = RunBatch(*lines, config, [&](std::string_view line) {
        if (!sink.is_writable()) return false;  // the client went away: schedule no more lines
        buffer.assign(line).push_back('\n');
        t_request.streamed_bytes += buffer.size();
        return sink.write(buffer.data(), buffer.size());
      });
      metrics_.AddBatchLines(stats.results, stats.errors, stats.skipped);
      if (stats.stopped) return false;  // cpp-httplib closes the connection
      sink.done();
      return true;
    } catch (...) {
      return false;  // the answer so far stays a truncated stream; the connection closes
    }
  });
}

ServiceGauges HttpOperations::Gauges() const {
  ServiceGauges g;
  g.inflight_requests = inflight_;
  g.admitted_connections = admitted_;
  g.queued_connections = queued_;
  g.rejected_connections = rejected_;
  g.ready = ready_;
  return g;
}

}  // namespace dob::detail
