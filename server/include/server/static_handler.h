// GET / (the dashboard) and GET /openapi.json (the API description) as plain functions, like
// handlers.h: tests call them without sockets, http_server.cc wires them to routes.
//
// Both serve a document compiled into the binary (server/src/detail/embedded.h): no file is read
// at run time, so they cannot fail and they allocate only the reply. The dashboard is one HTML
// page with inline CSS and JavaScript (no external script, style or font: it works offline) that
// posts to /v1/g-lower and draws the answer's plots as SVG; the OpenAPI document is
// proto/schema/openapi.json, checked against the decoders and encoders by
// tests/server/static_handler_test.cc.
//
// Caching: the documents change only with the binary, so each reply carries a strong ETag (a
// 64-bit FNV-1a hash of the bytes, in quotes) and `Cache-Control: no-cache` (a browser may keep
// the copy but revalidates it: a new server version is picked up at once, an unchanged one costs
// a 304 without a body).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "server/handlers.h"

namespace dob {

// An HttpReply plus the cache headers the route sets (Cache-Control, ETag). Passing it where an
// HttpReply is expected keeps status, content type and body.
struct StaticReply : HttpReply {
  std::string cache_control;
  std::string etag;
};

inline constexpr const char* kHtmlContentType = "text/html; charset=utf-8";

// GET /: 200 with the dashboard (text/html; charset=utf-8), or 304 with an empty body when
// `if_none_match` (the request's If-None-Match header, "" when absent) names the current ETag
// (or is "*"). Cost: one copy of the page (about 24 KB).
StaticReply HandleDashboard(std::string_view if_none_match = {});

// GET /openapi.json: 200 with the OpenAPI 3.1 document (application/json), or 304 as above.
// Cost: one copy of the document.
StaticReply HandleOpenApi(std::string_view if_none_match = {});

// The security headers of the dashboard's answers: a Content-Security-Policy that lets the
// page run only its own inline script and style (by their SHA-256, computed at build time),
// fetch only from this origin and be framed by no one (frame-ancestors 'none'; X-Frame-Options
// for older browsers), and no referrer. (Every answer also carries X-Content-Type-Options:
// nosniff, added by the transport.)
const std::vector<std::pair<std::string, std::string>>& DashboardSecurityHeaders();

}  // namespace dob
