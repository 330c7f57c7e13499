#include "server/http_server.h"

#include <malloc.h>
#include <sys/resource.h>

#include <boost/asio/bind_executor.hpp>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http/chunk_encode.hpp>
#include <boost/beast/http/empty_body.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/write.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_set>
#include <vector>

#include "proto/batch.h"
#include "proto/response.h"
#include "server/batch_handler.h"
#include "detail/request_parser.h"
#include "server/family_handler.h"
#include "server/window_handler.h"
#include "server/http_routes.h"
#include "server/static_handler.h"
#include "server/sweep_handler.h"

// gperftools' tcmalloc (linked into the binaries, not the tests) keeps freed pages; this returns
// them to the system after a large body. Weak: absent with glibc's malloc (see UseMmapForLargeBodies).
extern "C" void MallocExtension_ReleaseFreeMemory(void) __attribute__((weak));

namespace dob {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = net::ip::tcp;
using Clock = std::chrono::steady_clock;
using error_code = boost::system::error_code;

constexpr std::size_t kReadChunk = 16 << 10;        // bytes asked of one read
constexpr std::size_t kLargeBody = 1 << 20;         // bodies above this are returned to the system
constexpr auto kLingerTime = std::chrono::seconds(2);  // reading after our last answer, before close
// A connection refused for the cap has sent next to nothing: a short linger, so that a flood of
// them cannot hold descriptors for long.
constexpr auto kRefusedLingerTime = std::chrono::milliseconds(200);

void ReleaseLargeBody(std::string& body) {
  const bool large = body.capacity() > kLargeBody;
  std::string().swap(body);
  if (large && MallocExtension_ReleaseFreeMemory) MallocExtension_ReleaseFreeMemory();
}

// glibc's malloc raises its mmap threshold to the size of each mmapped block freed (up to 32 MiB),
// so a second large body would come from an arena and stay resident after free (malloc_trim
// does not shrink a thread arena's top). A fixed threshold keeps every large body mmapped, so
// freeing it unmaps it. (tcmalloc ignores mallopt.)
void UseMmapForLargeBodies() { mallopt(M_MMAP_THRESHOLD, static_cast<int>(kLargeBody)); }

std::string JsonEscape(std::string_view s) {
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

class Connection;

// What every connection shares: options, the door, the worker pool, counters.
struct Shared {
  explicit Shared(HttpServerOptions o) : options(std::move(o)) {}
  HttpServerOptions options;
  DoorConfig door;
  // One I/O thread (the default): Asio may then queue the completions that thread posts itself
  // without its lock, and wakes no other thread for them. Workers' posts still lock.
  net::io_context ioc{options.operations.io_threads == 1 ? 1 : std::max(2, options.operations.io_threads)};
  tcp::acceptor acceptor{ioc};
  std::unique_ptr<net::thread_pool> workers;
  std::string bound_host;
  ServiceMetrics metrics;

  std::array<std::atomic<int>, 4> by_state{};
  std::atomic<long long> accepted{0};
  std::array<std::atomic<long long>, 3> rejected{};
  std::array<std::atomic<long long>, 4> timeouts{};
  std::atomic<int> inflight_requests{0};
  std::atomic<int> analyses_queued{0};
  std::atomic<int> analyses_running{0};
  std::atomic<int> admitted_connections{0};  // counted against max_connections
  std::atomic<long long> body_reserved{0};
  std::atomic<bool> ready{true};
  std::atomic<bool> stopping{false};
  std::atomic<bool> running{false};

  std::mutex registry_mutex;
  std::unordered_set<Connection*> registry;

  ServiceGauges Gauges() const {
    ServiceGauges g;
    g.inflight_requests = inflight_requests;
    for (std::size_t i = 0; i < by_state.size(); ++i) g.connections[i] = by_state[i];
    g.connections_accepted = accepted;
    g.analyses_queued = analyses_queued;
    g.analyses_running = analyses_running;
    for (std::size_t i = 0; i < rejected.size(); ++i) g.rejected[i] = rejected[i];
    for (std::size_t i = 0; i < timeouts.size(); ++i) g.timeouts[i] = timeouts[i];
    g.body_bytes_reserved = body_reserved;
    g.body_budget_bytes = options.operations.body_budget_bytes;
    g.workers = options.threads;
    g.ready = ready;
    return g;
  }
  bool Reserve(long long bytes) {
    long long now = body_reserved.load();
    do {
      if (now + bytes > options.operations.body_budget_bytes) return false;
    } while (!body_reserved.compare_exchange_weak(now, now + bytes));
    return true;
  }
};

// Work computed on the worker pool for one request, item by item, handed back to the
// connection's strand in index order: a batch's lines or a sweep's points. At most `parallel`
// items run at once and at most `window` are started ahead of the next one to emit.
struct FanOut {
  std::size_t count = 0;
  int parallel = 1;
  std::size_t window = 1;
  std::function<std::string(std::size_t)> work;  // on a worker; must not throw
  std::size_t next_start = 0, next_emit = 0;
  int running = 0;
  std::map<std::size_t, std::string> done;  // finished, not yet emitted
  std::atomic<bool> stopped{false};         // the client left: start nothing more (read by workers)
};

// A streamed POST /v1/batch.
struct BatchRun {
  std::vector<BatchLine> lines;  // views into the connection's body
  std::size_t results = 0, errors = 0;
  bool writing = false;
  bool head_written = false;
  std::string chunk;  // the lines being written
  http::response<http::empty_body> head;
  std::optional<http::response_serializer<http::empty_body>> serializer;
  std::size_t bytes_out = 0;
};

// A POST /v1/sweep.
struct SweepRun {
  SweepRequest sweep;
  std::vector<std::string> points;
  bool pretty = false;
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(tcp::socket socket, Shared& shared, bool admitted)
      : socket_(std::move(socket)),
        shared_(shared),
        timer_(socket_.get_executor()),
        in_(static_cast<std::size_t>(shared.options.operations.max_header_bytes) + (64 << 10)),
        admitted_(admitted) {}

  ~Connection() {
    if (admitted_) --shared_.admitted_connections;
  }

  void Start() {
    {
      std::lock_guard<std::mutex> lock(shared_.registry_mutex);
      shared_.registry.insert(this);
    }
    registered_ = true;
    EnterState(ConnectionState::kIdle);
    if (!admitted_) {  // beyond --max-connections: answer at once, read nothing
      ++shared_.rejected[static_cast<int>(RejectReason::kConnections)];
      StartRequest();
      head_.version = 11;
      route_label_ = "other";
      Respond(OverloadReply(shared_.options.operations, RejectReason::kConnections), true);
      return;
    }
    ArmTimer(Clock::now() + Ms(shared_.options.operations.idle_timeout_ms), Phase::kIdle);
    ReadMore();
  }

  net::any_io_executor executor() { return socket_.get_executor(); }

  // Stop(): an idle connection closes now; one with a request begun answers it, then closes.
  void OnStop() {
    close_after_ = true;
    if (!request_active_ && !closed_) Close();
  }

 private:
  enum class Phase { kNone, kIdle, kHeader, kBody, kWrite, kLinger };

  static std::chrono::milliseconds Ms(int ms) { return std::chrono::milliseconds(ms); }
  const OperationsConfig& ops() const { return shared_.options.operations; }
  const ServiceConfig& service() const { return shared_.options.service; }

  void EnterState(ConnectionState s) {
    if (state_counted_) --shared_.by_state[static_cast<int>(state_)];
    state_ = s;
    state_counted_ = true;
    ++shared_.by_state[static_cast<int>(state_)];
  }

  // --- timers: one per connection, lazily re-armed ---
  // Each phase sets its own deadline. The timer is reset only when the new deadline comes before
  // the pending wait's expiry; a wait that fires early re-arms for the phase's deadline, and a
  // cancelled phase just leaves the wait to find nothing to do. Phases mostly move deadlines
  // later (idle 5 s → header 10 s → write 10 s), so a request costs one timer reset, not four
  // resets and cancellations.
  void ArmTimer(Clock::time_point at, Phase phase) {
    phase_ = phase;
    phase_deadline_ = at;
    if (timer_waiting_ && timer_expiry_ <= at) return;
    timer_waiting_ = true;
    timer_expiry_ = at;
    const unsigned generation = ++timer_generation_;
    timer_.expires_at(at);  // a pending wait completes with operation_aborted, its generation stale
    timer_.async_wait([self = shared_from_this(), generation](const error_code& ec) {
      if (generation != self->timer_generation_) return;
      self->timer_waiting_ = false;
      if (ec || self->closed_ || self->phase_ == Phase::kNone) return;
      if (Clock::now() < self->phase_deadline_) return self->ArmTimer(self->phase_deadline_, self->phase_);
      self->OnTimer();
    });
  }
  void CancelTimer() { phase_ = Phase::kNone; }
  void OnTimer() {
    if (closed_) return;
    const Phase phase = phase_;
    phase_ = Phase::kNone;
    switch (phase) {
      case Phase::kIdle:
        ++shared_.timeouts[static_cast<int>(TimeoutPhase::kIdle)];
        Close();
        break;
      case Phase::kHeader:
        ++shared_.timeouts[static_cast<int>(TimeoutPhase::kHeader)];
        Respond(TransportProblem(ProblemKind::kRequestTimeout,
                                 "the request's header did not arrive within " +
                                     std::to_string(ops().header_timeout_ms) + " ms (--header-timeout-ms)"),
                true);
        break;
      case Phase::kBody: {
        ++shared_.timeouts[static_cast<int>(TimeoutPhase::kBody)];
        const bool deadline = deadline_.expired();
        Respond(TransportProblem(ProblemKind::kRequestTimeout,
                                 deadline ? "the request's deadline passed while its body was being read"
                                          : "the body arrived more slowly than the rate floor (--body-timeout-ms, "
                                            "--body-min-rate)"),
                true);
        break;
      }
      case Phase::kWrite:
        ++shared_.timeouts[static_cast<int>(TimeoutPhase::kWrite)];
        Abort();
        break;
      case Phase::kLinger:
      case Phase::kNone: Abort(); break;
    }
  }

  // --- reading ---
  // Reads go to a buffer of their own and are then appended to in_: Parse() consumes in_ while a
  // read is pending (the watch for the peer leaving), and a flat_buffer's prepared region moves
  // when it is emptied.
  void ReadMore() {
    if (read_pending_ || closed_ || read_closed_) return;
    const std::size_t room = lingering_ ? kReadChunk : in_.max_size() - in_.size();
    if (room == 0) return;  // a pipelined request fills the buffer: parsed once this one is done
    read_pending_ = true;
    socket_.async_read_some(net::buffer(read_buffer_.data(), std::min(read_buffer_.size(), room)),
                            [self = shared_from_this()](const error_code& ec, std::size_t n) { self->OnRead(ec, n); });
  }

  void OnRead(const error_code& ec, std::size_t n) {
    read_pending_ = false;
    if (closed_) return;
    if (ec) {
      read_closed_ = true;
      if (lingering_) return Abort();
      PeerGone();
      return;
    }
    if (lingering_) return ReadMore();  // after our last answer: discard until the peer closes
    net::buffer_copy(in_.prepare(n), net::buffer(read_buffer_.data(), n));
    in_.commit(n);
    if (state_ == ConnectionState::kIdle || state_ == ConnectionState::kReading) {
      Parse();
    } else {
      ReadMore();  // processing or writing: keep the pipelined bytes, watch for the peer leaving
    }
  }

  // The peer closed or reset: cancel whatever runs for it; close once nothing runs.
  void PeerGone() {
    peer_gone_ = true;
    if (cancelled_) cancelled_->store(true);
    if (fan_) fan_->stopped = true;
    if (state_ == ConnectionState::kIdle || state_ == ConnectionState::kReading) {
      if (request_active_) FinishAbandoned(499);
      Close();
    }
    // Processing or writing: the worker's answer (or the write's failure) closes it.
  }

  void StartRequest() {
    request_active_ = true;
    first_byte_ = Clock::now();
    ++shared_.inflight_requests;
    head_checked_ = false;
    route_ = nullptr;
    route_label_ = "other";
    request_id_.clear();
    bytes_in_ = 0;
    reserved_ = 0;
    status_ = 0;
    cancelled_.reset();
    parser_.emplace(static_cast<std::size_t>(ops().max_header_bytes), ops().max_header_fields);
    EnterState(ConnectionState::kReading);
    ArmTimer(first_byte_ + Ms(ops().header_timeout_ms), Phase::kHeader);
  }

  void Parse() {
    for (;;) {
      if (in_.size() == 0) return ReadMore();
      if (!request_active_) StartRequest();
      error_code ec;
      const std::size_t used = parser_->put(in_.data(), ec);
      if (ec && ec != http::error::need_more) {
        head_ = std::move(parser_->head());
        const std::string_view unparsed(static_cast<const char*>(in_.data().data()), in_.size());
        return Respond(detail::ParseErrorReply(*parser_, ec, static_cast<std::size_t>(ops().max_header_bytes),
                                               ops().max_header_fields, unparsed),
                       true);
      }
      in_.consume(used);
      if (phase_ == Phase::kBody) body_received_ += used;
      if (ec == http::error::need_more) return ReadMore();
      if (!head_checked_ && parser_->is_header_done()) {
        head_checked_ = true;
        if (!OnHead()) return;
      }
      if (parser_->is_done()) return OnRequestRead();
      if (phase_ == Phase::kBody) ArmBodyTimer();
    }
  }

  // The head is complete: the door, admission, the body's reservation. False when answered.
  bool OnHead() {
    head_ = std::move(parser_->head());
    request_id_ = SanitizeRequestId(head_.request_id);
    if (request_id_.empty()) request_id_ = NewRequestId();
    route_label_ = RouteLabel(head_.path());
    DoorDecision d = CheckRequestHead(head_, shared_.door);
    if (d.refusal) {
      Respond(std::move(*d.refusal), d.close || !head_.keep_alive);
      return false;
    }
    route_ = d.route;
    head_only_ = d.head_only;
    pretty_ = head_.HasQueryFlag("pretty");
    const bool has_body = head_.content_length.value_or(0) > 0;
    const bool long_running = route_->kind == RouteKind::kBatch || route_->id == RouteId::kSweep;
    deadline_budget_ = long_running ? service().batch.time_limit : service().time_limit;
    if (route_->kind != RouteKind::kProbe) {
      cancelled_ = std::make_shared<std::atomic<bool>>(false);
      deadline_ = Deadline::At(first_byte_ + deadline_budget_, cancelled_);
      if (shared_.analyses_queued + shared_.analyses_running >= ops().max_inflight) {
        ++shared_.rejected[static_cast<int>(RejectReason::kAnalyses)];
        Respond(OverloadReply(ops(), RejectReason::kAnalyses), has_body || !head_.keep_alive);
        return false;
      }
    } else {
      deadline_ = Deadline::At(first_byte_ + deadline_budget_);
    }
    if (has_body) {
      const long long length = static_cast<long long>(*head_.content_length);
      if (!shared_.Reserve(length)) {
        ++shared_.rejected[static_cast<int>(RejectReason::kBodyBudget)];
        Respond(OverloadReply(ops(), RejectReason::kBodyBudget), true);
        return false;
      }
      reserved_ = length;
      parser_->body().reserve(static_cast<std::size_t>(length));
      body_start_ = Clock::now();
      body_received_ = 0;
      phase_ = Phase::kBody;
      if (d.expect_continue) SendContinue();
      ArmBodyTimer();
    } else {
      CancelTimer();
    }
    return true;
  }

  void ArmBodyTimer() {
    const auto allowance = Ms(ops().body_timeout_ms) +
                           std::chrono::milliseconds(static_cast<long long>(body_received_) * 1000 / ops().body_min_rate);
    const Clock::time_point floor = body_start_ + allowance;
    ArmTimer(std::min(floor, deadline_.at()), Phase::kBody);
  }

  // "100 Continue" for a client that waits for it before its body (curl does above 1 MiB).
  void SendContinue() {
    static const std::string kContinue = "HTTP/1.1 100 Continue\r\n\r\n";
    net::async_write(socket_, net::buffer(kContinue), [self = shared_from_this()](const error_code& ec, std::size_t) {
      if (ec) self->PeerGone();
    });
  }

  // --- the request is read: answer it ---
  void OnRequestRead() {
    CancelTimer();
    bytes_in_ = parser_->body().size();
    if (route_->kind == RouteKind::kProbe) {
      ReleaseLargeBody(parser_->body());
      return Respond(ProbeReply(), false);
    }
    EnterState(ConnectionState::kProcessing);
    ReadMore();  // watch for the peer leaving while the work runs
    if (route_->kind == RouteKind::kBatch) return StartBatch();
    if (route_->id == RouteId::kSweep) return StartSweep();
    RunOnWorker(
        [body = std::move(parser_->body()), config = &service(), deadline = deadline_, pretty = pretty_,
         id = route_->id]() mutable {
          HttpReply reply = id == RouteId::kFamily   ? HandleFamily(body, *config, deadline, pretty)
                            : id == RouteId::kWindow ? HandleWindow(body, *config, deadline, pretty)
                                                     : HandleGLower(body, *config, deadline, pretty);
          ReleaseLargeBody(body);
          return reply;
        },
        [](Connection& self, HttpReply&& reply) { self.Respond(std::move(reply), false); });
  }

  HttpReply ProbeReply() {
    switch (route_->id) {
      case RouteId::kHealthz: return HandleHealth();
      case RouteId::kReadyz: return HandleReady(shared_.ready && !shared_.stopping);
      case RouteId::kMetrics: return HandleMetrics(shared_.metrics, shared_.Gauges());
      case RouteId::kDashboard:
      case RouteId::kOpenApi: {
        StaticReply s = route_->id == RouteId::kDashboard ? HandleDashboard(head_.if_none_match)
                                                           : HandleOpenApi(head_.if_none_match);
        HttpReply reply = std::move(s);
        reply.headers.emplace_back("Cache-Control", s.cache_control);
        reply.headers.emplace_back("ETag", s.etag);
        if (route_->id == RouteId::kDashboard) {
          for (const auto& [name, value] : DashboardSecurityHeaders()) reply.headers.emplace_back(name, value);
        }
        return reply;
      }
      default: return NotFoundReply(head_);
    }
  }

  // Runs `work` on a worker (counted as one analysis, queued then running) and `then` with its
  // result back on this connection's strand. An exception from `work` becomes a 500 problem.
  template <class Work, class Then>
  void RunOnWorker(Work&& work, Then&& then) {
    ++shared_.analyses_queued;
    net::post(*shared_.workers, [self = shared_from_this(), work = std::forward<Work>(work),
                                 then = std::forward<Then>(then), guard = net::make_work_guard(shared_.ioc)]() mutable {
      --self->shared_.analyses_queued;
      ++self->shared_.analyses_running;
      std::optional<decltype(work())> result;
      try {
        result.emplace(work());
      } catch (const std::exception& e) {
        self->shared_.analyses_running--;
        net::post(self->socket_.get_executor(), [self, what = std::string(e.what())] {
          self->Respond(ProblemReply(InternalError("internal fault: " + what), 500), false);
        });
        return;
      } catch (...) {
        self->shared_.analyses_running--;
        net::post(self->socket_.get_executor(),
                  [self] { self->Respond(ProblemReply(InternalError("internal fault"), 500), false); });
        return;
      }
      --self->shared_.analyses_running;
      net::post(self->socket_.get_executor(), [self, then = std::move(then), r = std::move(*result)]() mutable {
        then(*self, std::move(r));
      });
    });
  }

  // --- fan-out: batch lines, sweep points ---
  void PumpFanOut() {
    FanOut& f = *fan_;
    while (!f.stopped && f.running < f.parallel && f.next_start < f.count && f.next_start - f.next_emit < f.window) {
      const std::size_t i = f.next_start++;
      ++f.running;
      ++shared_.analyses_queued;
      // The FanOut outlives its items: it is released only once none is running.
      net::post(*shared_.workers, [self = shared_from_this(), fan = &f, i, guard = net::make_work_guard(shared_.ioc)] {
        --self->shared_.analyses_queued;
        ++self->shared_.analyses_running;
        std::string out = fan->stopped ? std::string() : fan->work(i);
        --self->shared_.analyses_running;
        net::post(self->socket_.get_executor(), [self, i, out = std::move(out)]() mutable {
          self->OnItemDone(i, std::move(out));
        });
      });
    }
  }

  void OnItemDone(std::size_t i, std::string&& out) {
    FanOut& f = *fan_;
    --f.running;
    if (!f.stopped) f.done.emplace(i, std::move(out));
    if (batch_) {
      FlushBatch();
    } else {
      while (!f.done.empty() && f.done.begin()->first == f.next_emit) {
        sweep_->points.push_back(std::move(f.done.begin()->second));
        f.done.erase(f.done.begin());
        ++f.next_emit;
      }
    }
    PumpFanOut();
    MaybeFinishFanOut();
  }

  void MaybeFinishFanOut() {
    FanOut& f = *fan_;
    if (f.running > 0 || (batch_ && batch_->writing)) return;
    if (f.stopped) {  // the client left
      if (batch_) {
        shared_.metrics.AddBatchLines(batch_->results, batch_->errors, f.count - f.next_emit);
      }
      FinishAbandoned(batch_ ? 200 : 499);
      Close();
      return;
    }
    if (f.next_emit < f.count) return;
    if (batch_) return EndBatch();
    // A sweep: every point is done.
    const double elapsed_ms = std::chrono::duration<double, std::milli>(Clock::now() - first_byte_).count();
    HttpReply reply(200, kJsonContentType, EncodeSweep(sweep_->sweep, sweep_->points, elapsed_ms, sweep_->pretty ? 2 : -1));
    sweep_.reset();
    fan_.reset();
    Respond(std::move(reply), false);
  }

  void StartSweep() {
    RunOnWorker(
        [body = std::move(parser_->body()), config = &service()]() mutable {
          StatusOr<SweepRequest> sweep = DecodeSweepRequest(body, config->decode);
          ReleaseLargeBody(body);
          return sweep;
        },
        [](Connection& self, StatusOr<SweepRequest>&& sweep) {
          if (!sweep.ok()) return self.Respond(ProblemReply(sweep.status()), false);
          if (self.peer_gone_) {
            self.FinishAbandoned(499);
            return self.Close();
          }
          self.sweep_ = std::make_unique<SweepRun>();
          self.sweep_->sweep = std::move(*sweep);
          self.sweep_->pretty = self.pretty_;
          self.sweep_->points.reserve(self.sweep_->sweep.values.size());
          self.fan_ = std::make_unique<FanOut>();
          FanOut& f = *self.fan_;
          f.count = self.sweep_->sweep.values.size();
          f.parallel = self.service().batch.workers;
          f.window = static_cast<std::size_t>(f.parallel);
          f.work = [sweep = self.sweep_.get(), config = &self.service(), deadline = self.deadline_](std::size_t i) {
            return AnswerSweepPoint(sweep->sweep, sweep->sweep.values[i], *config, deadline.Within(config->time_limit));
          };
          self.PumpFanOut();
          self.MaybeFinishFanOut();
        });
  }

  void StartBatch() {
    batch_body_ = std::move(parser_->body());
    batch_ = std::make_unique<BatchRun>();
    if (std::optional<HttpReply> refusal = PrepareBatch(batch_body_, std::nullopt, service(), batch_->lines)) {
      batch_.reset();
      ReleaseLargeBody(batch_body_);
      return Respond(std::move(*refusal), false);
    }
    fan_ = std::make_unique<FanOut>();
    FanOut& f = *fan_;
    f.count = batch_->lines.size();
    f.parallel = service().batch.workers;
    f.window = std::max<std::size_t>(service().batch.window, static_cast<std::size_t>(f.parallel));
    f.work = [lines = &batch_->lines, config = &service(), deadline = deadline_](std::size_t i) {
      return AnswerBatchLine((*lines)[i], *config, deadline.Within(config->time_limit));
    };
    // The head goes first (chunked); lines follow as they are done, in order.
    BatchRun& b = *batch_;
    b.head.version(head_.version);
    b.head.result(http::status::ok);
    b.head.set(http::field::content_type, kNdjsonContentType);
    b.head.set("X-Accel-Buffering", "no");  // a proxy (nginx) passes the lines on as they come
    AddCommonHeaders([&b](std::string_view name, std::string_view value) {
      b.head.set(beast::string_view(name.data(), name.size()), beast::string_view(value.data(), value.size()));
    });
    b.head.chunked(true);
    b.head.keep_alive(!ShouldClose(false));
    b.serializer.emplace(b.head);
    b.writing = true;
    status_ = 200;
    EnterState(ConnectionState::kWriting);
    ArmTimer(Clock::now() + Ms(ops().write_timeout_ms), Phase::kWrite);
    http::async_write_header(socket_, *b.serializer, [self = shared_from_this()](const error_code& ec, std::size_t) {
      self->CancelTimer();
      self->batch_->writing = false;
      self->batch_->head_written = true;
      if (ec) {
        self->PeerGone();
        self->fan_->stopped = true;
      }
      self->FlushBatch();
      self->PumpFanOut();
      self->MaybeFinishFanOut();
    });
    PumpFanOut();
  }

  // Writes the lines done in order since the last write, as one chunk.
  void FlushBatch() {
    BatchRun& b = *batch_;
    FanOut& f = *fan_;
    if (b.writing || !b.head_written || f.stopped) return;
    b.chunk.clear();
    while (!f.done.empty() && f.done.begin()->first == f.next_emit) {
      const std::string& line = f.done.begin()->second;
      ++(IsBatchErrorLine(line) ? b.errors : b.results);
      b.chunk.append(line).push_back('\n');
      f.done.erase(f.done.begin());
      ++f.next_emit;
    }
    if (b.chunk.empty()) return;
    b.writing = true;
    b.bytes_out += b.chunk.size();
    ArmTimer(Clock::now() + Ms(ops().write_timeout_ms), Phase::kWrite);
    net::async_write(socket_, http::make_chunk(net::buffer(b.chunk)),
                     [self = shared_from_this()](const error_code& ec, std::size_t) {
                       self->CancelTimer();
                       self->batch_->writing = false;
                       if (ec) {
                         self->peer_gone_ = true;
                         self->fan_->stopped = true;
                         if (self->cancelled_) self->cancelled_->store(true);
                       }
                       self->FlushBatch();
                       self->PumpFanOut();
                       self->MaybeFinishFanOut();
                     });
  }

  void EndBatch() {
    batch_->writing = true;
    ArmTimer(Clock::now() + Ms(ops().write_timeout_ms), Phase::kWrite);
    net::async_write(socket_, http::make_chunk_last(), [self = shared_from_this()](const error_code& ec, std::size_t) {
      self->CancelTimer();
      BatchRun& b = *self->batch_;
      self->shared_.metrics.AddBatchLines(b.results, b.errors, 0);
      const bool close = ec || self->ShouldClose(false);
      self->FinishRequest(200, b.bytes_out);
      self->batch_.reset();
      self->fan_.reset();
      ReleaseLargeBody(self->batch_body_);
      if (close) return self->LingeringClose();
      self->NextRequest();
    });
  }

  // --- writing an answer ---
  bool ShouldClose(bool asked) const {
    return asked || close_after_ || peer_gone_ || shared_.stopping || !head_.keep_alive ||
           requests_served_ + 1 >= ops().keep_alive_requests;
  }

  // The transport's own fields of every answer, each given to set(name, value).
  template <class SetField>
  void AddCommonHeaders(SetField&& set) const {
    set("X-Request-Id", request_id_.empty() ? std::string_view("-") : std::string_view(request_id_));
    set("X-Content-Type-Options", "nosniff");
    if (!ops().cors_origins.empty()) {
      const std::string allow = CorsAllowOrigin(ops(), head_.origin);
      if (!allow.empty()) {
        set("Access-Control-Allow-Origin", allow);
        set("Access-Control-Expose-Headers", kCorsExposeHeaders);
      }
      if (allow != "*") set("Vary", "Origin");
    }
  }

  void Respond(HttpReply reply, bool close) {
    if (closed_) return;
    if (peer_gone_ && state_ == ConnectionState::kProcessing) {
      // The answer of a request whose client left (its analysis was cancelled): nobody reads it.
      FinishAbandoned(499);
      return Close();
    }
    CancelTimer();
    if (request_id_.empty()) {
      request_id_ = SanitizeRequestId(head_.request_id);
      if (request_id_.empty()) request_id_ = NewRequestId();
    }
    close = ShouldClose(close);
    EnterState(ConnectionState::kWriting);
    // The head is written into a string the connection keeps (no allocation once it has grown),
    // and leaves with the body in one gathered write: a Beast message and serializer cost about
    // 2 us of CPU a request more for these short heads (perf, docs/performance.md).
    std::string& h = out_head_;
    h.clear();
    h.append(head_.version == 10 ? "HTTP/1.0 " : "HTTP/1.1 ").append(std::to_string(reply.status)).push_back(' ');
    const beast::string_view reason = http::obsolete_reason(static_cast<http::status>(reply.status));
    h.append(reason.data(), reason.size()).append("\r\n");
    const auto field = [&h](std::string_view name, std::string_view value) {
      h.append(name).append(": ").append(value).append("\r\n");
    };
    if (!reply.content_type.empty()) field("Content-Type", reply.content_type);
    for (const auto& [name, value] : reply.headers) field(name, value);
    AddCommonHeaders(field);
    out_body_ = std::move(reply.body);
    if (reply.status == 204 || reply.status == 304) {
      out_body_.clear();  // no body and no length (RFC 9110 §8.6)
    } else {
      field("Content-Length", std::to_string(out_body_.size()));
    }
    // HTTP/1.1 keeps the connection unless told; HTTP/1.0 closes it unless told.
    if (close && head_.version != 10) field("Connection", "close");
    if (!close && head_.version == 10) field("Connection", "keep-alive");
    h.append("\r\n");
    if (head_only_) out_body_.clear();  // HEAD: the length of the GET answer, no body
    status_ = reply.status;
    bytes_out_ = out_body_.size();
    ArmTimer(Clock::now() + Ms(ops().write_timeout_ms), Phase::kWrite);
    const std::array<net::const_buffer, 2> buffers{net::buffer(out_head_), net::buffer(out_body_)};
    net::async_write(socket_, buffers, [self = shared_from_this(), close](const error_code& ec, std::size_t) {
      self->CancelTimer();
      self->FinishRequest(self->status_, self->bytes_out_);
      ReleaseLargeBody(self->out_body_);
      if (ec) return self->Abort();
      if (close) return self->LingeringClose();
      self->NextRequest();
    });
  }

  // Metrics, the access-log line, the body's reservation: once per request.
  void FinishRequest(int status, std::size_t bytes_out) {
    if (!request_active_) return;
    request_active_ = false;
    --shared_.inflight_requests;
    ++requests_served_;
    if (reserved_ > 0) shared_.body_reserved -= reserved_;
    reserved_ = 0;
    const double seconds = std::chrono::duration<double>(Clock::now() - first_byte_).count();
    shared_.metrics.RecordRequest(route_label_, status, seconds);
    if (shared_.options.access_log) {
      std::fprintf(stderr,
                   "{\"method\":\"%s\",\"path\":\"%s\",\"status\":%d,\"bytes_in\":%zu,\"bytes_out\":%zu,"
                   "\"request_id\":\"%s\",\"ms\":%.3f}\n",
                   JsonEscape(head_.method).c_str(), JsonEscape(head_.path().substr(0, 200)).c_str(), status, bytes_in_,
                   bytes_out, JsonEscape(request_id_).c_str(), seconds * 1000);
    }
  }

  // A request whose client left before its answer: counted with `status` (499, nginx's
  // "client closed request", when nothing was sent).
  void FinishAbandoned(int status) { FinishRequest(status, batch_ ? batch_->bytes_out : 0); }

  // Keep-alive: the next request, already buffered (pipelining) or still to come.
  void NextRequest() {
    parser_.reset();
    head_ = RequestHead{};
    head_only_ = false;
    cancelled_.reset();
    if (close_after_ || shared_.stopping) return LingeringClose();
    EnterState(ConnectionState::kIdle);
    if (in_.capacity() > (64u << 10) && in_.size() == 0) in_.shrink_to_fit();
    if (in_.size() > 0) return Parse();
    if (read_closed_) return Close();
    ArmTimer(Clock::now() + Ms(ops().idle_timeout_ms), Phase::kIdle);
    ReadMore();
  }

  // After an answer that closes: half-close, then discard what the client still sends for a
  // moment, so that the kernel does not reset the connection under an answer the client has
  // not read yet (RFC 9112 §9.6).
  void LingeringClose() {
    if (closed_) return;
    const auto linger = admitted_ ? Clock::duration(kLingerTime) : Clock::duration(kRefusedLingerTime);
    if (read_closed_) return Close();
    error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_send, ignored);
    lingering_ = true;
    EnterState(ConnectionState::kIdle);
    ArmTimer(Clock::now() + linger, Phase::kLinger);
    in_.consume(in_.size());
    ReadMore();
  }

  void Abort() { Close(); }

  void Close() {
    if (closed_) return;
    closed_ = true;
    // A request cut off: 499 when its client left or nothing was answered yet, else the status
    // of the answer whose writing failed.
    if (request_active_) FinishRequest(peer_gone_ || status_ == 0 ? 499 : status_, batch_ ? batch_->bytes_out : 0);
    if (cancelled_) cancelled_->store(true);
    if (fan_) fan_->stopped = true;
    CancelTimer();
    timer_.cancel();  // the pending wait holds this connection: let it go now
    error_code ignored;
    socket_.close(ignored);
    if (state_counted_) --shared_.by_state[static_cast<int>(state_)];
    state_counted_ = false;
    if (registered_) {
      std::lock_guard<std::mutex> lock(shared_.registry_mutex);
      shared_.registry.erase(this);
      registered_ = false;
    }
  }

  tcp::socket socket_;
  Shared& shared_;
  net::steady_timer timer_;
  beast::flat_buffer in_;                       // bytes received, not yet parsed
  std::array<char, kReadChunk> read_buffer_{};  // what the pending read fills
  const bool admitted_;
  bool registered_ = false;

  ConnectionState state_ = ConnectionState::kIdle;
  bool state_counted_ = false;
  Phase phase_ = Phase::kNone;
  Clock::time_point phase_deadline_, timer_expiry_;
  bool timer_waiting_ = false;
  unsigned timer_generation_ = 0;
  bool read_pending_ = false, read_closed_ = false, closed_ = false, lingering_ = false;
  bool peer_gone_ = false, close_after_ = false;
  int requests_served_ = 0;

  // The current request.
  bool request_active_ = false, head_checked_ = false, head_only_ = false, pretty_ = false;
  std::optional<detail::RequestParser> parser_;
  RequestHead head_;
  const Route* route_ = nullptr;
  std::string_view route_label_ = "other";
  std::string request_id_;
  Clock::time_point first_byte_, body_start_;
  std::size_t body_received_ = 0, bytes_in_ = 0, bytes_out_ = 0;
  long long reserved_ = 0;
  std::chrono::milliseconds deadline_budget_{0};
  Deadline deadline_ = Deadline::Never();
  std::shared_ptr<std::atomic<bool>> cancelled_;
  int status_ = 0;
  std::string out_head_;  // the answer being written: its head, kept for the next one
  std::string out_body_;
  std::unique_ptr<FanOut> fan_;
  std::unique_ptr<BatchRun> batch_;
  std::unique_ptr<SweepRun> sweep_;
  std::string batch_body_;
};

}  // namespace

struct HttpServer::Impl {
  explicit Impl(HttpServerOptions options) : shared(std::move(options)) {}
  Shared shared;
  bool bound = false;
  bool listener_failed = false;

  // With one I/O thread every handler runs on it, so a connection needs no strand of its own;
  // with several, each connection's handlers are serialised by a strand.
  net::any_io_executor ConnectionExecutor() {
    if (shared.options.operations.io_threads == 1) return shared.ioc.get_executor();
    return net::make_strand(shared.ioc);
  }

  void Accept() {
    shared.acceptor.async_accept(ConnectionExecutor(), [this](const error_code& ec, tcp::socket socket) {
      if (ec == net::error::operation_aborted || !shared.acceptor.is_open()) return;
      if (ec) {
        // Out of descriptors or memory: wait a moment instead of spinning on the error.
        auto timer = std::make_shared<net::steady_timer>(shared.ioc, std::chrono::milliseconds(50));
        timer->async_wait([this, timer](const error_code&) {
          if (shared.acceptor.is_open()) Accept();
        });
        return;
      }
      ++shared.accepted;
      error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);  // small answers must not wait for ACKs
      const bool admitted = shared.admitted_connections < shared.options.operations.max_connections;
      if (admitted) ++shared.admitted_connections;  // released by ~Connection
      auto connection = std::make_shared<Connection>(std::move(socket), shared, admitted);
      net::dispatch(connection->executor(), [connection] { connection->Start(); });
      Accept();
    });
  }
};

HttpServer::HttpServer(HttpServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

HttpServer::~HttpServer() {
  if (impl_->shared.running) Stop();
}

StatusOr<int> HttpServer::Bind(const std::string& host, int port) {
  Shared& s = impl_->shared;
  DOB_RETURN_IF_ERROR(s.options.operations.Validate());
  DOB_RETURN_IF_ERROR(s.options.service.Validate());
  if (s.options.threads < 1 || s.options.threads > 256) return InvalidArgument("--threads must be from 1 to 256");
  if (s.options.operations.allowed_hosts.empty()) {
    s.door.hosts = DefaultAllowedHosts(host);
  } else {
    DOB_ASSIGN_OR_RETURN(s.door.hosts, ParseAllowedHosts(s.options.operations.allowed_hosts));
  }
  s.door.service = &s.options.service;
  s.door.operations = &s.options.operations;
  UseMmapForLargeBodies();
  // Every connection is a descriptor: take what the hard limit allows, and keep the connection
  // cap below it (with room for the listener, logs and libraries).
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur < limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
    setrlimit(RLIMIT_NOFILE, &limit);
    getrlimit(RLIMIT_NOFILE, &limit);
  }
  if (limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur > 64) {
    const long long usable = static_cast<long long>(limit.rlim_cur) - 64;
    if (s.options.operations.max_connections > usable) s.options.operations.max_connections = static_cast<int>(usable);
  }
  error_code ec;
  const net::ip::address address = net::ip::make_address(host == "localhost" ? "127.0.0.1" : host, ec);
  if (ec) return InvalidArgument("cannot bind \"" + host + "\": not an IP address (" + ec.message() + ")");
  const tcp::endpoint endpoint(address, static_cast<unsigned short>(port));
  s.acceptor.open(endpoint.protocol(), ec);
  if (!ec) s.acceptor.set_option(net::socket_base::reuse_address(true), ec);  // quick restarts; no SO_REUSEPORT
  if (!ec) s.acceptor.bind(endpoint, ec);
  if (!ec) s.acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    error_code ignored;
    s.acceptor.close(ignored);
    return InvalidArgument("cannot bind " + host + ":" + std::to_string(port) + " (" + ec.message() +
                           "; in use, or not an address of this machine)");
  }
  s.bound_host = host;
  impl_->bound = true;
  return static_cast<int>(s.acceptor.local_endpoint().port());
}

bool HttpServer::Serve() {
  Shared& s = impl_->shared;
  if (!impl_->bound) return false;
  s.workers = std::make_unique<net::thread_pool>(static_cast<std::size_t>(s.options.threads));
  impl_->Accept();
  s.running = true;
  std::vector<std::thread> io;
  for (int i = 1; i < s.options.operations.io_threads; ++i) io.emplace_back([&s] { s.ioc.run(); });
  s.ioc.run();
  for (auto& t : io) t.join();
  s.workers->join();
  s.running = false;
  return !impl_->listener_failed;
}

void HttpServer::BeginShutdown() { impl_->shared.ready = false; }

void HttpServer::Stop() {
  Shared& s = impl_->shared;
  BeginShutdown();
  if (s.stopping.exchange(true)) return;
  net::post(s.ioc, [&s] {
    error_code ignored;
    s.acceptor.close(ignored);
    std::vector<std::shared_ptr<Connection>> open;
    {
      std::lock_guard<std::mutex> lock(s.registry_mutex);
      for (Connection* c : s.registry) {
        if (auto p = c->weak_from_this().lock()) open.push_back(std::move(p));
      }
    }
    for (auto& c : open) net::post(c->executor(), [c] { c->OnStop(); });
  });
}

HttpServerStats HttpServer::Stats() const {
  const Shared& s = impl_->shared;
  HttpServerStats st;
  st.inflight_requests = s.inflight_requests;
  for (std::size_t i = 0; i < st.connections.size(); ++i) st.connections[i] = s.by_state[i];
  st.analyses_queued = s.analyses_queued;
  st.analyses_running = s.analyses_running;
  for (std::size_t i = 0; i < st.rejected.size(); ++i) st.rejected[i] = s.rejected[i];
  st.body_bytes_reserved = s.body_reserved;
  st.ready = s.ready;
  return st;
}

bool HttpServer::WaitUntilRunning(int timeout_ms) const {
  for (int waited = 0; waited < timeout_ms; waited += 5) {
    if (impl_->shared.running) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return impl_->shared.running;
}

}  // namespace dob
