// libFuzzer harness: the raw bytes a client sends on one connection — one request, several
// pipelined ones, or garbage — through the server's own parsing and door code, without sockets:
// detail::RequestParser (Beast's basic_parser with the header byte and field limits,
// server/src/detail/request_parser.h), detail::ParseErrorReply, CheckRequestHead (the door,
// server/http_routes.h), OverloadReply, and then the real handlers: HandleHealth, HandleReady,
// HandleMetrics, HandleDashboard / HandleOpenApi (with the request's If-None-Match),
// HandleGLower, HandleFamily, HandleSweep, PrepareBatch + AnswerBatchLine. The read loop is
// Connection::Parse() of server/src/http_server.cc: one beast::flat_buffer of the server's size
// (max_header_bytes + 64 KiB), a fresh parser per request, put() then consume(), need_more →
// the next read; a parse error or a refusal that leaves a body unread ends the connection, any
// other answer lets the next (pipelined) request be parsed from what is left. Why: the transport
// is where untrusted bytes meet the service first; smuggling, desynchronised pipelines and
// limits that a split read bypasses live here, not in the JSON decoders.
//
// Input: byte 0 picks the delivery; the rest is the byte stream. Low 3 bits: how the stream is
// cut into reads — 0 all at once (one read of up to 16 KiB, as the server asks), 1, 2, 3, 7, 64
// or 512 bytes per read, 7 a varying size of 1…37 bytes. Bit 0x08: the server is shutting
// down (/readyz 503). Bit 0x40: the server is loaded (analyses at --max-inflight, the body
// budget spent: 503 with Retry-After). Seeds start with '0'…'7' (plain delivery).
// Limits (small, so one input runs in milliseconds): header 2048 bytes and 32 fields, bodies
// 4 KiB (fuzz_common.h's ServiceConfig: degree 8, 4 parameters; deadline 200 ms), batches 2 KiB
// and 4 lines, at most 8 requests per input. Hosts 127.0.0.1 and localhost; one CORS origin.
//
// Invariants (a violated one is a finding; an escaping exception is one too):
// - bytes consumed never exceed bytes fed, a put() never uses more than it was given, and a
//   need_more never comes with a full buffer (the connection would stall until its timeout);
// - a parsed head has at most max_header_fields fields; a parse error is 400, 431 or 505;
// - the door and Beast agree on framing: an admitted request is not chunked, has no
//   Transfer-Encoding, a Content-Length within the route's limit, and Beast expects a body
//   exactly when Content-Length > 0; a refusal that keeps the connection (close == false) only
//   for a request without a body (else its body would be parsed as the next request);
// - a request with a body reads exactly Content-Length bytes; the handlers then never answer
//   413 (the door's limit and theirs agree) nor 415; nothing is parsed after a closing answer;
// - every reply's status is one of {200, 204, 304, 400, 404, 405, 408, 411, 413, 415, 417, 421,
//   422, 431, 503, 504, 505} — a 500 is a finding; every reply with status ≥ 400 is
//   application/problem+json, a JSON object whose "status" equals the HTTP status and whose
//   "type" starts with urn:dob-robust:problem: (the transport's refusals: the slug of their
//   status); a 405 and a preflight 204 carry Allow, a 503 for load Retry-After; 204 and 304
//   have no body; no header name or value the transport would send holds CR, LF or NUL (the
//   request id is sanitised, an echoed CORS origin is a configured one); 200 analyses are JSON
//   objects, each batch line a JSON object with its line number, no point or line a 500;
// - a static document whose ETag the request names in If-None-Match (or "*") is a 304.
// Known limits of the mirror: no timers (408 is never produced), no writes, so the reads the
// connection makes while an analysis runs are not modelled (bytes already buffered are kept);
// a batch is answered whole, not streamed, and a sweep by HandleSweep (the server fans out the
// same AnswerSweepPoint calls); admission counters are the two bits above, not real load.
// DOB_FUZZ_VERBOSE=1 prints each request's method, target and answer (to read a corpus);
// Two invariants found broken by this harness and fixed in the parser: a head is at most
// max_header_bytes however its bytes arrive (Beast 1.74 applies header_limit to the request line
// and the fields apart, and per put() only to bytes not yet consumed), and a request line naming
// HTTP/1.0 or HTTP/1.1 is never answered 505 (Beast reports a bare-LF line end as bad_version).
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http/error.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "proto/batch.h"
#include "proto/response.h"
#include "server/batch_handler.h"
#include "detail/request_parser.h"
#include "server/family_handler.h"
#include "server/handlers.h"
#include "server/http_routes.h"
#include "server/operations.h"
#include "server/static_handler.h"
#include "server/sweep_handler.h"

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
using dob::fuzz::Finding;

const bool kVerbose = std::getenv("DOB_FUZZ_VERBOSE") != nullptr;

constexpr std::size_t kMaxHeaderBytes = 2048;  // below -max_len (4096), so 431 by bytes is reachable
constexpr int kMaxHeaderFields = 32;
constexpr int kMaxRequests = 8;
constexpr std::size_t kReadChunk = 16 << 10;  // bytes the server asks of one read (http_server.cc)
constexpr auto kDeadline = std::chrono::milliseconds(200);
constexpr const char* kOrigin = "https://app.example";

// The server's configuration, built once: the door points into it.
struct Server {
  dob::ServiceConfig service;
  dob::OperationsConfig ops;
  dob::DoorConfig door;
  Server() {
    service = dob::fuzz::SmallServiceConfig();
    service.batch.max_bytes = 2048;
    service.batch.max_lines = 4;
    service.batch.workers = 1;
    service.batch.time_limit = kDeadline;
    ops.max_header_bytes = static_cast<int>(kMaxHeaderBytes);
    ops.max_header_fields = kMaxHeaderFields;
    ops.cors_origins = {kOrigin};
    ops.allowed_hosts = "127.0.0.1,localhost";
    if (!service.Validate().ok() || !ops.Validate().ok()) Finding("the fuzz configuration is invalid", "");
    dob::StatusOr<dob::AllowedHosts> hosts = dob::ParseAllowedHosts(ops.allowed_hosts);
    if (!hosts.ok()) Finding("the fuzz --allowed-hosts is invalid", "");
    door.hosts = *hosts;
    door.service = &service;
    door.operations = &ops;
  }
};

const Server& TheServer() {
  static const Server server;
  return server;
}

// The client's side: the stream, cut into reads as byte 0 says.
class Client {
 public:
  Client(std::uint8_t mode, std::string_view stream) : mode_(mode & 7), lcg_(mode), rest_(stream) {}

  // One read into `in`, as Connection::ReadMore: at most the room left and 16 KiB. False when
  // the client has sent everything (the server sees the end of the stream).
  bool Read(beast::flat_buffer& in) {
    if (rest_.empty()) return false;
    const std::size_t room = in.max_size() - in.size();
    if (room == 0) Finding("a read with a full buffer (the connection reads nothing then)", input_);
    std::size_t n = std::min({NextSize(), room, kReadChunk, rest_.size()});
    auto buf = in.prepare(n);
    std::memcpy(buf.data(), rest_.data(), n);
    in.commit(n);
    rest_.remove_prefix(n);
    fed_ += n;
    return true;
  }
  std::size_t fed() const { return fed_; }
  void set_input(std::string_view input) { input_ = input; }

 private:
  std::size_t NextSize() {
    static constexpr std::size_t kSizes[] = {kReadChunk, 1, 2, 3, 7, 64, 512};
    if (mode_ < 7) return kSizes[mode_];
    lcg_ = lcg_ * 1103515245u + 12345u;
    return 1 + (lcg_ >> 16) % 37;
  }
  unsigned mode_;
  std::uint32_t lcg_;
  std::string_view rest_;
  std::string_view input_;
  std::size_t fed_ = 0;
};

bool HasHeader(const dob::HttpReply& reply, std::string_view name) {
  for (const auto& [n, v] : reply.headers) {
    if (n.size() == name.size() && std::equal(n.begin(), n.end(), name.begin(), [](char a, char b) {
          return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
        })) {
      return !v.empty();
    }
  }
  return false;
}

bool SafeHeaderText(std::string_view s) {
  return s.find_first_of(std::string_view("\r\n\0", 3)) == std::string_view::npos;
}

// The slug of a transport refusal's problem type, by status (proto/src/response.cc).
const char* TransportSlug(int status) {
  switch (status) {
    case 400: return "bad-request";
    case 404: return "not-found";
    case 405: return "method-not-allowed";
    case 408: return "request-timeout";
    case 411: return "length-required";
    case 413: return "payload-too-large";
    case 415: return "unsupported-media-type";
    case 417: return "expectation-failed";
    case 421: return "misdirected-request";
    case 431: return "header-fields-too-large";
    case 503: return "unavailable";
    case 505: return "http-version-not-supported";
    default: return nullptr;
  }
}

// One connection's worth of state: the buffer, the client, the input (for findings).
class Connection {
 public:
  Connection(std::string_view input, std::uint8_t mode, std::string_view stream)
      : server_(TheServer()),
        in_(kMaxHeaderBytes + (64 << 10)),
        client_(mode, stream),
        input_(input),
        shutting_down_(mode & 0x08),
        loaded_(mode & 0x40) {
    client_.set_input(input);
  }

  // Connection::Parse() and what follows it, request after request, until the connection
  // closes, the client has sent everything, or kMaxRequests were answered.
  void Run() {
    for (int requests = 0; requests < kMaxRequests; ++requests) {
      if (in_.size() == 0 && !client_.Read(in_)) return;  // idle, then the client leaves
      if (!ParseOneRequest()) return;
    }
  }

 private:
  // False when the connection ends (closed by us, or the client left mid-request).
  bool ParseOneRequest() {
    if (closed_) Finding("a request parsed after the connection closed", input_);
    dob::detail::RequestParser parser(kMaxHeaderBytes, kMaxHeaderFields);
    head_ = dob::RequestHead{};
    route_ = nullptr;
    head_only_ = pretty_ = false;
    bool head_checked = false;
    std::size_t header_bytes = 0, request_bytes = 0;
    for (;;) {
      if (in_.size() == 0 && !client_.Read(in_)) return false;  // the peer closed mid-request
      beast::error_code ec;
      const std::size_t offered = in_.size();
      const bool header_was_done = parser.is_header_done();
      const std::size_t used = parser.put(in_.data(), ec);
      if (used > offered) Finding("put() used more bytes than it was given", input_);
      // As the connection does: a parse error is answered from the bytes before consume().
      if (ec && ec != http::error::need_more) unparsed_.assign(static_cast<const char*>(in_.data().data()), in_.size());
      in_.consume(used);
      consumed_ += used;
      request_bytes += used;
      if (!header_was_done) header_bytes += used;  // not eager: the put() ending the header stops there
      if (consumed_ > client_.fed()) Finding("more bytes consumed than fed", input_);
      if (ec == http::error::need_more) {
        if (in_.size() == in_.max_size()) Finding("need_more with a full buffer: the connection would stall", input_);
        if (!client_.Read(in_)) return false;
        continue;
      }
      if (ec) return ParseError(parser, ec);
      if (!head_checked && parser.is_header_done()) {
        head_checked = true;
        if (header_bytes == 0) Finding("a header parsed from no bytes", input_);
        if (header_bytes > kMaxHeaderBytes) {
          Finding("a head of " + std::to_string(header_bytes) + " bytes accepted (max_header_bytes " +
                      std::to_string(kMaxHeaderBytes) + ")",
                  input_);
        }
        if (!OnHead(parser)) return !closed_;
      }
      if (parser.is_done()) {
        const std::size_t body = parser.body().size();
        if (body != head_.content_length.value_or(0)) {
          Finding("the body has " + std::to_string(body) + " bytes, Content-Length says " +
                      std::to_string(head_.content_length.value_or(0)),
                  input_);
        }
        if (request_bytes != header_bytes + body) Finding("the request's bytes are not its header and body", input_);
        return OnRequestRead(parser);
      }
    }
  }

  bool ParseError(const dob::detail::RequestParser& parser, const beast::error_code& ec) {
    head_ = parser.head();
    const dob::HttpReply reply = dob::detail::ParseErrorReply(parser, ec, kMaxHeaderBytes, kMaxHeaderFields, unparsed_);
    Log("parse error (" + ec.message() + ")", reply);
    if (reply.status != 400 && reply.status != 431 && reply.status != 505) {
      Finding("a parse error answered " + std::to_string(reply.status) + " (" + ec.message() + ")", input_);
    }
    if (reply.status == 505) {
      const std::string_view rest = unparsed_;
      std::string_view line = rest.substr(0, rest.find('\n'));
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      const std::string_view version = line.substr(line.rfind(' ') + 1);
      if (version == "HTTP/1.1" || version == "HTTP/1.0") Finding("a request line of " + std::string(version) + " answered 505", input_);
    }
    if (parser.too_many_fields() && (ec != http::error::header_limit || head_.fields != kMaxHeaderFields + 1)) {
      Finding("too_many_fields with " + std::to_string(head_.fields) + " fields, " + ec.message(), input_);
    }
    CheckReply(reply, /*transport=*/true);
    closed_ = true;
    return false;
  }

  // Connection::OnHead: the door, admission. False when the request was answered here.
  bool OnHead(dob::detail::RequestParser& parser) {
    head_ = parser.head();
    if (head_.fields > kMaxHeaderFields) Finding("a parsed head with " + std::to_string(head_.fields) + " fields", input_);
    if (head_.version != 10 && head_.version != 11) {
      // Beast refuses other versions itself; the door's 505 is the second line of defence.
      Finding("Beast parsed HTTP version " + std::to_string(head_.version), input_);
    }
    CheckRequestId(dob::SanitizeRequestId(head_.request_id));
    const std::string_view label = dob::RouteLabel(head_.path());
    if (label != "other" && label != head_.path()) Finding("RouteLabel of a path is another route", input_);
    const bool body_follows = !parser.is_done();
    dob::DoorDecision d = dob::CheckRequestHead(head_, server_.door);
    if (d.refusal) {
      const bool close = d.close || !head_.keep_alive;
      if (!d.close && body_follows) {
        Finding("a refusal that keeps the connection although a body follows (it would be parsed as the next "
                "request)",
                input_);
      }
      if (!d.close && (head_.content_length.value_or(0) > 0 || !head_.transfer_encoding.empty())) {
        Finding("a refusal that keeps the connection for a request with a body", input_);
      }
      if (d.route || d.head_only || d.expect_continue) Finding("a refusal that also admits", input_);
      const bool preflight = d.refusal->status == 204;
      if (preflight && (head_.method != "OPTIONS" || !HasHeader(*d.refusal, "Allow"))) {
        Finding("a 204 at the door that is not a preflight with Allow", input_);
      }
      Log("door", *d.refusal);
      CheckReply(*d.refusal, /*transport=*/true);
      metrics_.RecordRequest(label, d.refusal->status, 0);
      if (close) closed_ = true;
      return false;
    }
    const dob::Route* route = d.route;
    if (route == nullptr || route != dob::FindRoute(head_.path())) Finding("admitted without its route", input_);
    const bool head_request = head_.method == "HEAD";
    if (head_.method != route->method && !(head_request && route->method == "GET")) {
      Finding("admitted " + head_.method + " on a " + std::string(route->method) + " route", input_);
    }
    if (d.head_only != head_request) Finding("head_only differs from the method", input_);
    if (!head_.transfer_encoding.empty() || parser.chunked()) Finding("admitted a transfer-coded body", input_);
    const std::uint64_t length = head_.content_length.value_or(0);
    if (length > d.body_limit) Finding("admitted a Content-Length above the route's limit", input_);
    if (body_follows != (length > 0)) {
      Finding(std::string("the door and Beast disagree on the body: Content-Length ") + std::to_string(length) +
                  (body_follows ? ", Beast expects a body" : ", Beast expects none"),
              input_);
    }
    if (d.expect_continue && length == 0) Finding("100 Continue for a request without a body", input_);
    route_ = route;
    head_only_ = d.head_only;
    pretty_ = head_.HasQueryFlag("pretty");
    const bool has_body = length > 0;
    if (loaded_ && route->kind != dob::RouteKind::kProbe) {
      return Refuse(dob::OverloadReply(server_.ops, dob::RejectReason::kAnalyses), has_body || !head_.keep_alive);
    }
    if (loaded_ && has_body) return Refuse(dob::OverloadReply(server_.ops, dob::RejectReason::kBodyBudget), true);
    if (has_body) parser.body().reserve(static_cast<std::size_t>(length));
    return true;
  }

  bool Refuse(const dob::HttpReply& reply, bool close) {
    Log("admission", reply);
    if (reply.status != 503 || !HasHeader(reply, "Retry-After")) Finding("an overload reply without 503 + Retry-After", input_);
    CheckReply(reply, /*transport=*/true);
    metrics_.RecordRequest(dob::RouteLabel(head_.path()), reply.status, 0);
    if (close) closed_ = true;
    return false;
  }

  // Connection::OnRequestRead: the answer. False when the connection closes after it.
  bool OnRequestRead(dob::detail::RequestParser& parser) {
    const std::string& body = parser.body();
    const dob::ServiceConfig& service = server_.service;
    const auto start = std::chrono::steady_clock::now();
    dob::HttpReply reply;
    bool analysis = true;
    switch (route_->id) {
      case dob::RouteId::kGLower:
        reply = dob::HandleGLower(body, service, dob::Deadline::In(kDeadline), pretty_);
        CheckAnalysis(reply);
        break;
      case dob::RouteId::kFamily:
        reply = dob::HandleFamily(body, service, dob::Deadline::In(kDeadline), pretty_);
        CheckAnalysis(reply);
        break;
      case dob::RouteId::kSweep:
        reply = dob::HandleSweep(body, service, dob::Deadline::In(kDeadline), pretty_);
        CheckAnalysis(reply);
        break;
      case dob::RouteId::kBatch: reply = Batch(body); break;
      default:
        analysis = false;
        reply = ProbeReply();
        break;
    }
    if (analysis && (reply.status == 413 || reply.status == 415)) {
      Finding("a handler answered " + std::to_string(reply.status) + " for a body the door admitted", input_);
    }
    Log(head_only_ ? "answer (HEAD)" : "answer", reply);
    CheckReply(reply, /*transport=*/false);
    metrics_.RecordRequest(dob::RouteLabel(head_.path()), reply.status,
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (!head_.keep_alive) {
      closed_ = true;
      return false;
    }
    return true;
  }

  // Connection::ProbeReply.
  dob::HttpReply ProbeReply() {
    switch (route_->id) {
      case dob::RouteId::kHealthz: return dob::HandleHealth();
      case dob::RouteId::kReadyz: return dob::HandleReady(!shutting_down_);
      case dob::RouteId::kMetrics: {
        dob::ServiceGauges gauges;
        gauges.inflight_requests = 1;
        gauges.connections[static_cast<int>(dob::ConnectionState::kReading)] = 1;
        gauges.ready = !shutting_down_;
        dob::HttpReply reply = dob::HandleMetrics(metrics_, gauges);
        if (reply.status != 200 || reply.content_type != dob::kPrometheusContentType) {
          Finding("GET /metrics answered " + std::to_string(reply.status) + " " + reply.content_type, input_);
        }
        return reply;
      }
      case dob::RouteId::kDashboard:
      case dob::RouteId::kOpenApi: {
        const bool dashboard = route_->id == dob::RouteId::kDashboard;
        dob::StaticReply s = dashboard ? dob::HandleDashboard(head_.if_none_match) : dob::HandleOpenApi(head_.if_none_match);
        if (s.etag.empty() || s.cache_control.empty()) Finding("a static reply without ETag or Cache-Control", input_);
        const std::string_view inm = head_.if_none_match;
        if ((inm == s.etag || inm == "*") && s.status != 304) Finding("If-None-Match names the ETag, yet no 304", input_);
        if (s.status != 200 && s.status != 304) Finding("a static reply " + std::to_string(s.status), input_);
        dob::HttpReply reply = std::move(s);
        reply.headers.emplace_back("Cache-Control", s.cache_control);
        reply.headers.emplace_back("ETag", s.etag);
        if (dashboard) {
          for (const auto& [name, value] : dob::DashboardSecurityHeaders()) reply.headers.emplace_back(name, value);
        }
        return reply;
      }
      default: return dob::NotFoundReply(head_);
    }
  }

  // POST /v1/batch as the connection runs it: PrepareBatch, then every line (≤ max_lines).
  dob::HttpReply Batch(const std::string& body) {
    const dob::ServiceConfig& service = server_.service;
    std::vector<dob::BatchLine> lines;
    if (std::optional<dob::HttpReply> refusal = dob::PrepareBatch(body, std::nullopt, service, lines)) {
      if (refusal->status != 422) Finding("PrepareBatch refused an admitted batch with " + std::to_string(refusal->status), input_);
      return *refusal;
    }
    if (lines.size() > service.batch.max_lines) Finding("PrepareBatch let through more lines than its limit", input_);
    const dob::Deadline batch = dob::Deadline::In(service.batch.time_limit);
    dob::HttpReply reply{200, dob::kNdjsonContentType, ""};
    for (const dob::BatchLine& line : lines) {
      const std::string out = dob::AnswerBatchLine(line, service, batch.Within(service.time_limit));
      if (out.find('\n') != std::string::npos) Finding("a batch output line holds a newline: " + out, input_);
      const nlohmann::json j = nlohmann::json::parse(out, nullptr, false);
      if (!j.is_object()) Finding("a batch output line is not a JSON object: " + out, input_);
      const auto number = j.find("line");
      if (number == j.end() || !number->is_number_integer() || number->get<int>() != line.number) {
        Finding("a batch output line with the wrong line number: " + out, input_);
      }
      const bool error = j.contains("error");
      if (error != dob::IsBatchErrorLine(out) || error == j.contains("result")) {
        Finding("a batch output line neither result nor error: " + out, input_);
      }
      if (error) CheckEmbeddedProblem(j["error"], out);
      reply.body.append(out).push_back('\n');
    }
    return reply;
  }

  // A 200 of g-lower, family or sweep is a JSON object; a sweep's failing points are problems.
  void CheckAnalysis(const dob::HttpReply& reply) {
    if (reply.status != 200) return;
    if (reply.content_type != dob::kJsonContentType) Finding("a 200 analysis of type " + reply.content_type, input_);
    const nlohmann::json j = nlohmann::json::parse(reply.body, nullptr, false);
    if (!j.is_object()) Finding("a 200 analysis that is not a JSON object: " + reply.body.substr(0, 500), input_);
    if (route_->id == dob::RouteId::kSweep) {
      const auto points = j.find("points");
      if (points == j.end() || !points->is_array()) Finding("a sweep without points: " + reply.body.substr(0, 500), input_);
      for (const nlohmann::json& p : *points) {
        if (p.contains("error")) CheckEmbeddedProblem(p["error"], reply.body);
      }
    }
  }

  void CheckEmbeddedProblem(const nlohmann::json& problem, const std::string& where) {
    const auto status = problem.find("status");
    if (!problem.is_object() || status == problem.end() || !status->is_number_integer()) {
      Finding("an embedded problem without a status: " + where.substr(0, 500), input_);
    }
    const int s = status->get<int>();
    if (s != 400 && s != 413 && s != 422 && s != 504) {
      Finding("an embedded problem with status " + std::to_string(s) + ": " + where.substr(0, 500), input_);
    }
  }

  void CheckRequestId(const std::string& id) {
    if (id.size() > dob::kMaxRequestIdLength) Finding("a sanitised request id longer than its limit", input_);
    for (char c : id) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && std::string_view("-_.:/+=@").find(c) == std::string_view::npos) {
        Finding("a sanitised request id keeps the character " + std::to_string(static_cast<unsigned char>(c)), input_);
      }
    }
  }

  // The invariants of every answer (see the top of the file). `transport`: a refusal made by
  // the parser, the door or admission, whose problem type is the status's own slug.
  void CheckReply(const dob::HttpReply& reply, bool transport) {
    const std::string where = head_.method.substr(0, 20) + " " + head_.target.substr(0, 80) + " → " +
                              std::to_string(reply.status) + ": ";
    switch (reply.status) {
      case 200: case 204: case 304: case 400: case 404: case 405: case 408: case 411: case 413: case 415:
      case 417: case 421: case 422: case 431: case 503: case 504: case 505:
        break;
      default: Finding(where + "unexpected status; body " + reply.body.substr(0, 1000), input_);
    }
    for (const auto& [name, value] : reply.headers) {
      if (name.empty() || !SafeHeaderText(name) || !SafeHeaderText(value)) Finding(where + "a header with CR, LF or NUL", input_);
    }
    // What AddCommonHeaders would add: the request id and the CORS origin, both echoed.
    const std::string allow_origin = dob::CorsAllowOrigin(server_.ops, head_.origin);
    if (!allow_origin.empty() && allow_origin != "*") {
      std::string lower = allow_origin;
      for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (lower != kOrigin || !SafeHeaderText(allow_origin)) Finding(where + "an echoed origin not configured", input_);
    }
    if (reply.status == 405 && !HasHeader(reply, "Allow")) Finding(where + "a 405 without Allow", input_);
    const bool readiness = route_ && route_->id == dob::RouteId::kReadyz && !transport;
    if (reply.status == 503 && !readiness && !HasHeader(reply, "Retry-After")) {
      Finding(where + "a 503 without Retry-After", input_);
    }
    if ((reply.status == 204 || reply.status == 304) && !reply.body.empty()) Finding(where + "a body on a 204/304", input_);
    if (reply.status < 400) return;
    if (reply.content_type != dob::kProblemContentType) Finding(where + "content type " + reply.content_type, input_);
    const nlohmann::json j = nlohmann::json::parse(reply.body, nullptr, false);
    if (!j.is_object()) Finding(where + "the problem is not a JSON object: " + reply.body, input_);
    const auto status = j.find("status");
    if (status == j.end() || !status->is_number_integer() || status->get<int>() != reply.status) {
      Finding(where + "the problem's status member differs: " + reply.body, input_);
    }
    const auto type = j.find("type");
    constexpr std::string_view kPrefix = "urn:dob-robust:problem:";
    if (type == j.end() || !type->is_string() || type->get<std::string>().compare(0, kPrefix.size(), kPrefix) != 0) {
      Finding(where + "the problem's type is not urn:dob-robust:problem:…: " + reply.body, input_);
    }
    if (transport) {
      const char* slug = TransportSlug(reply.status);
      if (slug == nullptr || type->get<std::string>() != std::string(kPrefix) + slug) {
        Finding(where + "a transport refusal whose type is not its status's: " + reply.body, input_);
      }
    }
  }

  void Log(const std::string& what, const dob::HttpReply& reply) const {
    if (!kVerbose) return;
    std::string headers;
    for (const auto& [name, value] : reply.headers) {
      if (name != "Content-Security-Policy") headers += " [" + name + ": " + value + "]";
    }
    std::fprintf(stderr, "  %s %.*s HTTP/%d.%d: %s %d%s %.160s\n", head_.method.c_str(),
                 static_cast<int>(std::min<std::size_t>(head_.target.size(), 80)), head_.target.data(),
                 head_.version / 10, head_.version % 10, what.c_str(), reply.status, headers.c_str(),
                 reply.body.c_str());
  }

  const Server& server_;
  beast::flat_buffer in_;
  Client client_;
  std::string_view input_;
  const bool shutting_down_, loaded_;
  dob::ServiceMetrics metrics_;
  std::size_t consumed_ = 0;
  bool closed_ = false;
  std::string unparsed_;  // the buffer at a parse error, before consume()
  // The current request.
  dob::RequestHead head_;
  const dob::Route* route_ = nullptr;
  bool head_only_ = false, pretty_ = false;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  if (kVerbose) std::fprintf(stderr, "input of %zu bytes, delivery %d:\n", size, data[0]);
  Connection(input, data[0], input.substr(1)).Run();
  return 0;
}
