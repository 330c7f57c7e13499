// Files compiled into the dob-server binary (server/CMakeLists.txt runs embed.cmake at build
// time; nothing is read from disk at run time). Private to server/: static_handler.cc serves them.
//
// Each function returns the file's bytes exactly (UTF-8 text), valid for the whole program, with
// no allocation and no failure mode. Cost: O(1).
#pragma once

#include <string_view>

namespace dob::embedded {

// server/dashboard/index.html with examples/paper-interval.json and examples/paper-affine.json
// inlined at its placeholders: the self-contained dashboard served at GET /.
std::string_view DashboardHtml();
// "sha256-<base64>" of the page's inline <script> and <style> blocks (its Content-Security-Policy).
std::string_view DashboardHtmlScriptHash();
std::string_view DashboardHtmlStyleHash();

// proto/schema/openapi.json: the OpenAPI 3.1 document served at GET /openapi.json.
std::string_view OpenApiJson();

}  // namespace dob::embedded
