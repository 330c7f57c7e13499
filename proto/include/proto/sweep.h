// The wire of POST /v1/sweep (docs/api.md "Sweep"): one g-lower request analysed at many values of one
// of its numbers.
//
// Request: {"base": <a POST /v1/g-lower body>, "vary": V} with V one of
//   {"path": P, "values": [v, …]}                                    the values as given
//   {"path": P, "from": a, "to": b, "steps": n, "scale": "linear"}   a + (b−a)·k/n, k = 0…n
//   {"path": P, "from": a, "to": b, "steps": n, "scale": "log"}      a·(b/a)^(k/n), k = 0…n
// P is an RFC 6901 JSON pointer into `base` naming a number that is present there — a gain, a
// coefficient, one bound of an interval ("/plant/denominator/0/1"), the DOb order, … Values,
// `from` and `to` are numbers or numeric strings read exactly ("1/5", 0.2). `steps` counts the
// steps, so a grid has steps + 1 points, both ends included; "scale" defaults to "linear".
// A linear grid is exact (rational arithmetic); a log grid is numeric: its ends are a and b
// exactly, its inner points the shortest decimals that round-trip the doubles
// a·(b/a)^(k/n), each then read exactly (`values_exact: false` in the response says so).
//
// Limits: at most kMaxSweepPoints values (422 at /vary/values), steps from 1 to kMaxSweepSteps
// (400 below, 422 above, at /vary/steps), a log grid needs a, b > 0 (400 at /vary/from or
// /vary/to). `base` must decode as a g-lower request (its errors point below /base); it may not
// ask for at_g0, margins, cross_check or plots, which a sweep does not report (400 at that
// field: use POST /v1/batch for full responses).
//
// Response: {"path", "scale", "values_exact", "points": [point, …], "elapsed_ms"}, one point per
// value in order: {"value": exact text, "value_number": nearest double, "g_lower",
// "g_lower_exact", "stable_set", "exact"} — the same forms as the g-lower response's top-level
// members — or {"value", "value_number", "error": problem} when that point fails (its pointer
// below /base). A failing point never fails the sweep.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "proto/request.h"

namespace dob {

inline constexpr std::size_t kMaxSweepPoints = 1001;
inline constexpr int kMaxSweepSteps = 1000;

struct SweepValue {
  Rational value;
  std::string text;  // the exact value as reported: as written for "values", else ToString / a decimal
};

// A decoded sweep. `base` is the parsed base document, already checked to decode as a g-lower
// request; each point writes its value at `path` into a copy of it.
struct SweepRequest {
  JsonNode base;
  std::string path;
  std::string scale = "linear";  // "values", "linear" or "log"
  bool values_exact = true;      // false for a log grid
  std::vector<SweepValue> values;
};

// Decodes and checks a POST /v1/sweep body (the whole of it: base, path, grid). InvalidArgument /
// LimitExceeded with the pointer of the field; never throws. `deadline` as for
// DecodeGLowerRequest. Cost: parsing plus one decode of base plus the grid (linear in its size).
StatusOr<SweepRequest> DecodeSweepRequest(std::string_view body, const DecodeLimits& limits = {},
                                          const Deadline& deadline = Deadline::Never());

// The g-lower request of one point: `base` with `value` written at `path`, decoded. Errors
// point below "/base". `deadline` as for DecodeGLowerRequest. Cost: one copy of the base
// document and one decode.
StatusOr<GLowerRequest> DecodeSweepPoint(const SweepRequest& sweep, const SweepValue& value,
                                         const DecodeLimits& limits = {}, const Deadline& deadline = Deadline::Never());

// One point of the response (compact JSON object text). The exact forms are refined under
// `deadline` (as EncodeAnalysis): DeadlineExceeded once it passes.
StatusOr<std::string> EncodeSweepPoint(const SweepValue& value, const AnalysisResult& result,
                                       const Deadline& deadline = Deadline::Never());
std::string EncodeSweepPointError(const SweepValue& value, std::string_view problem_json);

// The response: `points` are EncodeSweepPoint/EncodeSweepPointError texts in order.
// `indent` < 0: compact; otherwise pretty-printed with that many spaces.
std::string EncodeSweep(const SweepRequest& sweep, const std::vector<std::string>& points, double elapsed_ms,
                        int indent = -1);

// The node `pointer` (RFC 6901) names in `root`, or nullptr when there is none ("" is root
// itself; "~0" and "~1" unescape to "~" and "/"; array indices are decimal without leading zeros).
const JsonNode* FindByPointer(const JsonNode& root, std::string_view pointer);
JsonNode* FindByPointer(JsonNode& root, std::string_view pointer);

}  // namespace dob
