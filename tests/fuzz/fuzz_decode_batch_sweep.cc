// libFuzzer harness: the decoders of POST /v1/batch (proto/batch.h: SplitBatchLines,
// DecodeBatchLine) and POST /v1/sweep (proto/sweep.h: DecodeSweepRequest, DecodeSweepPoint) under
// small limits (fuzz_common.h; batch lines ≤ 1 KiB so the line limit is reachable). The first
// byte picks the decoder: even ('b') batch, odd ('s') sweep; the rest is the body. The sweep caps
// (kMaxSweepPoints, kMaxSweepSteps) are constants, not limits: a grid may have 1001 points.
// Invariants: never throws, never crashes; refuses only with InvalidArgument, LimitExceeded or
// Unsupported, with a message and a field pointer "" or "/…". Batch: the lines are exactly the
// non-blank lines of the body, numbered from 1, one trailing "\r" dropped; a line over the byte
// limit is LimitExceeded; the id reads back as JSON, and without an id the line decodes as
// DecodeGLowerRequest does. Sweep: the path names a number in a base that decodes and asks for
// nothing a sweep does not report; "values" are the given ones, in order; a grid has steps + 1
// points with its ends, a linear one is exact and evenly spaced, a log one positive; a point
// decodes or fails below /base.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_common.h"
#include "proto/batch.h"
#include "proto/json_reader.h"
#include "proto/sweep.h"

namespace {

using dob::fuzz::Finding;

void CheckError(const dob::Status& status, std::string_view input) {
  dob::fuzz::CheckDecodeStatus(status, input);
  if (!status.ok() && !status.field().empty() && status.field()[0] != '/') {
    Finding("an error field that is not a JSON pointer: " + status.field(), input);
  }
}

void FuzzBatch(std::string_view body) {
  static const dob::DecodeLimits limits = [] {
    dob::DecodeLimits d = dob::fuzz::SmallDecodeLimits();
    d.json.max_bytes = 1024;
    return d;
  }();
  std::vector<dob::BatchLine> want;  // the contract of SplitBatchLines, written out
  int number = 0;
  for (std::size_t start = 0; start < body.size();) {
    const std::size_t end = std::min(body.find('\n', start), body.size());
    std::string_view text = body.substr(start, end - start);
    ++number;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (text.find_first_not_of(" \t\r") != std::string_view::npos) want.push_back({number, text});
    start = end + 1;
  }
  const std::vector<dob::BatchLine> lines = dob::SplitBatchLines(body);
  if (lines.size() != want.size()) Finding("SplitBatchLines found " + std::to_string(lines.size()) + " lines", body);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const dob::BatchLine& line = lines[i];
    if (line.number != want[i].number || line.text.data() != want[i].text.data() || line.text != want[i].text) {
      Finding("line " + std::to_string(i) + " is numbered " + std::to_string(line.number) + " or cut wrong", body);
    }
    const dob::BatchLineRequest r = dob::DecodeBatchLine(line.text, limits);
    CheckError(r.request.status(), body);
    if (line.text.size() > limits.json.max_bytes && r.request.status().code() != dob::StatusCode::kLimitExceeded) {
      Finding("a line over the byte limit was not LimitExceeded", body);
    }
    if (!dob::ParseJson(r.id_json).ok() || r.id_json.find('\n') != std::string::npos) {
      Finding("the echoed id is not one line of JSON: " + r.id_json, body);
    }
    if (r.request.status().field() == "/id" && r.id_json != "null") Finding("a bad id was echoed", body);
    if (r.id_json == "null" && r.request.status().field() != "/id") {  // no id: nothing removed
      const dob::StatusOr<dob::GLowerRequest> plain = dob::DecodeGLowerRequest(line.text, limits);
      if (plain.status().code() != r.request.status().code()) {
        Finding("without an id, DecodeBatchLine and DecodeGLowerRequest disagree: " + r.request.status().message() +
                    " vs " + plain.status().message(), body);
      }
    }
  }
}

void FuzzSweep(std::string_view body) {
  static const dob::DecodeLimits limits = dob::fuzz::SmallDecodeLimits();
  const dob::StatusOr<dob::SweepRequest> s = dob::DecodeSweepRequest(body, limits);
  CheckError(s.status(), body);
  if (!s.ok()) return;
  const std::vector<dob::SweepValue>& v = s->values;
  if (v.empty() || v.size() > dob::kMaxSweepPoints) Finding(std::to_string(v.size()) + " points", body);
  if (s->path.empty() || s->path[0] != '/' || dob::FindByPointer(s->base, s->path) == nullptr) {
    Finding("the path " + s->path + " names nothing in base", body);
  }
  if (!dob::DecodeGLowerRequest(s->base, limits).ok()) Finding("an accepted base does not decode", body);
  for (const char* unreported : {"at_g0", "margins", "cross_check", "plots"}) {
    if (s->base.Find(unreported) != nullptr) Finding(std::string("an accepted base asks for ") + unreported, body);
  }
  if (s->values_exact != (s->scale != "log")) Finding("values_exact is wrong for scale " + s->scale, body);
  const dob::JsonNode root = *dob::ParseJson(body, limits.json);  // it decoded, so it parses
  const dob::JsonNode& vary = *root.Find("vary");
  const auto read = [&](const dob::JsonNode& n) { return *dob::ParseRational(n.text, limits.number); };
  if (s->scale == "values") {
    const dob::JsonNode& given = *vary.Find("values");
    if (given.items.size() != v.size()) Finding("not one point per given value", body);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k].text != given.items[k].text || v[k].value != read(given.items[k])) {
        Finding("point " + std::to_string(k) + " is not the given value " + given.items[k].text, body);
      }
    }
  } else if (s->scale == "linear" || s->scale == "log") {
    const dob::Rational steps = read(*vary.Find("steps"));
    if (steps < 1 || steps > dob::kMaxSweepSteps || dob::Rational(static_cast<long>(v.size()) - 1) != steps) {
      Finding(std::to_string(v.size()) + " points for " + vary.Find("steps")->text + " steps", body);
    }
    if (v.front().value != read(*vary.Find("from")) || v.back().value != read(*vary.Find("to"))) {
      Finding("the grid does not run from `from` to `to`", body);
    }
    for (std::size_t k = 0; k < v.size(); ++k) {
      const dob::StatusOr<dob::Rational> text = dob::ParseRational(v[k].text);
      if (!text.ok() || *text != v[k].value) Finding("point " + std::to_string(k) + "'s text " + v[k].text, body);
      if (s->scale == "log" && v[k].value <= 0) Finding("a log grid point " + v[k].text + " <= 0", body);
      if (s->scale == "linear" && k > 0 && v[k].value - v[k - 1].value != v[1].value - v[0].value) {
        Finding("the linear grid is not evenly spaced at point " + std::to_string(k), body);
      }
    }
  } else {
    Finding("unknown scale " + s->scale, body);
  }
  for (const dob::SweepValue* value : {&v.front(), &v.back()}) {
    const dob::StatusOr<dob::GLowerRequest> point = dob::DecodeSweepPoint(*s, *value, limits);
    CheckError(point.status(), body);
    if (!point.ok() && point.status().field().rfind("/base", 0) != 0) {
      Finding("a point fails outside /base: " + point.status().field() + ": " + point.status().message(), body);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view body(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) {
    FuzzBatch(body);
  } else {
    FuzzSweep(body);
  }
  return 0;
}
