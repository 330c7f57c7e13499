// Tests of server/http_server.h through a real socket on 127.0.0.1: routes, problem replies,
// limits, recovery after bad input and concurrent clients.
#include "server/http_server.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "bad_requests.h"

namespace dob {
namespace {

using testing::Json;

// One server for the whole suite, on a free port, 4 worker threads, no access log.
class HttpServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    HttpServerOptions options;
    options.threads = 4;
    options.access_log = false;
    server_ = new HttpServer(options);
    StatusOr<int> port = server_->Bind("127.0.0.1", 0);
    ASSERT_TRUE(port.ok()) << port.status().message();
    port_ = *port;
    thread_ = new std::thread([] { server_->Serve(); });
    ASSERT_TRUE(server_->WaitUntilRunning(5000));
  }
  static void TearDownTestSuite() {
    server_->Stop();
    thread_->join();
    delete thread_;
    delete server_;
  }

  static std::unique_ptr<httplib::Client> NewClient() {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port_);
    c->set_connection_timeout(5);
    c->set_read_timeout(30);
    c->set_write_timeout(30);
    return c;
  }

  // Posts the paper case and returns "" when the reply is the correct answer, else why not.
  static std::string CheckGoodRequest(httplib::Client& client) {
    auto res = client.Post("/v1/g-lower", testing::kPaperRequest, "application/json");
    if (!res) return "no reply: " + httplib::to_string(res.error());
    if (res->status != 200) return "status " + std::to_string(res->status) + ": " + res->body.substr(0, 300);
    if (res->get_header_value("Content-Type").rfind("application/json", 0) != 0) {
      return "content type " + res->get_header_value("Content-Type");
    }
    Json j = Json::parse(res->body, nullptr, false);
    if (!j.is_object() || !j["g_lower"].is_number()) return "no g_lower in " + res->body.substr(0, 300);
    const double g = j["g_lower"].get<double>();
    if (std::fabs(g - testing::kPaperOuterGLower) > 1e-12 * testing::kPaperOuterGLower) {
      return "g_lower " + std::to_string(g);
    }
    return "";
  }

  static HttpServer* server_;
  static std::thread* thread_;
  static int port_;
};
HttpServer* HttpServerTest::server_ = nullptr;
std::thread* HttpServerTest::thread_ = nullptr;
int HttpServerTest::port_ = 0;

// POST /v1/g-lower with the paper case: 200 application/json, g_lower 24.0173230361747.
TEST_F(HttpServerTest, PaperCase) {
  auto client = NewClient();
  EXPECT_EQ(CheckGoodRequest(*client), "");
}

// GET /healthz: 200 {"status": "ok"}.
TEST_F(HttpServerTest, Health) {
  auto client = NewClient();
  auto res = client->Get("/healthz");
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(Json::parse(res->body, nullptr, false).value("status", ""), "ok");
}

void ExpectProblemReply(const httplib::Result& res, int status) {
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  EXPECT_EQ(res->status, status);
  EXPECT_EQ(res->get_header_value("Content-Type").rfind("application/problem+json", 0), 0u)
      << res->get_header_value("Content-Type");
  Json p = Json::parse(res->body, nullptr, false);
  ASSERT_TRUE(p.is_object()) << res->body;
  EXPECT_EQ(p["status"], status);
  EXPECT_TRUE(p["title"].is_string());
  EXPECT_TRUE(p["detail"].is_string());
}

// "?pretty" indents the response; the answer is the same.
TEST_F(HttpServerTest, PrettyParameter) {
  auto client = NewClient();
  auto res = client->Post("/v1/g-lower?pretty", testing::kPaperRequest, "application/json");
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  EXPECT_EQ(res->status, 200);
  EXPECT_NE(res->body.find("\n  \""), std::string::npos);
  Json j = Json::parse(res->body, nullptr, false);
  ASSERT_TRUE(j.is_object());
  EXPECT_LE(std::fabs(j["g_lower"].get<double>() - testing::kPaperOuterGLower), 1e-12 * testing::kPaperOuterGLower);
}

// The numeric path over HTTP: method "numeric" with margins and plots answers 200 with the
// numeric bound near the exact one; a bad plots field is a 400 problem pointing at it, and the
// server answers the next good request.
TEST_F(HttpServerTest, NumericRequestThenBadPlotsThenGood) {
  auto client = NewClient();
  Json body = Json::parse(testing::kPaperRequest);
  body["method"] = "numeric";
  body["margins"] = {{"g0", {100}}};
  body["plots"] = {{"points", 16}};
  auto res = client->Post("/v1/g-lower", body.dump(), "application/json");
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  ASSERT_EQ(res->status, 200) << res->body;
  Json j = Json::parse(res->body, nullptr, false);
  ASSERT_TRUE(j.is_object());
  EXPECT_LE(std::fabs(j["g_lower"].get<double>() - testing::kPaperOuterGLower), 1e-8 * testing::kPaperOuterGLower);
  EXPECT_FALSE(j["exact"].get<bool>());
  EXPECT_NEAR(j["margins"][0]["inner"].get<double>(), 41.0 / 39, 1e-12);
  EXPECT_FALSE(j["plots"]["mikhailov"].empty());

  body["plots"] = {{"points", 1}};
  auto bad = client->Post("/v1/g-lower", body.dump(), "application/json");
  ExpectProblemReply(bad, 400);
  EXPECT_EQ(Json::parse(bad->body, nullptr, false)["pointer"], "/plots/points");
  EXPECT_EQ(CheckGoodRequest(*client), "");
}

// An unknown route is a 404 problem, for GET and POST.
TEST_F(HttpServerTest, UnknownRouteIs404Problem) {
  auto client = NewClient();
  ExpectProblemReply(client->Get("/v2/g-lower"), 404);
  ExpectProblemReply(client->Post("/nowhere", "{}", "application/json"), 404);
  EXPECT_EQ(CheckGoodRequest(*client), "");
}

// GET on the POST route is a 405 problem.
TEST_F(HttpServerTest, WrongMethodIs405Problem) {
  auto client = NewClient();
  auto res = client->Get("/v1/g-lower");
  ExpectProblemReply(res, 405);
  if (res) {
    EXPECT_EQ(res->get_header_value("Allow"), "POST, OPTIONS");
  }
  EXPECT_EQ(CheckGoodRequest(*client), "");
}

// A body above 1 MiB is a 413 problem; the server then still answers.
TEST_F(HttpServerTest, OversizedBodyIs413Problem) {
  auto client = NewClient();
  ExpectProblemReply(client->Post("/v1/g-lower", testing::BodyTooLarge().body, "application/json"), 413);
  EXPECT_EQ(CheckGoodRequest(*client), "");
  auto fresh = NewClient();
  EXPECT_EQ(CheckGoodRequest(*fresh), "");
}

// Malformed JSON is a 400 problem; the next request on the same client is answered correctly.
TEST_F(HttpServerTest, MalformedThenGood) {
  auto client = NewClient();
  ExpectProblemReply(client->Post("/v1/g-lower", R"({"plant": )", "application/json"), 400);
  EXPECT_EQ(CheckGoodRequest(*client), "");
}

// Every bad input of the shared list gets its problem over HTTP, and a good request after it
// is still answered correctly.
TEST_F(HttpServerTest, EveryBadInputThenGood) {
  auto client = NewClient();
  for (const testing::BadCase& c : testing::AllBadCases()) {
    auto res = client->Post("/v1/g-lower", c.body, "application/json");
    ASSERT_TRUE(res) << c.name << ": " << httplib::to_string(res.error());
    EXPECT_EQ(testing::MismatchWithCase(c, res->status, res->get_header_value("Content-Type"), res->body), "")
        << c.name << "\n  reply " << res->status << ": " << res->body.substr(0, 400);
    EXPECT_EQ(CheckGoodRequest(*client), "") << "after " << c.name;
  }
}

// 4 client threads × 25 requests at once: every answer is correct.
TEST_F(HttpServerTest, ConcurrentClients) {
  constexpr int kThreads = 4, kRequests = 25;
  std::atomic<int> good{0};
  std::vector<std::string> first_error(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      auto client = NewClient();
      for (int i = 0; i < kRequests; ++i) {
        std::string why = CheckGoodRequest(*client);
        if (why.empty()) {
          ++good;
        } else if (first_error[static_cast<std::size_t>(t)].empty()) {
          first_error[static_cast<std::size_t>(t)] = why;
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(good.load(), kThreads * kRequests);
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(first_error[static_cast<std::size_t>(t)], "") << "thread " << t;
}

// With several I/O threads (each connection on a strand of its own) and 8 clients at once, mixing
// analyses, probes and refusals on kept connections: every answer is right.
TEST(HttpServerIoThreadsTest, SeveralIoThreadsServeConcurrentClients) {
  HttpServerOptions options;
  options.threads = 3;
  options.access_log = false;
  options.operations.io_threads = 3;
  HttpServer server(options);
  StatusOr<int> port = server.Bind("127.0.0.1", 0);
  ASSERT_TRUE(port.ok()) << port.status().message();
  std::thread serving([&] { server.Serve(); });
  ASSERT_TRUE(server.WaitUntilRunning(5000));
  std::atomic<int> good{0};
  std::vector<std::thread> clients;
  for (int t = 0; t < 8; ++t) {
    clients.emplace_back([&] {
      httplib::Client c("127.0.0.1", *port);
      c.set_read_timeout(30);
      for (int i = 0; i < 15; ++i) {
        auto answer = c.Post("/v1/g-lower", testing::kPaperRequest, "application/json");
        auto health = c.Get("/healthz");
        auto missing = c.Get("/nowhere");
        if (answer && answer->status == 200 && answer->body.find("\"g_lower\":24.0173230361747") != std::string::npos &&
            health && health->status == 200 && missing && missing->status == 404) {
          ++good;
        }
      }
    });
  }
  for (auto& c : clients) c.join();
  EXPECT_EQ(good.load(), 8 * 15);
  server.Stop();
  serving.join();
}

// Bind on a port another server holds fails with a Status: two servers must not silently share
// (and split the connections of) one port.
TEST(HttpServerBindTest, BusyPortFails) {
  HttpServerOptions options;
  options.access_log = false;
  HttpServer first(options), second(options);
  StatusOr<int> port = first.Bind("127.0.0.1", 0);
  ASSERT_TRUE(port.ok()) << port.status().message();
  StatusOr<int> again = second.Bind("127.0.0.1", *port);
  EXPECT_FALSE(again.ok()) << "a second server bound port " << *port << " while the first holds it";
}

}  // namespace
}  // namespace dob
