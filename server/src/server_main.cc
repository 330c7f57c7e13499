// dob-server: the HTTP service. Usage: dob-server [--host H] [--port P] [--threads N] [limits]
// [operations: --max-inflight N, --cors-origin O, --shutdown-delay-ms N]
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <pthread.h>
#include <chrono>
#include <string_view>
#include <thread>

#include "server/config_flags.h"
#include "server/http_server.h"
#include "server/version.h"

int main(int argc, char** argv) {
  // --version before anything else reads flags or the environment (server/version.h).
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--version") {
      std::cout << "dob-server (dob-robust) " << dob::DobVersion() << std::endl;
      return std::cout ? 0 : 1;
    }
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  dob::HttpServerOptions options;
  if (const char* t = std::getenv("DOB_THREADS")) options.threads = std::atoi(t);
  dob::Status limits = dob::ApplyLimitFlags(args, options.service);
  if (limits.ok()) limits = dob::ApplyOperationsFlags(args, options.operations);
  if (!limits.ok()) {
    std::cerr << "dob-server: " << limits.message() << "\n";
    return 2;
  }
  std::string host = std::getenv("DOB_HOST") ? std::getenv("DOB_HOST") : "127.0.0.1";
  int port = std::getenv("DOB_PORT") ? std::atoi(std::getenv("DOB_PORT")) : 8080;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--host" && has_value) {
      host = args[++i];
    } else if (a == "--port" && has_value) {
      port = std::atoi(args[++i].c_str());
    } else if (a == "--threads" && has_value) {
      options.threads = std::atoi(args[++i].c_str());
    } else if (a == "--quiet") {
      options.access_log = false;
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: dob-server [--host H] [--port P] [--threads N] [--quiet] [limits]\n"
                   "  --host H              address to listen on (default 127.0.0.1, env DOB_HOST)\n"
                   "  --port P              port (default 8080, env DOB_PORT; 0 picks a free one)\n"
                   "  --threads N           analysis worker threads (default 4, env DOB_THREADS); connections are\n"
                   "                        served by --io-threads I/O threads and cost no worker while idle\n"
                   "  --quiet               no access log\n"
                << dob::LimitFlagsHelp() << dob::OperationsFlagsHelp();
      return 0;
    } else {
      std::cerr << "dob-server: unknown argument \"" << a << "\" (try --help)\n";
      return 2;
    }
  }
  if (options.threads < 1 || options.threads > 256) {
    std::cerr << "dob-server: --threads must be from 1 to 256\n";
    return 2;
  }
  if (port < 0 || port > 65535) {
    std::cerr << "dob-server: --port must be from 0 to 65535\n";
    return 2;
  }

  // SIGINT/SIGTERM: stop accepting, let in-flight requests finish, exit 0. SIGTERM first answers
  // /readyz 503 for --shutdown-delay-ms while still serving (a load balancer's cue).
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  dob::HttpServer server(options);
  dob::StatusOr<int> bound = server.Bind(host, port);
  if (!bound.ok()) {
    std::cerr << "dob-server: " << bound.status().message() << "\n";
    return 1;
  }
  const int shutdown_delay_ms = options.operations.shutdown_delay_ms;
  std::thread stopper([&server, signals, shutdown_delay_ms] {
    int received = 0;
    sigwait(&signals, &received);
    server.BeginShutdown();
    if (received == SIGTERM && shutdown_delay_ms > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(shutdown_delay_ms));
    }
    server.Stop();
  });
  stopper.detach();
  std::cerr << "dob-server listening on http://" << host << ":" << *bound << " (" << options.threads
            << " workers, " << options.operations.io_threads << " I/O thread"
            << (options.operations.io_threads == 1 ? "" : "s") << "); try: curl --json @examples/paper-interval.json http://"
            << host << ":" << *bound << "/v1/g-lower" << std::endl;
  bool ok = server.Serve();
  std::cerr << "dob-server stopped" << std::endl;
  return ok ? 0 : 1;
}
