#include "server/http_server.h"

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "proto/response.h"
#include "server/detail/http_ops.h"
#include "server/family_handler.h"
#include "server/sweep_handler.h"
#include "server/static_handler.h"

namespace dob {
namespace {

void Send(httplib::Response& res, const HttpReply& reply) {
  res.status = reply.status;
  res.set_content(reply.body, reply.content_type.c_str());
}

}  // namespace

struct HttpServer::Impl {
  HttpServerOptions options;
  std::unique_ptr<detail::HttpOperations> ops;  // admission, metrics, CORS, request ids (operations.h)
  httplib::Server server;
};

HttpServer::HttpServer(HttpServerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  httplib::Server& svr = impl_->server;
  const HttpServerOptions& opt = impl_->options;
  const int threads = opt.threads;
  impl_->ops = std::make_unique<detail::HttpOperations>(opt.operations, opt.access_log);
  detail::HttpOperations* ops = impl_->ops.get();
  svr.new_task_queue = [ops, threads] { return ops->NewTaskQueue(threads); };
  svr.set_pre_routing_handler([ops](const httplib::Request& req, httplib::Response& res) { return ops->PreRouting(req, res); });
  svr.set_post_routing_handler([ops](const httplib::Request& req, httplib::Response& res) { ops->PostRouting(req, res); });
  svr.set_logger([ops](const httplib::Request& req, const httplib::Response& res) { ops->Log(req, res); });
  svr.set_expect_100_continue_handler([ops, service = &opt.service](const httplib::Request& req, httplib::Response& res) {
    return ops->ExpectContinue(req, res, *service);
  });
  svr.set_tcp_nodelay(true);
  svr.set_keep_alive_max_count(static_cast<std::size_t>(opt.operations.keep_alive_requests));
  // httplib's default also sets SO_REUSEPORT, which lets a second server bind a port in use and
  // silently split its connections. Keep only SO_REUSEADDR (quick restarts).
  svr.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof(yes));
  });
  // One read limit for every route: the larger of the body and batch limits; each handler
  // then answers 413 above its own (HandleGLower at max_body_bytes, a batch at max_batch_bytes).
  const std::size_t max_payload = std::max(opt.service.decode.json.max_bytes, opt.service.batch.max_bytes);
  svr.set_payload_max_length(max_payload);
  svr.set_read_timeout(opt.io_timeout_seconds, 0);
  svr.set_write_timeout(opt.io_timeout_seconds, 0);

  const ServiceConfig* config = &impl_->options.service;
  svr.Post("/v1/g-lower", [config](const httplib::Request& req, httplib::Response& res) {
    Send(res, HandleGLower(req.body, *config, req.has_param("pretty")));
  });
  svr.Post("/v1/family", [config](const httplib::Request& req, httplib::Response& res) {
    Send(res, HandleFamily(req.body, *config, req.has_param("pretty")));
  });
  svr.Get("/healthz", [](const httplib::Request&, httplib::Response& res) { Send(res, HandleHealth()); });
  // GET / (the dashboard) and GET /openapi.json: documents compiled into the binary, with an ETag.
  const auto send_static = [](httplib::Response& res, const StaticReply& reply) {
    if (reply.status == 304) {
      res.status = 304;  // no body, no content type
    } else {
      Send(res, reply);
    }
    res.set_header("Cache-Control", reply.cache_control);
    res.set_header("ETag", reply.etag);
  };
  svr.Get("/", [send_static](const httplib::Request& req, httplib::Response& res) {
    send_static(res, HandleDashboard(req.get_header_value("If-None-Match")));
  });
  svr.Get("/openapi.json", [send_static](const httplib::Request& req, httplib::Response& res) {
    send_static(res, HandleOpenApi(req.get_header_value("If-None-Match")));
  });
  svr.Get("/v1/g-lower", [](const httplib::Request&, httplib::Response& res) {
    Send(res, ProblemReply(InvalidArgument("use POST with a JSON body; see README \"Request\""), 405));
    res.set_header("Allow", "POST");
  });
  // POST /v1/batch (NDJSON in, NDJSON streamed out), POST /v1/sweep, and the operations routes.
  svr.Post("/v1/batch", [ops, config](const httplib::Request& req, httplib::Response& res) {
    ops->StreamBatch(req, res, *config);
  });
  svr.Post("/v1/sweep", [config](const httplib::Request& req, httplib::Response& res) {
    Send(res, HandleSweep(req.body, *config, req.has_param("pretty")));
  });
  for (const char* post_only : {"/v1/batch", "/v1/sweep"}) {
    svr.Get(post_only, [](const httplib::Request& req, httplib::Response& res) {
      Send(res, ProblemReply(InvalidArgument("use POST " + req.path + "; see README"), 405));
      res.set_header("Allow", "POST");
    });
  }
  svr.Get("/readyz", [this, ops](const httplib::Request&, httplib::Response& res) {
    Send(res, HandleReady(ops->ready() && impl_->server.is_running()));
  });
  svr.Get("/metrics", [ops](const httplib::Request&, httplib::Response& res) {
    Send(res, HandleMetrics(ops->metrics(), ops->Gauges()));
  });
  svr.Options(".*", [ops](const httplib::Request& req, httplib::Response& res) { ops->Preflight(req, res); });

  svr.set_error_handler([max_payload](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 413 && res.body.empty()) {  // cpp-httplib's own (a handler's 413 has its body)
      Send(res, ProblemReply(LimitExceeded("the body exceeds the limit of " + std::to_string(max_payload) + " bytes"), 413));
    } else if (res.status == 404) {
      Send(res, ProblemReply(InvalidArgument("no route " + req.method + " " + req.path +
                                             "; routes: POST /v1/g-lower, POST /v1/family, POST /v1/batch, POST /v1/sweep, "
                                             "GET /healthz, GET /readyz, GET /metrics"),
                             404));
    } else if (res.body.empty()) {
      Send(res, ProblemReply(InvalidArgument("the request could not be served"), res.status));
    }
  });
  svr.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unexpected exception";
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    Send(res, ProblemReply(InternalError("internal fault: " + what), 500));
  });
}

HttpServer::~HttpServer() { Stop(); }

StatusOr<int> HttpServer::Bind(const std::string& host, int port) {
  if (port == 0) {
    int bound = impl_->server.bind_to_any_port(host);
    if (bound <= 0) return InvalidArgument("cannot bind " + host + " on any port");
    return bound;
  }
  if (!impl_->server.bind_to_port(host, port)) {
    return InvalidArgument("cannot bind " + host + ":" + std::to_string(port) + " (in use, or not an address of this machine)");
  }
  return port;
}

bool HttpServer::Serve() { return impl_->server.listen_after_bind(); }

void HttpServer::BeginShutdown() {
  if (impl_) impl_->ops->SetReady(false);
}

void HttpServer::Stop() {
  BeginShutdown();
  if (impl_ && impl_->server.is_running()) impl_->server.stop();
}

HttpServerStats HttpServer::Stats() const {
  const ServiceGauges g = impl_->ops->Gauges();
  return {g.inflight_requests, g.admitted_connections, g.queued_connections, g.rejected_connections, g.ready};
}

bool HttpServer::WaitUntilRunning(int timeout_ms) const {
  for (int waited = 0; waited < timeout_ms; waited += 5) {
    if (impl_->server.is_running()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return impl_->server.is_running();
}

}  // namespace dob
