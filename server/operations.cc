#include "server/operations.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <thread>

#include "proto/response.h"

namespace dob {
namespace {

Status ParseInt(const std::string& text, long min, long max, const std::string& source, int& out) {
  char* end = nullptr;
  long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < min || v > max) {
    return InvalidArgument(source + " must be an integer from " + std::to_string(min) + " to " + std::to_string(max) +
                           ", got \"" + text + "\"");
  }
  out = static_cast<int>(v);
  return Status::Ok();
}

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

}  // namespace

Status OperationsConfig::Validate() const {
  if (max_inflight < 1 || max_inflight > 100000) return InvalidArgument("--max-inflight must be from 1 to 100000");
  if (retry_after_seconds < 0) return InvalidArgument("Retry-After must not be negative");
  if (shutdown_delay_ms < 0 || shutdown_delay_ms > 600000) return InvalidArgument("--shutdown-delay-ms must be from 0 to 600000");
  if (keep_alive_requests < 1 || keep_alive_requests > 1000000) {
    return InvalidArgument("--keep-alive-requests must be from 1 to 1000000");
  }
  return Status::Ok();
}

Status ApplyOperationsFlags(std::vector<std::string>& args, OperationsConfig& config) {
  if (const char* v = std::getenv("DOB_MAX_INFLIGHT")) DOB_RETURN_IF_ERROR(ParseInt(v, 1, 100000, "DOB_MAX_INFLIGHT", config.max_inflight));
  if (const char* v = std::getenv("DOB_SHUTDOWN_DELAY_MS")) {
    DOB_RETURN_IF_ERROR(ParseInt(v, 0, 600000, "DOB_SHUTDOWN_DELAY_MS", config.shutdown_delay_ms));
  }
  if (const char* v = std::getenv("DOB_KEEP_ALIVE_REQUESTS")) {
    DOB_RETURN_IF_ERROR(ParseInt(v, 1, 1000000, "DOB_KEEP_ALIVE_REQUESTS", config.keep_alive_requests));
  }
  std::vector<std::string> env_origins;
  if (const char* v = std::getenv("DOB_CORS_ORIGINS")) DOB_RETURN_IF_ERROR(AddOrigins(v, "DOB_CORS_ORIGINS", env_origins));
  std::vector<std::string> flag_origins;
  bool origins_by_flag = false;

  struct Flag {
    const char* name;
    std::function<Status(const std::string&)> apply;
  };
  const std::vector<Flag> flags = {
      {"--max-inflight", [&](const std::string& v) { return ParseInt(v, 1, 100000, "--max-inflight", config.max_inflight); }},
      {"--shutdown-delay-ms",
       [&](const std::string& v) { return ParseInt(v, 0, 600000, "--shutdown-delay-ms", config.shutdown_delay_ms); }},
      {"--keep-alive-requests",
       [&](const std::string& v) { return ParseInt(v, 1, 1000000, "--keep-alive-requests", config.keep_alive_requests); }},
      {"--cors-origin",
       [&](const std::string& v) {
         origins_by_flag = true;
         return AddOrigins(v, "--cors-origin", flag_origins);
       }},
  };
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    bool consumed = false;
    for (const Flag& f : flags) {
      const std::string name = f.name;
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
  return "  --max-inflight N      connections admitted at once, queued or served (default 64; beyond: 503 + Retry-After)\n"
         "  --cors-origin O       allow browser calls from origin O (repeatable or a comma list; \"*\" for any; default none)\n"
         "  --shutdown-delay-ms N on SIGTERM, answer /readyz 503 this long before closing the listener (default 0)\n"
         "  --keep-alive-requests N  requests per keep-alive connection before it is closed (default 1000)\n"
         "  Also DOB_MAX_INFLIGHT, DOB_CORS_ORIGINS, DOB_SHUTDOWN_DELAY_MS, DOB_KEEP_ALIVE_REQUESTS.\n";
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
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(random()),
                static_cast<unsigned long long>(random()));
  return buf;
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
  ++requests_[{std::string(route), status}];
  Histogram& h = durations_[std::string(route)];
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
  const auto single = [&out](const char* name, const char* type, const char* help, long long value) {
    out += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n" + name + " " +
           std::to_string(value) + "\n";
  };
  single("dob_inflight_requests", "gauge", "Requests being read, analysed or written.", g.inflight_requests);
  single("dob_admitted_connections", "gauge",
         "Connections admitted (waiting for a worker or being served); at most --max-inflight.", g.admitted_connections);
  single("dob_queued_connections", "gauge", "Admitted connections waiting for a worker thread.", g.queued_connections);
  single("dob_rejected_connections_total", "counter", "Connections beyond --max-inflight, answered 503.",
         g.rejected_connections);
  out += "# HELP dob_batch_lines_total Lines of POST /v1/batch, by outcome (skipped: the client left first).\n";
  out += "# TYPE dob_batch_lines_total counter\n";
  out += "dob_batch_lines_total{outcome=\"result\"} " + std::to_string(batch_results_) + "\n";
  out += "dob_batch_lines_total{outcome=\"error\"} " + std::to_string(batch_errors_) + "\n";
  out += "dob_batch_lines_total{outcome=\"skipped\"} " + std::to_string(batch_skipped_) + "\n";
  single("dob_ready", "gauge", "1 while serving, 0 once shutdown has begun.", g.ready ? 1 : 0);
  return out;
}

HttpReply HandleReady(bool ready) {
  if (ready) return {200, kJsonContentType, R"({"status":"ready"})"};
  return ProblemReply(InvalidArgument("shutting down: in-flight requests finish, new ones should go elsewhere"), 503);
}

HttpReply HandleMetrics(const ServiceMetrics& metrics, const ServiceGauges& gauges) {
  return {200, kPrometheusContentType, metrics.RenderPrometheus(gauges)};
}

HttpReply OverloadReply(const OperationsConfig& config) {
  return ProblemReply(LimitExceeded("overloaded: " + std::to_string(config.max_inflight) +
                                    " connections are already admitted (--max-inflight); retry after " +
                                    std::to_string(config.retry_after_seconds) + " s"),
                      503);
}

}  // namespace dob
