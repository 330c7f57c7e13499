// POST /v1/family as a plain function: decode → AnalyzeFamily → encode (docs/api.md "POST /v1/family").
// Tests call it without sockets; http_server.cc wires it to the route and dob-analyze --family
// to the CLI. The limits are the service's (ServiceConfig): body size, JSON depth, number and
// expression text, degree, parameters, deadline.
#pragma once

#include <string_view>

#include "server/handlers.h"

namespace dob {

// 200 with the answer, 413 for an oversized body, otherwise the problem for the Status
// (HttpStatusFor). `pretty` indents the JSON.
// `deadline` is the request's own (504 once it passes); without it, one of config.time_limit
// starts now.
HttpReply HandleFamily(std::string_view body, const ServiceConfig& config, const Deadline& deadline, bool pretty = false);
HttpReply HandleFamily(std::string_view body, const ServiceConfig& config, bool pretty = false);

}  // namespace dob
