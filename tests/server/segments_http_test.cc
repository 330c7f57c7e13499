// How dob-server's responses leave the socket (server/http_server.h: "each answer is one
// gathered write"): every response, the first of a connection included, is one TCP segment,
// counted by the client's own kernel (tcpi_data_segs_in of TCP_INFO). A head written apart from
// its body would count two. Its own file: <linux/tcp.h> (the kernel's full tcp_info) cannot
// meet httplib.h's <netinet/tcp.h> in one translation unit.
#include <arpa/inet.h>
#include <linux/tcp.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "bad_requests.h"
#include "serving_server.h"

namespace dob {
namespace {

class Connection {
 public:
  explicit Connection(int port) : fd_(socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~Connection() { close(fd_); }
  bool connected() const { return connected_; }

  // Sends one keep-alive request and reads its whole response (head, then Content-Length bytes);
  // "" when it did not come within 20 s.
  std::string RoundTrip(const std::string& method, const std::string& path, const std::string& body) {
    const std::string request = method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n" +
                                "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
    if (send(fd_, request.data(), request.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(request.size())) return "";
    std::string received;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < end) {
      const std::size_t head = received.find("\r\n\r\n");
      if (head != std::string::npos) {
        const std::size_t at = received.find("Content-Length: ");
        if (at != std::string::npos && at < head) {
          const std::size_t length = std::strtoul(received.c_str() + at + 16, nullptr, 10);
          if (received.size() >= head + 4 + length) return received;
        }
      }
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 50) <= 0) continue;
      char buf[16384];
      const ssize_t n = recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) return "";
      received.append(buf, static_cast<std::size_t>(n));
    }
    return "";
  }

  // Segments with data this end has received so far.
  unsigned DataSegmentsIn() const {
    tcp_info info{};
    socklen_t length = sizeof info;
    if (getsockopt(fd_, IPPROTO_TCP, TCP_INFO, &info, &length) != 0) return 0;
    return info.tcpi_data_segs_in;
  }

 private:
  int fd_;
  bool connected_ = false;
};

TEST(ResponseSegmentsHttp, OneSegmentPerResponseOnAKeptConnection) {
  testing::ServingServer server;
  ASSERT_NE(server.port(), 0);
  {
    Connection c(server.port());
    ASSERT_TRUE(c.connected());
    ASSERT_EQ(c.RoundTrip("GET", "/healthz", "").rfind("HTTP/1.1 200", 0), 0u);
    const unsigned first = c.DataSegmentsIn();
    EXPECT_EQ(first, 1u) << "the first response: head and body in one write";
    constexpr unsigned kKept = 20;
    for (unsigned i = 0; i < kKept; ++i) {
      const bool analysis = i % 2 == 1;
      const std::string answer = analysis ? c.RoundTrip("POST", "/v1/g-lower", testing::kPaperRequest)
                                          : c.RoundTrip("GET", "/healthz", "");
      ASSERT_EQ(answer.rfind("HTTP/1.1 200", 0), 0u) << i << ": " << answer.substr(0, 200);
      if (analysis) {
        EXPECT_NE(answer.find("\"g_lower\":24.0173"), std::string::npos);
      }
    }
    // One per response; written apart, head and body would be two.
    const unsigned kept = c.DataSegmentsIn() - first;
    EXPECT_EQ(kept, kKept);
  }
}

}  // namespace
}  // namespace dob
