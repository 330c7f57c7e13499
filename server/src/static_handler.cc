#include "server/static_handler.h"

#include <cstdint>
#include <cstdio>

#include "proto/response.h"
#include "detail/embedded.h"

namespace dob {
namespace {

std::string Etag(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "\"%016llx\"", static_cast<unsigned long long>(h));
  return buf;
}

// True when an If-None-Match value ("*", or a comma-separated list of entity tags, weak ones
// compared weakly as RFC 9110 §13.1.2 says) names `etag`.
bool Matches(std::string_view if_none_match, const std::string& etag) {
  std::size_t at = 0;
  while (at < if_none_match.size()) {
    std::size_t end = if_none_match.find(',', at);
    if (end == std::string_view::npos) end = if_none_match.size();
    std::string_view tag = if_none_match.substr(at, end - at);
    while (!tag.empty() && (tag.front() == ' ' || tag.front() == '\t')) tag.remove_prefix(1);
    while (!tag.empty() && (tag.back() == ' ' || tag.back() == '\t')) tag.remove_suffix(1);
    if (tag.substr(0, 2) == "W/") tag.remove_prefix(2);
    if (tag == "*" || tag == etag) return true;
    at = end + 1;
  }
  return false;
}

StaticReply Serve(std::string_view document, const std::string& etag, const char* content_type,
                  std::string_view if_none_match) {
  StaticReply reply;
  reply.cache_control = "no-cache";
  reply.etag = etag;
  reply.content_type = content_type;
  if (Matches(if_none_match, reply.etag)) {
    reply.status = 304;
  } else {
    reply.body = std::string(document);
  }
  return reply;
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& DashboardSecurityHeaders() {
  static const std::vector<std::pair<std::string, std::string>> headers = {
      {"Content-Security-Policy", "default-src 'none'; script-src '" + std::string(embedded::DashboardHtmlScriptHash()) +
                                      "'; style-src '" + std::string(embedded::DashboardHtmlStyleHash()) +
                                      "'; connect-src 'self'; img-src 'self' data:; base-uri 'none'; form-action 'none'; "
                                      "frame-ancestors 'none'"},
      {"X-Frame-Options", "DENY"},
      {"Referrer-Policy", "no-referrer"},
  };
  return headers;
}

StaticReply HandleDashboard(std::string_view if_none_match) {
  static const std::string etag = Etag(embedded::DashboardHtml());
  return Serve(embedded::DashboardHtml(), etag, kHtmlContentType, if_none_match);
}

StaticReply HandleOpenApi(std::string_view if_none_match) {
  static const std::string etag = Etag(embedded::OpenApiJson());
  return Serve(embedded::OpenApiJson(), etag, kJsonContentType, if_none_match);
}

}  // namespace dob
