// Private to server/: the HTTP/1.1 request parser, Boost.Beast's basic_parser filled into a
// RequestHead (server/http_routes.h) and a body string, with the header limits the service
// imposes. Used by the connection code (http_server.cc) and by the raw-HTTP fuzz harness, so
// both see exactly the same parsing.
//
// Conventions:
// - Beast does the parsing proper (request line, field syntax, Content-Length and chunked
//   framing, keep-alive semantics); this class keeps only the fields the service reads, counts
//   every field and every byte of the head: more than `max_fields` fields, or a request line
//   and fields of more than `max_header_bytes` bytes, fail the parse with header_limit (431).
//   The bytes are counted here because Beast 1.74 applies its own header_limit to the request
//   line and to the fields apart, and per put() only to bytes not yet consumed, so a head that
//   arrives in several reads could exceed it unseen.
// - An absolute-form target ("http://host/path", RFC 9112 §3.2.2) is made origin-form, and its
//   authority stands for the Host field, which is then ignored.
// - A second Host or Content-Length field is malformed (RFC 9112 §3.2, §6.3): bad_value (400).
// - Transfer-coded bodies are refused by the door (411) before any is read; should one reach
//   the parser anyway it fails with bad_transfer_encoding.
// - The body is appended to body(); reserve it after the head is accepted.
// Cost: linear in the bytes; one allocation for the body, a few for the kept field values.
#pragma once

#include <boost/beast/http/basic_parser.hpp>
#include <boost/beast/http/error.hpp>

#include <cstddef>
#include <string>

#include "server/http_routes.h"

namespace dob::detail {

class RequestParser final : public boost::beast::http::basic_parser<true> {
 public:
  using error_code = boost::beast::error_code;
  RequestParser(std::size_t max_header_bytes, int max_fields);

  RequestHead& head() { return head_; }
  const RequestHead& head() const { return head_; }
  std::string& body() { return body_; }
  // Why the header was refused when the parse failed with header_limit because of the count.
  bool too_many_fields() const { return too_many_fields_; }
  // Bytes of the head counted so far (request line and fields with their line ends).
  std::size_t header_bytes() const { return header_bytes_; }
  // A detail for a bad_value failure this class raised ("" otherwise).
  const std::string& malformed() const { return malformed_; }

 private:
  void on_request_impl(boost::beast::http::verb method, boost::beast::string_view method_str,
                       boost::beast::string_view target, int version, error_code& ec) override;
  void on_response_impl(int, boost::beast::string_view, int, error_code&) override {}
  void on_field_impl(boost::beast::http::field name, boost::beast::string_view name_string,
                     boost::beast::string_view value, error_code& ec) override;
  void on_header_impl(error_code& ec) override;
  void on_body_init_impl(const boost::optional<std::uint64_t>& content_length, error_code& ec) override;
  std::size_t on_body_impl(boost::beast::string_view body, error_code& ec) override;
  void on_chunk_header_impl(std::uint64_t size, boost::beast::string_view extensions, error_code& ec) override;
  std::size_t on_chunk_body_impl(std::uint64_t remain, boost::beast::string_view body, error_code& ec) override;
  void on_finish_impl(error_code& ec) override;

  RequestHead head_;
  std::string body_;
  std::size_t max_header_bytes_;
  int max_fields_;
  std::size_t header_bytes_ = 2;  // the empty line that ends the head
  bool too_many_fields_ = false;
  bool absolute_target_ = false;
  bool seen_content_length_ = false;
  std::string malformed_;
};

// The reply to a request whose bytes could not be parsed (the connection closes after it):
// 431 for header_limit, 505 for a request line naming an HTTP version other than 1.0/1.1, 413
// for body_limit, 400 for every other parse error (a bare-LF line end among them, which Beast
// also reports as bad_version), each with Beast's own description of what was wrong.
// `unparsed` is what the buffer held from the failed request's start (its request line, for a
// start-line error).
HttpReply ParseErrorReply(const RequestParser& parser, const boost::beast::error_code& ec, std::size_t max_header_bytes,
                          int max_fields, std::string_view unparsed);

}  // namespace dob::detail
