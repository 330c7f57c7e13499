// Tests of server/src/detail/request_parser.h without sockets: the head kept, the header limits
// however the bytes arrive, absolute-form targets, and the replies to parse errors.
#include "detail/request_parser.h"

#include <gtest/gtest.h>

#include <boost/beast/core/flat_buffer.hpp>

#include <string>

#include "bad_requests.h"
#include "proto/response.h"

namespace dob {
namespace {

using testing::Json;
namespace http = boost::beast::http;

struct Parsed {
  boost::beast::error_code ec;  // the first error other than need_more, or none
  bool header_done = false;
  bool done = false;
  std::string unparsed;         // the buffer when the error came
  RequestHead head;
  HttpReply reply;              // ParseErrorReply when ec is set
};

// Feeds `bytes` in reads of `chunk` bytes through one flat_buffer, as the connection does.
Parsed Parse(const std::string& bytes, std::size_t chunk = 1 << 20, std::size_t max_header_bytes = 2048,
             int max_fields = 32) {
  detail::RequestParser parser(max_header_bytes, max_fields);
  boost::beast::flat_buffer in(max_header_bytes + (64 << 10));
  Parsed out;
  std::size_t fed = 0;
  for (int step = 0; step < 100000 && !parser.is_done(); ++step) {
    if (in.size() == 0 || out.ec == http::error::need_more) {
      if (fed == bytes.size()) break;
      const std::size_t n = std::min(chunk, bytes.size() - fed);
      auto buffer = in.prepare(n);
      std::memcpy(buffer.data(), bytes.data() + fed, n);
      in.commit(n);
      fed += n;
    }
    boost::beast::error_code ec;
    const std::size_t used = parser.put(in.data(), ec);
    if (ec && ec != http::error::need_more) {
      out.ec = ec;
      out.unparsed.assign(static_cast<const char*>(in.data().data()), in.size());
      out.reply = detail::ParseErrorReply(parser, ec, max_header_bytes, max_fields, out.unparsed);
      break;
    }
    out.ec = ec;
    in.consume(used);
  }
  out.header_done = parser.is_header_done();
  out.done = parser.is_done();
  out.head = parser.head();
  if (out.ec == http::error::need_more) out.ec = {};
  return out;
}

std::string TypeOf(const HttpReply& r) { return Json::parse(r.body, nullptr, false)["type"]; }

TEST(RequestParser, KeepsTheFieldsTheServiceReads) {
  Parsed p = Parse(
      "POST /v1/g-lower?pretty HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nContent-Type: application/json\r\n"
      "Content-Length: 2\r\nX-Request-Id: trace-1\r\nOrigin: https://app.example\r\nX-Other: 1\r\n\r\n{}");
  ASSERT_FALSE(p.ec) << p.ec.message();
  EXPECT_TRUE(p.done);
  EXPECT_EQ(p.head.method, "POST");
  EXPECT_EQ(p.head.target, "/v1/g-lower?pretty");
  EXPECT_EQ(p.head.host, "127.0.0.1:8080");
  EXPECT_EQ(p.head.content_type, "application/json");
  EXPECT_EQ(p.head.content_length, 2u);
  EXPECT_EQ(p.head.request_id, "trace-1");
  EXPECT_EQ(p.head.origin, "https://app.example");
  EXPECT_EQ(p.head.fields, 6);
  EXPECT_TRUE(p.head.keep_alive);
}

// --max-header-bytes counts the request line and every field, whichever way the bytes arrive:
// in one read, a long target beside a long field; in reads that end just past each field.
TEST(RequestParser, HeaderBytesCountedHoweverTheyArrive) {
  const std::string line = "GET /healthz?" + std::string(1000, 'a') + " HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  const std::string fits = line + "X-Pad: " + std::string(900, 'b') + "\r\n\r\n";
  ASSERT_LT(fits.size(), 2048u);
  EXPECT_FALSE(Parse(fits).ec);
  const std::string over = line + "X-Pad: " + std::string(1100, 'b') + "\r\n\r\n";  // each part below 2048
  Parsed p = Parse(over);
  EXPECT_EQ(p.ec, http::error::header_limit);
  EXPECT_EQ(p.reply.status, 431);
  EXPECT_EQ(TypeOf(p.reply), "urn:dob-robust:problem:header-fields-too-large");
  std::string many = "GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  for (int i = 0; i < 30; ++i) many += "X-" + std::to_string(i) + ": " + std::string(100, 'c') + "\r\n";
  many += "\r\n";
  for (std::size_t chunk : {1u, 7u, 112u, 113u, 512u, 100000u}) {
    EXPECT_EQ(Parse(many, chunk).ec, http::error::header_limit) << "reads of " << chunk;
  }
  // The field count, apart from the bytes.
  std::string fields = "GET /healthz HTTP/1.1\r\nHost: a\r\n";
  for (int i = 0; i < 31; ++i) fields += "X: 1\r\n";
  EXPECT_FALSE(Parse(fields + "\r\n").ec);  // 32 fields
  p = Parse(fields + "Y: 1\r\n\r\n");
  EXPECT_TRUE(p.head.fields == 33 && p.ec == http::error::header_limit);
  EXPECT_NE(Json::parse(p.reply.body)["detail"].get<std::string>().find("--max-header-fields"), std::string::npos);
}

// RFC 9112 §3.2.2: a server accepts the absolute form; its authority is the host.
TEST(RequestParser, AbsoluteFormTargets) {
  Parsed p = Parse("GET http://127.0.0.1:8080/healthz?x HTTP/1.1\r\nHost: evil.example\r\n\r\n");
  ASSERT_FALSE(p.ec);
  EXPECT_EQ(p.head.target, "/healthz?x");
  EXPECT_EQ(p.head.host, "127.0.0.1:8080");
  EXPECT_EQ(p.head.path(), "/healthz");
  p = Parse("GET HTTPS://localhost HTTP/1.1\r\n\r\n");
  ASSERT_FALSE(p.ec);
  EXPECT_EQ(p.head.target, "/");
  EXPECT_EQ(p.head.host, "localhost");
  EXPECT_TRUE(p.head.has_host);
  p = Parse("GET ftp://a/b HTTP/1.1\r\nHost: a\r\n\r\n");  // not http: kept as sent (then a 404)
  EXPECT_EQ(p.head.target, "ftp://a/b");
}

TEST(RequestParser, ParseErrorsAndTheirReplies) {
  const struct {
    const char* name;
    std::string bytes;
    int status;
    const char* type;
  } cases[] = {
      {"bare LF", "GET /healthz HTTP/1.1\nHost: 127.0.0.1\n\n", 400, "bad-request"},
      {"HTTP/2.0", "GET /healthz HTTP/2.0\r\nHost: 127.0.0.1\r\n\r\n", 505, "http-version-not-supported"},
      {"HTTP/9.9", "GET /healthz HTTP/9.9\r\n\r\n", 505, "http-version-not-supported"},
      {"no version", "GET /healthz\r\n\r\n", 400, "bad-request"},
      {"space before the colon", "GET / HTTP/1.1\r\nHost : a\r\n\r\n", 400, "bad-request"},
      {"negative length", "POST / HTTP/1.1\r\nHost: a\r\nContent-Length: -1\r\n\r\n", 400, "bad-request"},
      {"two lengths", "POST / HTTP/1.1\r\nHost: a\r\nContent-Length: 1\r\nContent-Length: 1\r\n\r\nx", 400, "bad-request"},
      {"two hosts", "GET / HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n", 400, "bad-request"},
  };
  for (const auto& c : cases) {
    Parsed p = Parse(c.bytes);
    ASSERT_TRUE(p.ec) << c.name;
    EXPECT_EQ(p.reply.status, c.status) << c.name << ": " << p.ec.message();
    EXPECT_EQ(TypeOf(p.reply), std::string("urn:dob-robust:problem:") + c.type) << c.name;
  }
}

}  // namespace
}  // namespace dob
