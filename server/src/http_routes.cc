#include "server/http_routes.h"

#include <algorithm>
#include <cctype>

#include "proto/batch.h"
#include "proto/response.h"
#include "server/problem.h"

namespace dob {
namespace {

// HTTP's tokens and host names compare in ASCII, whatever the C locale says (and without a call
// per character: this runs for every request).
constexpr char AsciiLower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c + ('a' - 'A')) : c; }

std::string Lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), AsciiLower);
  return out;
}

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return AsciiLower(x) == AsciiLower(y); });
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// application/json, or any type/subtype ending in "+json" (RFC 6839), e.g.
// application/problem+json; parameters (charset) are allowed. Case-insensitive, no allocation
// (it runs for every request).
bool IsJsonMediaType(std::string_view content_type) {
  const std::string_view type = Trim(content_type.substr(0, content_type.find(';')));
  if (EqualsIgnoringCase(type, "application/json")) return true;
  const std::size_t slash = type.find('/');
  return slash != std::string_view::npos && slash > 0 && type.size() > slash + 6 &&
         EqualsIgnoringCase(type.substr(type.size() - 5), "+json");
}

// ":8080", ":" or "" (RFC 3986: port = *DIGIT).
bool IsPortSuffix(std::string_view rest) {
  if (rest.empty()) return true;
  return rest.front() == ':' && std::all_of(rest.begin() + 1, rest.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The host part of a Host header, as sent: "example.org:8080" → "example.org", "[::1]:80" →
// "::1"; nullopt when it is not host[:port]. A view into `value`: no allocation per request.
std::optional<std::string_view> HostView(std::string_view value) {
  value = Trim(value);
  if (value.empty()) return std::nullopt;
  if (value.front() == '[') {
    const std::size_t close = value.find(']');
    if (close == std::string_view::npos || !IsPortSuffix(value.substr(close + 1))) return std::nullopt;
    return value.substr(1, close - 1);
  }
  const std::size_t colon = value.find(':');
  if (colon != std::string_view::npos && value.find(':', colon + 1) != std::string_view::npos) {
    return value;  // a bare IPv6 address
  }
  const std::string_view host = value.substr(0, colon);
  if (host.empty() || (colon != std::string_view::npos && !IsPortSuffix(value.substr(colon)))) return std::nullopt;
  return host;
}

// The same, lower-cased (for --allowed-hosts).
std::optional<std::string> HostPart(std::string_view value) {
  const std::optional<std::string_view> host = HostView(value);
  if (!host) return std::nullopt;
  return Lower(*host);
}

std::string RouteList() {
  std::string out;
  for (const Route& r : kRouteTable) {
    if (!out.empty()) out += ", ";
    out += std::string(r.method) + " " + std::string(r.path);
  }
  return out;
}

std::string AllowOf(const Route& route) {
  return route.method == "GET" ? "GET, HEAD, OPTIONS" : std::string(route.method) + ", OPTIONS";
}

}  // namespace

std::string_view RequestHead::path() const {
  std::string_view t = target;
  return t.substr(0, t.find('?'));
}

std::string_view RequestHead::query() const {
  std::string_view t = target;
  const std::size_t q = t.find('?');
  return q == std::string_view::npos ? std::string_view() : t.substr(q + 1);
}

bool RequestHead::HasQueryFlag(std::string_view name) const {
  std::string_view q = query();
  while (!q.empty()) {
    const std::size_t amp = q.find('&');
    std::string_view item = q.substr(0, amp);
    if (item.substr(0, item.find('=')) == name) return true;
    if (amp == std::string_view::npos) break;
    q.remove_prefix(amp + 1);
  }
  return false;
}

const Route* FindRoute(std::string_view path) {
  for (const Route& r : kRouteTable) {
    if (r.path == path) return &r;
  }
  return nullptr;
}

int HttpStatusOf(ProblemKind kind) {
  switch (kind) {
    case ProblemKind::kBadRequest: return 400;
    case ProblemKind::kNotFound: return 404;
    case ProblemKind::kMethodNotAllowed: return 405;
    case ProblemKind::kRequestTimeout: return 408;
    case ProblemKind::kLengthRequired: return 411;
    case ProblemKind::kPayloadTooLarge: return 413;
    case ProblemKind::kUnsupportedMediaType: return 415;
    case ProblemKind::kExpectationFailed: return 417;
    case ProblemKind::kMisdirected: return 421;
    case ProblemKind::kHeaderTooLarge: return 431;
    case ProblemKind::kUnavailable: return 503;
    case ProblemKind::kVersionNotSupported: return 505;
  }
  return 400;
}

HttpReply TransportProblem(ProblemKind kind, const std::string& detail) {
  const Status status = kind == ProblemKind::kPayloadTooLarge || kind == ProblemKind::kHeaderTooLarge ||
                                kind == ProblemKind::kUnavailable
                            ? LimitExceeded(detail)
                            : InvalidArgument(detail);
  const int http_status = HttpStatusOf(kind);
  // A malformed HTTP message is its own kind; a 400 of the decoders keeps its Status's type.
  const std::string_view type = kind == ProblemKind::kBadRequest ? "bad-request" : "";
  return {http_status, kProblemContentType, EncodeProblem(status, http_status, -1, type)};
}

AllowedHosts DefaultAllowedHosts(const std::string& bind_address) {
  AllowedHosts hosts;
  const std::string address = Lower(Trim(bind_address));
  if (address.empty() || address == "0.0.0.0" || address == "::" || address == "[::]" || address == "*") {
    hosts.any = true;
    return hosts;
  }
  std::string bare = address;
  if (bare.size() > 2 && bare.front() == '[' && bare.back() == ']') bare = bare.substr(1, bare.size() - 2);
  hosts.names = {bare, "localhost"};
  return hosts;
}

StatusOr<AllowedHosts> ParseAllowedHosts(std::string_view list) {
  AllowedHosts hosts;
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(',', start);
    if (end == std::string_view::npos) end = list.size();
    const std::string_view entry = Trim(list.substr(start, end - start));
    if (entry == "*") {
      hosts.any = true;
    } else {
      std::optional<std::string> host = HostPart(entry);
      const bool ok = host && std::all_of(host->begin(), host->end(), [](unsigned char c) {
                        return std::isalnum(c) || c == '-' || c == '.' || c == ':' || c == '_';
                      });
      if (!ok) {
        return InvalidArgument("--allowed-hosts: \"" + std::string(entry) +
                               "\" is not a host name or address (a comma list, e.g. \"dob.example.org,localhost\", "
                               "or \"*\" for any host)");
      }
      if (std::find(hosts.names.begin(), hosts.names.end(), *host) == hosts.names.end()) hosts.names.push_back(*host);
    }
    start = end + 1;
  }
  return hosts;
}

bool HostAllowed(const AllowedHosts& allowed, std::string_view host_header) {
  if (allowed.any) return true;
  std::optional<std::string_view> host = HostView(host_header);
  if (!host) return false;
  if (!host->empty() && host->back() == '.') host->remove_suffix(1);  // "localhost." is localhost
  for (const std::string& name : allowed.names) {
    if (EqualsIgnoringCase(name, *host)) return true;
  }
  return false;
}

HttpReply NotFoundReply(const RequestHead& head) {
  return TransportProblem(ProblemKind::kNotFound, "no route " + head.method + " " + std::string(head.path()).substr(0, 200) +
                                                      "; routes: " + RouteList());
}

DoorDecision CheckRequestHead(const RequestHead& head, const DoorConfig& config) {
  DoorDecision d;
  const auto refuse = [&d](HttpReply reply, bool close) {
    d.refusal = std::move(reply);
    d.close = close;
    return d;
  };
  const bool has_body = head.content_length.value_or(0) > 0 || !head.transfer_encoding.empty();
  if (head.version != 10 && head.version != 11) {
    return refuse(TransportProblem(ProblemKind::kVersionNotSupported, "this server speaks HTTP/1.0 and HTTP/1.1"), true);
  }
  if (head.version == 11 && !head.has_host) {
    return refuse(TransportProblem(ProblemKind::kBadRequest, "an HTTP/1.1 request needs a Host header"), true);
  }
  if (head.has_host && !HostAllowed(config.hosts, head.host)) {
    return refuse(TransportProblem(ProblemKind::kMisdirected,
                                   "the Host \"" + head.host.substr(0, 100) +
                                       "\" is not one this server answers for (--allowed-hosts; a guard against DNS "
                                       "rebinding)"),
                  has_body);
  }
  const Route* route = FindRoute(head.path());
  if (route == nullptr) return refuse(NotFoundReply(head), has_body);
  if (head.method == "OPTIONS") {
    HttpReply preflight{204, "", ""};
    preflight.headers.emplace_back("Allow", AllowOf(*route));
    if (config.operations && !CorsAllowOrigin(*config.operations, head.origin).empty() &&
        !head.access_control_request_method.empty()) {
      preflight.headers.emplace_back("Access-Control-Allow-Methods", kCorsAllowMethods);
      preflight.headers.emplace_back("Access-Control-Allow-Headers", kCorsAllowHeaders);
      preflight.headers.emplace_back("Access-Control-Max-Age", std::to_string(kCorsMaxAgeSeconds));
    }
    return refuse(std::move(preflight), has_body);
  }
  const bool head_request = head.method == "HEAD" && route->method == "GET";
  if (head.method != route->method && !head_request) {
    HttpReply reply = TransportProblem(ProblemKind::kMethodNotAllowed, "use " + std::string(route->method) + " " +
                                                                           std::string(route->path) + "; see docs/api.md");
    reply.headers.emplace_back("Allow", AllowOf(*route));
    return refuse(std::move(reply), has_body);
  }
  if (!head.transfer_encoding.empty()) {
    return refuse(TransportProblem(ProblemKind::kLengthRequired,
                                   "send the body with a Content-Length: chunked or other transfer-coded uploads are "
                                   "not accepted (they would bypass the body limits)"),
                  true);
  }
  if (!head.expect.empty() && !EqualsIgnoringCase(Trim(head.expect), "100-continue")) {
    return refuse(TransportProblem(ProblemKind::kExpectationFailed,
                                   "the only expectation this server meets is \"Expect: 100-continue\""),
                  true);
  }
  const ServiceConfig& service = *config.service;
  std::size_t limit = service.decode.json.max_bytes;
  std::string limit_flag = "--max-body-bytes";
  if (route->kind == RouteKind::kBatch) {
    if (!IsNdjsonContentType(head.content_type)) {
      const std::string got = head.content_type.empty() ? "none" : "\"" + head.content_type.substr(0, 100) + "\"";
      return refuse(TransportProblem(ProblemKind::kUnsupportedMediaType,
                                     "a batch is NDJSON, one g-lower request per line: send Content-Type: " +
                                         std::string(kNdjsonContentType) + " (got " + got + ")"),
                    has_body);
    }
    limit = service.batch.max_bytes;
    limit_flag = "--max-batch-bytes";
  } else if (route->method == "POST" && !IsJsonMediaType(head.content_type)) {
    const std::string got = head.content_type.empty() ? "none" : "\"" + head.content_type.substr(0, 100) + "\"";
    return refuse(TransportProblem(ProblemKind::kUnsupportedMediaType,
                                   "send the JSON body with Content-Type: application/json (curl --json @file), got " +
                                       got),
                  has_body);
  }
  if (head.content_length.value_or(0) > limit) {
    return refuse(TransportProblem(ProblemKind::kPayloadTooLarge,
                                   "the body has " + std::to_string(*head.content_length) + " bytes; the limit of " +
                                       std::string(route->path) + " is " + std::to_string(limit) + " (" + limit_flag +
                                       ")"),
                  has_body);
  }
  d.route = route;
  d.head_only = head_request;
  d.body_limit = limit;
  d.expect_continue = !head.expect.empty() && has_body;
  return d;
}

}  // namespace dob
