// A dob-server of a test's own: bound to a free 127.0.0.1 port, serving on a thread of its own
// until the object is destroyed (Stop, then join). Construction failures are test failures.
#pragma once

#include <gtest/gtest.h>

#include <thread>
#include <utility>

#include "server/http_server.h"

namespace dob::testing {

class ServingServer {
 public:
  // `threads` worker threads, no access log.
  static HttpServerOptions Quiet(int threads = 4) {
    HttpServerOptions options;
    options.threads = threads;
    options.access_log = false;
    return options;
  }
  explicit ServingServer(HttpServerOptions options = Quiet()) : server_(std::move(options)) {
    StatusOr<int> port = server_.Bind("127.0.0.1", 0);
    EXPECT_TRUE(port.ok()) << port.status().message();
    port_ = port.ok() ? *port : 0;
    thread_ = std::thread([this] { served_ = server_.Serve(); });
    EXPECT_TRUE(server_.WaitUntilRunning(5000));
  }
  ~ServingServer() {
    server_.Stop();
    thread_.join();
  }
  ServingServer(const ServingServer&) = delete;
  ServingServer& operator=(const ServingServer&) = delete;

  HttpServer& server() { return server_; }
  int port() const { return port_; }
  // For a test that stops the server itself: waits for Serve() to return.
  void JoinAfterStop() {
    thread_.join();
    thread_ = std::thread([] {});
  }
  bool served() const { return served_; }  // Serve()'s result, once it has returned

 private:
  HttpServer server_;
  int port_ = 0;
  std::thread thread_;
  bool served_ = false;
};

}  // namespace dob::testing
