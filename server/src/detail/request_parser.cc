#include "detail/request_parser.h"

#include <boost/beast/core/string.hpp>
#include <boost/beast/http/field.hpp>

#include <algorithm>
#include <cctype>
#include <string_view>

#include <limits>

namespace dob::detail {
namespace http = boost::beast::http;

RequestParser::RequestParser(std::size_t max_header_bytes, int max_fields)
    : max_header_bytes_(max_header_bytes), max_fields_(max_fields) {
  header_limit(static_cast<std::uint32_t>(std::min<std::size_t>(max_header_bytes, std::numeric_limits<std::uint32_t>::max())));
  // The door checks Content-Length against the route's limit. (Not boost::none: Beast 1.74 compares
  // `len > body_limit_`, which is true for every length against an empty optional.)
  body_limit(std::numeric_limits<std::uint64_t>::max());
}

void RequestParser::on_request_impl(http::verb, boost::beast::string_view method_str, boost::beast::string_view target,
                                    int version, error_code& ec) {
  header_bytes_ += method_str.size() + target.size() + 12;  // two spaces, "HTTP/1.1", CRLF
  if (header_bytes_ > max_header_bytes_) {
    ec = http::error::header_limit;
    return;
  }
  head_.method.assign(method_str.data(), method_str.size());
  head_.version = version;
  std::string_view t(target.data(), target.size());
  const std::size_t scheme = t.find("://");
  const auto is_http = [&t, scheme] {
    return (scheme == 4 && boost::beast::iequals(boost::beast::string_view(t.data(), 4), "http")) ||
           (scheme == 5 && boost::beast::iequals(boost::beast::string_view(t.data(), 5), "https"));
  };
  if (scheme != std::string_view::npos && is_http()) {
    // absolute-form: the authority is the host, the rest the origin-form target.
    const std::string_view rest = t.substr(scheme + 3);
    const std::size_t end = std::min(rest.find('/'), rest.find('?'));
    head_.host.assign(rest.substr(0, end));
    head_.has_host = true;
    absolute_target_ = true;
    const std::string_view path = end == std::string_view::npos ? std::string_view() : rest.substr(end);
    head_.target = path.empty() || path.front() != '/' ? "/" + std::string(path) : std::string(path);
    return;
  }
  head_.target.assign(t);
}

void RequestParser::on_field_impl(http::field name, boost::beast::string_view name_string, boost::beast::string_view value,
                                  error_code& ec) {
  if (++head_.fields > max_fields_) {
    too_many_fields_ = true;
    ec = http::error::header_limit;
    return;
  }
  header_bytes_ += name_string.size() + value.size() + 4;  // ": " and CRLF
  if (header_bytes_ > max_header_bytes_) {
    ec = http::error::header_limit;
    return;
  }
  const auto keep_first = [&value](std::string& into) {
    if (into.empty()) into.assign(value.data(), value.size());
  };
  switch (name) {
    case http::field::host:
      if (absolute_target_) break;  // the target's authority stands (RFC 9112 §3.2.2)
      if (head_.has_host) {
        malformed_ = "the request has two Host fields";
        ec = http::error::bad_value;
        return;
      }
      head_.has_host = true;
      head_.host.assign(value.data(), value.size());
      break;
    case http::field::content_length:
      // Beast checks the value's syntax and a repeated field's agreement; a second one is
      // refused outright, as a request smuggling guard.
      if (seen_content_length_) {
        malformed_ = "the request has two Content-Length fields";
        ec = http::error::bad_value;
        return;
      }
      seen_content_length_ = true;
      break;
    case http::field::content_type: keep_first(head_.content_type); break;
    case http::field::origin: keep_first(head_.origin); break;
    case http::field::if_none_match: keep_first(head_.if_none_match); break;
    case http::field::expect: keep_first(head_.expect); break;
    case http::field::transfer_encoding: keep_first(head_.transfer_encoding); break;
    case http::field::access_control_request_method: keep_first(head_.access_control_request_method); break;
    case http::field::unknown:
      // X-Request-Id has no enum value in Beast 1.74: compared by name.
      if (boost::beast::iequals(name_string, "x-request-id")) keep_first(head_.request_id);
      break;
    default: break;
  }
}

void RequestParser::on_header_impl(error_code&) {
  if (const boost::optional<std::uint64_t> length = content_length()) head_.content_length = *length;
  head_.keep_alive = keep_alive();
}

void RequestParser::on_body_init_impl(const boost::optional<std::uint64_t>&, error_code&) {}

std::size_t RequestParser::on_body_impl(boost::beast::string_view body, error_code&) {
  body_.append(body.data(), body.size());
  return body.size();
}

void RequestParser::on_chunk_header_impl(std::uint64_t, boost::beast::string_view, error_code& ec) {
  ec = http::error::bad_transfer_encoding;
}

std::size_t RequestParser::on_chunk_body_impl(std::uint64_t, boost::beast::string_view, error_code& ec) {
  ec = http::error::bad_transfer_encoding;
  return 0;
}

void RequestParser::on_finish_impl(error_code&) {}

HttpReply ParseErrorReply(const RequestParser& parser, const boost::beast::error_code& ec, std::size_t max_header_bytes,
                          int max_fields, std::string_view unparsed) {
  if (ec == http::error::header_limit) {
    return TransportProblem(ProblemKind::kHeaderTooLarge,
                            parser.too_many_fields()
                                ? "the request has more than " + std::to_string(max_fields) + " header fields (--max-header-fields)"
                                : "the request line and header fields exceed " + std::to_string(max_header_bytes) +
                                      " bytes (--max-header-bytes)");
  }
  if (ec == http::error::bad_version) {
    // Beast says bad_version for a request line that does not end in CRLF too: 505 only for a
    // version token that is well formed and not 1.0 or 1.1.
    std::string_view line = unparsed.substr(0, unparsed.find('\n'));
    const bool crlf = !line.empty() && line.back() == '\r';
    if (crlf) line.remove_suffix(1);
    const std::string_view version = line.substr(line.rfind(' ') + 1);
    const bool http_version = version.size() == 8 && version.substr(0, 5) == "HTTP/" && std::isdigit(version[5]) &&
                              version[6] == '.' && std::isdigit(version[7]);
    if (crlf && http_version && version != "HTTP/1.0" && version != "HTTP/1.1") {
      return TransportProblem(ProblemKind::kVersionNotSupported, "this server speaks HTTP/1.0 and HTTP/1.1, not " +
                                                                     std::string(version));
    }
    return TransportProblem(ProblemKind::kBadRequest,
                            crlf ? "malformed request line: a request line ends in \" HTTP/1.1\" (or 1.0)"
                                 : "malformed request line: lines end in CRLF");
  }
  if (ec == http::error::body_limit) {
    return TransportProblem(ProblemKind::kPayloadTooLarge, "the body exceeds its limit");
  }
  const std::string what = !parser.malformed().empty() ? parser.malformed() : ec.message();
  return TransportProblem(ProblemKind::kBadRequest, "malformed request: " + what);
}

}  // namespace dob::detail
