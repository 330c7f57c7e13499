#include "server/operations.h"

#include <dirent.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <thread>

#include "proto/response.h"
#include "server/version.h"

namespace dob {
namespace {

// Adds the origins of a comma list; each "*" or http(s)://host[:port] without a path.
Status AddOrigins(const std::string& list, const std::string& source, std::vector<std::string>& origins) {
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    std::string origin = list.substr(start, end - start);
    origin.erase(0, origin.find_first_not_of(" \t"));
    origin.erase(origin.find_last_not_of(" \t") + 1);
    std::transform(origin.begin(), origin.end(), origin.begin(), [](unsigned char c) { return std::tolower(c); });
    if (!origin.empty()) {
      const std::size_t scheme = origin.find("://");
      const bool http = origin.rfind("http://", 0) == 0 || origin.rfind("https://", 0) == 0;
      const bool ok = origin == "*" || (http && scheme != std::string::npos && origin.size() > scheme + 3 &&
                                        origin.find('/', scheme + 3) == std::string::npos);
      if (!ok) {
        return InvalidArgument(source + ": \"" + origin + "\" is not an origin (\"*\" or scheme://host[:port], no path)");
      }
      if (std::find(origins.begin(), origins.end(), origin) == origins.end()) origins.push_back(origin);
    }
    start = end + 1;
  }
  return Status::Ok();
}

std::string FormatDouble(double x) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : std::string("0");
}

std::string LabelValue(std::string_view v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}


// The integer flags: name (without "--"), its environment variable, range and field.
struct IntFlag {
  const char* name;
  const char* env;
  long long min, max;
  int OperationsConfig::*field;
  long long OperationsConfig::*wide_field;
};
constexpr IntFlag kIntFlags[] = {
    {"max-inflight", "DOB_MAX_INFLIGHT", 1, 100000, &OperationsConfig::max_inflight, nullptr},
    {"shutdown-delay-ms", "DOB_SHUTDOWN_DELAY_MS", 0, 600000, &OperationsConfig::shutdown_delay_ms, nullptr},
    {"keep-alive-requests", "DOB_KEEP_ALIVE_REQUESTS", 1, 1000000, &OperationsConfig::keep_alive_requests, nullptr},
    {"max-connections", "DOB_MAX_CONNECTIONS", 1, 1000000, &OperationsConfig::max_connections, nullptr},
    {"io-threads", "DOB_IO_THREADS", 1, 64, &OperationsConfig::io_threads, nullptr},
    {"header-timeout-ms", "DOB_HEADER_TIMEOUT_MS", 1, 3600000, &OperationsConfig::header_timeout_ms, nullptr},
    {"idle-timeout-ms", "DOB_IDLE_TIMEOUT_MS", 1, 3600000, &OperationsConfig::idle_timeout_ms, nullptr},
    {"body-timeout-ms", "DOB_BODY_TIMEOUT_MS", 1, 3600000, &OperationsConfig::body_timeout_ms, nullptr},
    {"body-min-rate", "DOB_BODY_MIN_RATE", 1, 1LL << 30, &OperationsConfig::body_min_rate, nullptr},
    {"write-timeout-ms", "DOB_WRITE_TIMEOUT_MS", 1, 3600000, &OperationsConfig::write_timeout_ms, nullptr},
    {"max-header-bytes", "DOB_MAX_HEADER_BYTES", 256, 1 << 20, &OperationsConfig::max_header_bytes, nullptr},
    {"max-header-fields", "DOB_MAX_HEADER_FIELDS", 4, 10000, &OperationsConfig::max_header_fields, nullptr},
    {"body-budget-bytes", "DOB_BODY_BUDGET_BYTES", 1024, 1LL << 40, nullptr, &OperationsConfig::body_budget_bytes},
};

Status ParseWide(const std::string& text, long long min, long long max, const std::string& source, long long& out) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < min || v > max) {
    return InvalidArgument(source + " must be an integer from " + std::to_string(min) + " to " + std::to_string(max) +
                           ", got \"" + text + "\"");
  }
  out = v;
  return Status::Ok();
}

Status ApplyIntFlag(const IntFlag& f, const std::string& text, const std::string& source, OperationsConfig& config) {
  long long v = 0;
  DOB_RETURN_IF_ERROR(ParseWide(text, f.min, f.max, source, v));
  if (f.field) config.*f.field = static_cast<int>(v);
  if (f.wide_field) config.*f.wide_field = v;
  return Status::Ok();
}

}  // namespace

Status OperationsConfig::Validate() const {
  for (const IntFlag& f : kIntFlags) {
    const long long v = f.field ? this->*f.field : this->*f.wide_field;
    if (v < f.min || v > f.max) {
      return InvalidArgument(std::string("--") + f.name + " must be from " + std::to_string(f.min) + " to " +
                             std::to_string(f.max));
    }
  }
  if (retry_after_seconds < 0) return InvalidArgument("Retry-After must not be negative");
  return Status::Ok();
}

Status ApplyOperationsFlags(std::vector<std::string>& args, OperationsConfig& config) {
  for (const IntFlag& f : kIntFlags) {
    if (const char* v = std::getenv(f.env)) DOB_RETURN_IF_ERROR(ApplyIntFlag(f, v, f.env, config));
  }
  if (const char* v = std::getenv("DOB_ALLOWED_HOSTS")) config.allowed_hosts = v;
  std::vector<std::string> env_origins;
  if (const char* v = std::getenv("DOB_CORS_ORIGINS")) DOB_RETURN_IF_ERROR(AddOrigins(v, "DOB_CORS_ORIGINS", env_origins));
  std::vector<std::string> flag_origins;
  bool origins_by_flag = false;

  struct Flag {
    std::string name;
    std::function<Status(const std::string&)> apply;
  };
  std::vector<Flag> flags = {
      {"--cors-origin",
       [&](const std::string& v) {
         origins_by_flag = true;
         return AddOrigins(v, "--cors-origin", flag_origins);
       }},
      {"--allowed-hosts",
       [&](const std::string& v) {
         config.allowed_hosts = v;
         return Status::Ok();
       }},
  };
  for (const IntFlag& f : kIntFlags) {
    const std::string name = std::string("--") + f.name;
    flags.push_back({name, [&config, &f, name](const std::string& v) { return ApplyIntFlag(f, v, name, config); }});
  }
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    bool consumed = false;
    for (const Flag& f : flags) {
      const std::string& name = f.name;
      if (a == name) {
        if (i + 1 >= args.size()) return InvalidArgument(name + " needs a value");
        DOB_RETURN_IF_ERROR(f.apply(args[++i]));
        consumed = true;
      } else if (a.rfind(name + "=", 0) == 0) {
        DOB_RETURN_IF_ERROR(f.apply(a.substr(name.size() + 1)));
        consumed = true;
      }
      if (consumed) break;
    }
    if (!consumed) rest.push_back(a);
  }
  args = std::move(rest);
  config.cors_origins = origins_by_flag ? flag_origins : env_origins;  // flags win
  return config.Validate();
}

std::string OperationsFlagsHelp() {
  return "  --max-inflight N      analyses queued or running at once (default 64; beyond: 503 + Retry-After)\n"
         "  --max-connections N   open connections (default 10000; beyond: 503 + Retry-After, then close)\n"
         "  --io-threads N        threads owning the connections (default 1)\n"
         "  --allowed-hosts LIST  Host header values answered (comma list, \"*\" for any; default: the bound\n"
         "                        address and localhost, any host when bound to 0.0.0.0 or ::)\n"
         "  --cors-origin O       allow browser calls from origin O (repeatable or a comma list; \"*\" for any; default none)\n"
         "  --header-timeout-ms N a request's header must arrive within N ms of its first byte (default 10000; 408)\n"
         "  --body-timeout-ms N   its body within N ms plus 1 s per --body-min-rate bytes (default 10000; 408)\n"
         "  --body-min-rate N     bytes per second of that rate floor (default 16384)\n"
         "  --idle-timeout-ms N   close a kept connection idle this long (default 5000)\n"
         "  --write-timeout-ms N  close a connection whose answer makes no progress this long (default 10000)\n"
         "  --max-header-bytes N  request line and header fields (default 16384; 431)\n"
         "  --max-header-fields N header fields (default 100; 431)\n"
         "  --body-budget-bytes N request bodies held at once across connections (default 268435456; 503)\n"
         "  --keep-alive-requests N  requests per keep-alive connection before it is closed (default 1000)\n"
         "  --shutdown-delay-ms N on SIGTERM, answer /readyz 503 this long before closing the listener (default 0)\n"
         "  Each also reads DOB_<NAME> from the environment (DOB_MAX_INFLIGHT, DOB_ALLOWED_HOSTS, DOB_CORS_ORIGINS, ...).\n";
}

std::string SanitizeRequestId(std::string_view header) {
  std::string out;
  for (char c : header) {
    if (out.size() >= kMaxRequestIdLength) break;
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || std::string_view("-_.:/+=@").find(c) != std::string_view::npos;
    if (keep) out += c;
  }
  return out;
}

std::string NewRequestId() {
  thread_local std::mt19937_64 random([] {
    std::random_device device;
    std::seed_seq seed{device(), device(), device(), device(),
                       static_cast<unsigned>(std::hash<std::thread::id>()(std::this_thread::get_id())),
                       static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count())};
    return std::mt19937_64(seed);
  }());
  // Hex digits by table: snprintf took about 1.7 µs of every request (perf, load test).
  static constexpr char kHex[] = "0123456789abcdef";
  std::string id(32, '0');
  for (int half = 0; half < 2; ++half) {
    std::uint64_t bits = random();
    for (int i = 15; i >= 0; --i, bits >>= 4) id[static_cast<std::size_t>(half * 16 + i)] = kHex[bits & 15];
  }
  return id;
}

std::string CorsAllowOrigin(const OperationsConfig& config, std::string_view origin) {
  if (origin.empty() || config.cors_origins.empty()) return "";
  for (const std::string& allowed : config.cors_origins) {
    if (allowed == "*") return "*";
    if (allowed.size() == origin.size() &&
        std::equal(allowed.begin(), allowed.end(), origin.begin(),
                   [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); })) {
      return std::string(origin);
    }
  }
  return "";
}

std::string_view RouteLabel(std::string_view path) {
  for (std::string_view route : kRoutes) {
    if (path == route) return route;
  }
  return "other";
}

void ServiceMetrics::RecordRequest(std::string_view route, int status, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++requests_[{route, status}];
  Histogram& h = durations_[route];
  for (std::size_t b = 0; b < kDurationBuckets.size(); ++b) {
    if (seconds <= kDurationBuckets[b]) {
      ++h.buckets[b];
      break;
    }
  }
  ++h.count;
  h.sum += seconds;
}

void ServiceMetrics::AddBatchLines(std::size_t results, std::size_t errors, std::size_t skipped) {
  std::lock_guard<std::mutex> lock(mutex_);
  batch_results_ += results;
  batch_errors_ += errors;
  batch_skipped_ += skipped;
}

std::string ServiceMetrics::RenderPrometheus(const ServiceGauges& g) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string out;
  out += "# HELP dob_requests_total HTTP requests answered, by route and status.\n";
  out += "# TYPE dob_requests_total counter\n";
  for (const auto& [key, n] : requests_) {
    out += "dob_requests_total{route=\"" + LabelValue(key.first) + "\",status=\"" + std::to_string(key.second) + "\"} " +
           std::to_string(n) + "\n";
  }
  out += "# HELP dob_request_duration_seconds Time from the request line to the last byte of the answer.\n";
  out += "# TYPE dob_request_duration_seconds histogram\n";
  for (const auto& [route, h] : durations_) {
    const std::string label = "route=\"" + LabelValue(route) + "\"";
    std::uint64_t cumulative = 0;
    for (std::size_t b = 0; b < kDurationBuckets.size(); ++b) {
      cumulative += h.buckets[b];
      out += "dob_request_duration_seconds_bucket{" + label + ",le=\"" + FormatDouble(kDurationBuckets[b]) + "\"} " +
             std::to_string(cumulative) + "\n";
    }
    out += "dob_request_duration_seconds_bucket{" + label + ",le=\"+Inf\"} " + std::to_string(h.count) + "\n";
    out += "dob_request_duration_seconds_sum{" + label + "} " + FormatDouble(h.sum) + "\n";
    out += "dob_request_duration_seconds_count{" + label + "} " + std::to_string(h.count) + "\n";
  }
  const auto family = [&out](const char* name, const char* type, const char* help) {
    out += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n";
  };
  const auto single = [&](const char* name, const char* type, const char* help, long long value) {
    family(name, type, help);
    out += std::string(name) + " " + std::to_string(value) + "\n";
  };
  single("dob_inflight_requests", "gauge", "Requests from their first byte to their last.", g.inflight_requests);
  family("dob_connections", "gauge", "Open connections by state (idle, reading a request, processing it, writing the answer).");
  for (std::size_t i = 0; i < kConnectionStateNames.size(); ++i) {
    out += "dob_connections{state=\"" + std::string(kConnectionStateNames[i]) + "\"} " + std::to_string(g.connections[i]) + "\n";
  }
  single("dob_connections_accepted_total", "counter", "Connections accepted since start.", g.connections_accepted);
  family("dob_analyses", "gauge", "Analyses (requests and batch lines) queued for a worker or running; at most --max-inflight are admitted.");
  out += "dob_analyses{state=\"queued\"} " + std::to_string(g.analyses_queued) + "\n";
  out += "dob_analyses{state=\"running\"} " + std::to_string(g.analyses_running) + "\n";
  single("dob_workers", "gauge", "Analysis worker threads (--threads).", g.workers);
  family("dob_rejected_total", "counter", "Requests or connections answered 503 for load, by the limit reached.");
  for (std::size_t i = 0; i < kRejectReasonNames.size(); ++i) {
    out += "dob_rejected_total{reason=\"" + std::string(kRejectReasonNames[i]) + "\"} " + std::to_string(g.rejected[i]) + "\n";
  }
  family("dob_timeouts_total", "counter", "Connections timed out, by phase (header and body: answered 408; write and idle: closed).");
  for (std::size_t i = 0; i < kTimeoutPhaseNames.size(); ++i) {
    out += "dob_timeouts_total{phase=\"" + std::string(kTimeoutPhaseNames[i]) + "\"} " + std::to_string(g.timeouts[i]) + "\n";
  }
  single("dob_body_bytes_reserved", "gauge", "Request body bytes held now, across connections.", g.body_bytes_reserved);
  single("dob_body_budget_bytes", "gauge", "The limit of request body bytes held at once (--body-budget-bytes).", g.body_budget_bytes);
  out += "# HELP dob_batch_lines_total Lines of POST /v1/batch, by outcome (skipped: the client left or stopped reading first).\n";
  out += "# TYPE dob_batch_lines_total counter\n";
  out += "dob_batch_lines_total{outcome=\"result\"} " + std::to_string(batch_results_) + "\n";
  out += "dob_batch_lines_total{outcome=\"error\"} " + std::to_string(batch_errors_) + "\n";
  out += "dob_batch_lines_total{outcome=\"skipped\"} " + std::to_string(batch_skipped_) + "\n";
  single("dob_ready", "gauge", "1 while serving, 0 once shutdown has begun.", g.ready ? 1 : 0);
  return out;
}

namespace {

// Reads /proc/self/stat fields 14 (utime), 15 (stime), 22 (starttime), 23 (vsize), 24 (rss).
// The command name (field 2) may hold spaces and parentheses: fields are counted after the last ')'.
bool ReadStat(ProcessStats& p) {
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  if (!f) return false;
  char buf[2048];
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  buf[n] = '\0';
  const char* at = std::strrchr(buf, ')');
  if (!at) return false;
  std::vector<std::string> fields;
  std::istringstream in(at + 2);  // field 3 on
  std::string field;
  while (in >> field) fields.push_back(field);
  if (fields.size() < 22) return false;
  const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
  const long page = sysconf(_SC_PAGESIZE);
  p.cpu_seconds = (std::stod(fields[11]) + std::stod(fields[12])) / tick;  // fields 14, 15
  const double start_ticks = std::stod(fields[19]);                        // field 22
  p.virtual_bytes = std::stoll(fields[20]);                                // field 23
  p.resident_bytes = std::stoll(fields[21]) * page;                        // field 24
  // Boot time (btime in /proc/stat) + start ticks = the start in epoch seconds.
  if (std::FILE* s = std::fopen("/proc/stat", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, s)) {
      if (std::strncmp(line, "btime ", 6) == 0) {
        p.start_time_seconds = std::strtod(line + 6, nullptr) + start_ticks / tick;
        break;
      }
    }
    std::fclose(s);
  }
  return true;
}

}  // namespace

ProcessStats ReadProcessStats() {
  ProcessStats p;
  ReadStat(p);
  if (DIR* dir = opendir("/proc/self/fd")) {
    long long count = 0;
    while (const dirent* e = readdir(dir)) {
      if (e->d_name[0] != '.') ++count;
    }
    closedir(dir);
    p.open_fds = count - 1;  // the listing's own descriptor
  }
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) == 0) p.max_fds = static_cast<long long>(limit.rlim_cur);
  return p;
}

HttpReply HandleReady(bool ready) {
  if (ready) return {200, kJsonContentType, R"({"status":"ready"})"};
  return ProblemReply(InvalidArgument("shutting down: in-flight requests finish, new ones should go elsewhere"), 503);
}

HttpReply HandleMetrics(const ServiceMetrics& metrics, const ServiceGauges& gauges) {
  std::string text = metrics.RenderPrometheus(gauges);
  const ProcessStats p = ReadProcessStats();
  const auto series = [&text](const char* name, const char* type, const char* help, const std::string& value) {
    text += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n" + name + " " + value + "\n";
  };
  series("process_cpu_seconds_total", "counter", "Total user and system CPU time spent in seconds.", FormatDouble(p.cpu_seconds));
  series("process_resident_memory_bytes", "gauge", "Resident memory size in bytes.", std::to_string(p.resident_bytes));
  series("process_virtual_memory_bytes", "gauge", "Virtual memory size in bytes.", std::to_string(p.virtual_bytes));
  series("process_open_fds", "gauge", "Number of open file descriptors.", std::to_string(p.open_fds));
  series("process_max_fds", "gauge", "Maximum number of open file descriptors.", std::to_string(p.max_fds));
  series("process_start_time_seconds", "gauge", "Start time of the process since unix epoch in seconds.",
         FormatDouble(p.start_time_seconds));
  text += "# HELP dob_build_info The version of dob-server (the value is always 1).\n# TYPE dob_build_info gauge\n";
  text += "dob_build_info{version=\"" + LabelValue(DobVersion()) + "\"} 1\n";
  return {200, kPrometheusContentType, std::move(text)};
}

HttpReply OverloadReply(const OperationsConfig& config, RejectReason reason) {
  std::string what;
  switch (reason) {
    case RejectReason::kConnections:
      what = std::to_string(config.max_connections) + " connections are open (--max-connections)";
      break;
    case RejectReason::kAnalyses:
      what = std::to_string(config.max_inflight) + " analyses are queued or running (--max-inflight)";
      break;
    case RejectReason::kBodyBudget:
      what = "the request bodies held across connections would exceed " + std::to_string(config.body_budget_bytes) +
             " bytes (--body-budget-bytes)";
      break;
  }
  HttpReply reply = ProblemReply(LimitExceeded("overloaded: " + what + "; retry after " +
                                               std::to_string(config.retry_after_seconds) + " s"),
                                 503);
  reply.headers.emplace_back("Retry-After", std::to_string(config.retry_after_seconds));
  return reply;
}

}  // namespace dob
