#include "server/config_flags.h"

#include <cstdlib>
#include <functional>

namespace dob {
namespace {

struct LimitFlag {
  const char* name;  // without "--"
  const char* env;
  long min, max;
  std::function<void(ServiceConfig&, long)> apply;
};

const std::vector<LimitFlag>& Flags() {
  static const std::vector<LimitFlag> flags = {
      {"max-degree", "DOB_MAX_DEGREE", 1, 200, [](ServiceConfig& c, long v) { c.analysis.limits.max_degree = static_cast<int>(v); }},
      {"max-parameters", "DOB_MAX_PARAMETERS", 0, 30,
       [](ServiceConfig& c, long v) { c.analysis.limits.max_parameters = static_cast<int>(v); }},
      {"max-edge-parameters", "DOB_MAX_EDGE_PARAMETERS", 0, 20,
       [](ServiceConfig& c, long v) { c.analysis.limits.max_edge_parameters = static_cast<int>(v); }},
      {"max-body-bytes", "DOB_MAX_BODY_BYTES", 64, 64L << 20,
       [](ServiceConfig& c, long v) { c.decode.json.max_bytes = static_cast<std::size_t>(v); }},
      {"max-json-depth", "DOB_MAX_JSON_DEPTH", 4, 256, [](ServiceConfig& c, long v) { c.decode.json.max_depth = static_cast<int>(v); }},
      {"max-number-chars", "DOB_MAX_NUMBER_CHARS", 1, 1000000,
       [](ServiceConfig& c, long v) { c.decode.number.max_length = static_cast<std::size_t>(v); }},
      {"max-exponent", "DOB_MAX_EXPONENT", 1, 100000, [](ServiceConfig& c, long v) { c.decode.number.max_exponent = static_cast<int>(v); }},
      {"deadline-ms", "DOB_DEADLINE_MS", 1, 3600000,
       [](ServiceConfig& c, long v) { c.time_limit = std::chrono::milliseconds(v); }},
      {"batch-deadline-ms", "DOB_BATCH_DEADLINE_MS", 1, 86400000,
       [](ServiceConfig& c, long v) { c.batch.time_limit = std::chrono::milliseconds(v); }},
      {"max-batch-lines", "DOB_MAX_BATCH_LINES", 1, 1000000,
       [](ServiceConfig& c, long v) { c.batch.max_lines = static_cast<std::size_t>(v); }},
      {"max-batch-bytes", "DOB_MAX_BATCH_BYTES", 64, 1L << 30,
       [](ServiceConfig& c, long v) { c.batch.max_bytes = static_cast<std::size_t>(v); }},
      {"batch-workers", "DOB_BATCH_WORKERS", 1, 64, [](ServiceConfig& c, long v) { c.batch.workers = static_cast<int>(v); }},
  };
  return flags;
}

Status Apply(const LimitFlag& f, const std::string& text, ServiceConfig& config, const std::string& source) {
  char* end = nullptr;
  long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < f.min || v > f.max) {
    return InvalidArgument(source + " must be an integer from " + std::to_string(f.min) + " to " + std::to_string(f.max) +
                           ", got \"" + text + "\"");
  }
  f.apply(config, v);
  return Status::Ok();
}

}  // namespace

Status ApplyLimitFlags(std::vector<std::string>& args, ServiceConfig& config) {
  for (const auto& f : Flags()) {
    if (const char* v = std::getenv(f.env)) DOB_RETURN_IF_ERROR(Apply(f, v, config, f.env));
  }
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    bool consumed = false;
    for (const auto& f : Flags()) {
      const std::string flag = std::string("--") + f.name;
      if (a == flag) {
        if (i + 1 >= args.size()) return InvalidArgument(flag + " needs a value");
        DOB_RETURN_IF_ERROR(Apply(f, args[++i], config, flag));
        consumed = true;
      } else if (a.rfind(flag + "=", 0) == 0) {
        DOB_RETURN_IF_ERROR(Apply(f, a.substr(flag.size() + 1), config, flag));
        consumed = true;
      }
      if (consumed) break;
    }
    if (!consumed) rest.push_back(a);
  }
  args = std::move(rest);
  return config.Validate();
}

std::string LimitFlagsHelp() {
  return "  --max-degree N        characteristic-polynomial degree limit (default 40)\n"
         "  --max-parameters N    uncertain plant coefficients (default 12)\n"
         "  --max-edge-parameters N  uncertain parameters of an Edge-theorem family (default 7)\n"
         "  --max-body-bytes N    request body size (default 1048576)\n"
         "  --max-json-depth N    JSON nesting depth (default 32)\n"
         "  --max-number-chars N  characters of one number or expression (default 10000)\n"
         "  --max-exponent N      largest |exponent| of a number such as 1e-3 (default 400)\n"
         "  --deadline-ms N       time limit of one request, from its first byte to its last (default 10000;\n"
         "                        also of each batch line's and sweep point's analysis)\n"
         "  --batch-deadline-ms N time limit of one whole batch or sweep request to the server (default 300000;\n"
         "                        dob-analyze --batch has none: each line has --deadline-ms)\n"
         "  --max-batch-lines N   request lines of one batch (default 10000)\n"
         "  --max-batch-bytes N   body of one batch (default 67108864)\n"
         "  --batch-workers N     threads analysing one batch's lines or one sweep's points (default 2)\n"
         "  Each also reads DOB_MAX_DEGREE, DOB_MAX_PARAMETERS, ... from the environment.\n";
}

}  // namespace dob
