// The problems the service answers with: which HTTP status a Status gets (the one table), and
// which kind of RFC 9457 problem a refusal is. The document's shape is the wire's
// (proto/response.h EncodeProblemDocument); the HTTP statuses are the transport's, here.
#pragma once

#include <string>
#include <string_view>

#include "base/status.h"
#include "proto/response.h"

namespace dob {

// HTTP status for a Status code — the one table: InvalidArgument 400, LimitExceeded 422
// (413 is the server's answer to an oversized body), Unsupported 422, DeadlineExceeded 504,
// Internal 500.
int HttpStatusFor(const Status& status);

// The kind of the problem for `status` answered with `http_status`. The type is
// urn:dob-robust:problem:<code> from the Status, except for the transport's own refusals, whose
// type names their kind: 404 not-found, 405 method-not-allowed, 408 request-timeout, 411
// length-required, 413 payload-too-large, 415 unsupported-media-type, 417 expectation-failed,
// 421 misdirected-request, 431 header-fields-too-large, 503 unavailable, 505
// http-version-not-supported. A non-empty `type` names the kind instead (e.g. "bad-request" for
// a malformed HTTP message, which no Status code describes).
ProblemType ProblemTypeFor(const Status& status, int http_status, std::string_view type = {});

// The problem document of `status` answered with `http_status` (compact for indent < 0).
std::string EncodeProblem(const Status& status, int http_status, int indent = -1, std::string_view type = {});
inline std::string EncodeProblem(const Status& status) { return EncodeProblem(status, HttpStatusFor(status)); }

}  // namespace dob
