// POST /v1/window as a plain function: decode → AnalyzeWindow → encode (docs/api.md
// "POST /v1/window", docs/window.md). Tests call it without sockets; http_server.cc wires it to the
// route and dob-analyze --window to the CLI. The limits are the service's (ServiceConfig).
#pragma once

#include <string_view>

#include "server/handlers.h"

namespace dob {

// 200 with the answer, 413 for an oversized body, otherwise the problem for the Status
// (HttpStatusFor) with the field's pointer. `pretty` indents the JSON. `deadline` is the
// request's own (504 once it passes); without it, one of config.time_limit starts now.
HttpReply HandleWindow(std::string_view body, const ServiceConfig& config, const Deadline& deadline, bool pretty = false);
HttpReply HandleWindow(std::string_view body, const ServiceConfig& config, bool pretty = false);

}  // namespace dob
