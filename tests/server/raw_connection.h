// A plain TCP client for the HTTP tests: requests a library client cannot send (half of one,
// malformed framing, pipelined ones, one byte at a time), answers read as raw bytes, and the
// helpers that wait for the server without timing it: WaitFor polls a condition with a bound
// that only turns a hang into a failure.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace dob::testing {

// Polls `condition` every 5 ms; false after `bound_ms` (a test failure, not a measurement).
inline bool WaitFor(const std::function<bool()>& condition, int bound_ms = 20000) {
  for (int waited = 0; waited < bound_ms; waited += 5) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

class RawConnection {
 public:
  // Connects to 127.0.0.1:port. `receive_buffer` > 0 shrinks the socket's receive buffer first
  // (a client that cannot keep up).
  explicit RawConnection(int port, int receive_buffer = 0) {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    if (receive_buffer > 0) setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    const int one = 1;
    setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  ~RawConnection() { Close(); }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;

  bool connected() const { return connected_; }
  int fd() const { return fd_; }
  bool Send(const std::string& data) {
    std::size_t sent = 0;
    while (sent < data.size()) {
      ssize_t n = send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return false;
      sent += static_cast<std::size_t>(n);
    }
    return true;
  }
  // Reads until `done(received)` holds or the peer closes; bounded by `bound_ms`.
  std::string ReadUntil(const std::function<bool(const std::string&)>& done, int bound_ms = 20000) {
    std::string received;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(bound_ms);
    while (!done(received) && std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 50) <= 0) continue;
      char buf[16384];
      ssize_t n = recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) {
        closed_by_peer_ = true;
        break;
      }
      received.append(buf, static_cast<std::size_t>(n));
    }
    return received;
  }
  std::string ReadToEnd(int bound_ms = 20000) {
    return ReadUntil([](const std::string&) { return false; }, bound_ms);
  }
  // Reads one whole answer with a Content-Length body (or none, e.g. 204/304).
  std::string ReadAnswer(int bound_ms = 20000) {
    return ReadUntil([](const std::string& r) { return AnswerLength(r) != std::string::npos; }, bound_ms);
  }
  // True once the peer has closed (a read returned 0 or failed).
  bool closed_by_peer() const { return closed_by_peer_; }
  // Waits for the peer's close; true when it came within `bound_ms`.
  bool WaitForClose(int bound_ms) {
    ReadToEnd(bound_ms);
    return closed_by_peer_;
  }
  void Close() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
  }

  // The length of the first whole answer in `r` (head + Content-Length body), npos if incomplete.
  static std::size_t AnswerLength(const std::string& r) {
    const std::size_t head = r.find("\r\n\r\n");
    if (head == std::string::npos) return std::string::npos;
    std::size_t length = 0;
    const std::size_t field = r.find("\r\nContent-Length: ");
    if (field != std::string::npos && field < head) length = std::stoul(r.substr(field + 18));
    return r.size() >= head + 4 + length ? head + 4 + length : std::string::npos;
  }
  // Splits a stream of answers with Content-Length bodies.
  static std::vector<std::string> SplitAnswers(std::string r) {
    std::vector<std::string> out;
    for (std::size_t n; (n = AnswerLength(r)) != std::string::npos;) {
      out.push_back(r.substr(0, n));
      r.erase(0, n);
    }
    return out;
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool closed_by_peer_ = false;
};

// The status code of a raw answer ("HTTP/1.1 404 ..." → 404), 0 if there is none.
inline int StatusOf(const std::string& answer) {
  if (answer.size() < 12 || answer.rfind("HTTP/1.", 0) != 0) return 0;
  return std::atoi(answer.substr(9, 3).c_str());
}

// The body of a raw answer (after the head), "" without one.
inline std::string BodyOf(const std::string& answer) {
  const std::size_t head = answer.find("\r\n\r\n");
  return head == std::string::npos ? "" : answer.substr(head + 4);
}

// A field of a raw answer's head ("" when absent); `name` as the server writes it.
inline std::string FieldOf(const std::string& answer, const std::string& name) {
  const std::size_t head = answer.find("\r\n\r\n");
  const std::size_t at = answer.find("\r\n" + name + ": ");
  if (at == std::string::npos || at > head) return "";
  const std::size_t begin = at + 4 + name.size();
  return answer.substr(begin, answer.find("\r\n", begin) - begin);
}

// A request head with a body of `length` bytes (Content-Type `type`), closing the connection.
inline std::string RequestHead(const std::string& method, const std::string& path, std::size_t length,
                               const std::string& type = "application/json", bool close = true) {
  return method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: " + type +
         "\r\nContent-Length: " + std::to_string(length) + (close ? "\r\nConnection: close" : "") + "\r\n\r\n";
}

}  // namespace dob::testing
