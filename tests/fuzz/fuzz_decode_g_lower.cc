// libFuzzer harness: the POST /v1/g-lower decoder (proto/request.h) under small limits.
// Invariants: never throws, never crashes; refuses only with InvalidArgument, LimitExceeded or
// Unsupported (with a message); decoding the text and decoding its parsed tree agree.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.h"
#include "proto/json_reader.h"
#include "proto/request.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  static const dob::DecodeLimits limits = dob::fuzz::SmallDecodeLimits();

  const dob::StatusOr<dob::GLowerRequest> request = dob::DecodeGLowerRequest(body, limits);
  dob::fuzz::CheckDecodeStatus(request.status(), body);

  dob::fuzz::CheckTextAndTreeAgree(body, request, limits.json,
                                   [&](const dob::JsonNode& root) { return dob::DecodeGLowerRequest(root, limits); });
  if (request.ok()) {
    // What the decoder promises beyond "ok": the analysis-option lists stay within their caps
    // is Analyze()'s check, but the interval coefficients it produced must be ordered.
    for (const auto* poly : {&request->problem.plant.numerator, &request->problem.plant.denominator}) {
      for (const dob::CoefficientRange& c : poly->ascending) {
        if (c.hi < c.lo) dob::fuzz::Finding("decoded an interval with hi < lo", body);
      }
    }
  }
  return 0;
}
