// Shared by the libFuzzer harnesses (docs/assurance.md):
// small limits so that one input runs in milliseconds, and the invariants every harness checks.
//
// A violated invariant calls Finding(), which prints what was wrong and aborts: libFuzzer then
// saves the input as crash-<sha1> and the run fails. An exception escaping a harness is a
// finding too (std::terminate → abort): every public function of ours promises "never throws".
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "base/status.h"
#include "proto/family_request.h"
#include "proto/json_reader.h"
#include "proto/request.h"
#include "server/handlers.h"

namespace dob::fuzz {

[[noreturn]] inline void Finding(const std::string& what, std::string_view input) {
  std::fprintf(stderr, "FUZZ FINDING: %s\ninput (%zu bytes): %.*s\n", what.c_str(), input.size(),
               static_cast<int>(input.size() > 2000 ? 2000 : input.size()), input.data());
  std::abort();
}

// Limits of the wire (body, JSON depth, number text): small, but each seed fits.
inline DecodeLimits SmallDecodeLimits() {
  DecodeLimits d;
  d.json.max_bytes = 4096;
  d.json.max_depth = 12;
  d.number.max_length = 64;   // also the longest expression text of /v1/family
  d.number.max_exponent = 30;
  return d;
}

// Limits of the analysis: degree 8, 4 parameters, 200 ms.
inline ServiceConfig SmallServiceConfig() {
  ServiceConfig c;
  c.decode = SmallDecodeLimits();
  c.analysis.limits.max_degree = 8;
  c.analysis.limits.max_parameters = 4;
  c.analysis.limits.max_dob_order = 3;
  c.analysis.limits.max_edge_parameters = 4;
  c.time_limit = std::chrono::milliseconds(200);
  return c;
}

inline FamilyDecodeLimits SmallFamilyDecodeLimits() {
  const ServiceConfig c = SmallServiceConfig();
  FamilyDecodeLimits f{c.decode, c.analysis.limits, {}};
  f.expression.max_terms = 500;
  f.expression.max_work = 50'000;
  return f;
}

// A decoder may refuse an input only as invalid, over a limit or unsupported; Internal (a caught
// library exception) or DeadlineExceeded is a finding: the harnesses decode without a deadline
// (Deadline::Never(), the decoders' default), so nothing may run out of time there.
inline void CheckDecodeStatus(const Status& status, std::string_view input) {
  switch (status.code()) {
    case StatusCode::kOk:
    case StatusCode::kInvalidArgument:
    case StatusCode::kLimitExceeded:
    case StatusCode::kUnsupported:
      break;
    default:
      Finding(std::string("decoder returned ") + StatusCodeName(status.code()) + ": " + status.message(), input);
  }
  if (!status.ok() && status.message().empty()) Finding("an error Status without a message", input);
}

// The text decoder and the parsed-tree decoder must agree: `from_text` is the text decoder's
// answer, `from_tree(root)` decodes the tree ParseJson gives for the same body (under `json`).
template <class Request, class FromTree>
void CheckTextAndTreeAgree(std::string_view body, const StatusOr<Request>& from_text, const JsonLimits& json,
                           const FromTree& from_tree) {
  const StatusOr<JsonNode> root = ParseJson(body, json);
  CheckDecodeStatus(root.status(), body);
  if (root.ok()) {
    const StatusOr<Request> again = from_tree(*root);
    if (again.status().code() != from_text.status().code()) {
      Finding("text and tree decoders disagree: " + from_text.status().message() + " vs " + again.status().message(),
              body);
    }
  } else if (from_text.ok()) {
    Finding("the decoder accepted text that ParseJson refuses: " + root.status().message(), body);
  }
}

}  // namespace dob::fuzz
