// The NDJSON wire of POST /v1/batch and dob-analyze --batch (docs/api.md "Batch").
//
// Input: one POST /v1/g-lower body per line (newline-delimited JSON, "\n" or "\r\n"), with one
// optional extra top-level member "id" — a string or a number — that is echoed back and removed
// before the request is decoded (the decoder rejects unknown fields). Lines that are empty or
// only white space are skipped; the others keep their 1-based line number in the input.
// Output: one line per non-blank input line, in input order, each a JSON object
//   {"id": <id as written, or null>, "line": <n>, "result": <the POST /v1/g-lower response>}
//   {"id": <id as written, or null>, "line": <n>, "error":  <the problem /v1/g-lower would answer>}
// with no newline inside (the embedded documents are compact JSON).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "proto/request.h"

namespace dob {

inline constexpr const char* kNdjsonContentType = "application/x-ndjson";

// A non-blank input line: its 1-based number in the input and its text (a view into the body,
// without the line break).
struct BatchLine {
  int number = 0;
  std::string_view text;
};

// Splits an NDJSON body into its non-blank lines, in order. A trailing "\r" is dropped from each
// line. Never fails; cost linear in the body.
std::vector<BatchLine> SplitBatchLines(std::string_view body);

// One decoded line: the id as JSON text ("null" when absent or unreadable) and the request, or
// the Status the line fails with (pointer into the line, "/id" for a bad id). A line longer
// than limits.json.max_bytes is LimitExceeded. `deadline` as for DecodeGLowerRequest. Never
// throws; cost that of DecodeGLowerRequest.
struct BatchLineRequest {
  std::string id_json = "null";
  StatusOr<GLowerRequest> request = InvalidArgument("not decoded");
};
BatchLineRequest DecodeBatchLine(std::string_view text, const DecodeLimits& limits = {},
                                 const Deadline& deadline = Deadline::Never());

// The output line for an answered line; `result_json` is the compact g-lower response.
std::string EncodeBatchResult(std::string_view id_json, int line, std::string_view result_json);
// The output line for a line that failed; `problem_json` is a compact RFC 9457 problem.
std::string EncodeBatchError(std::string_view id_json, int line, std::string_view problem_json);

// Does a Content-Type header name application/x-ndjson (parameters such as "; charset=utf-8"
// allowed, case-insensitive)?
bool IsNdjsonContentType(std::string_view content_type);

}  // namespace dob
