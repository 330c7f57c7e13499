// libFuzzer harness: the POST /v1/family decoder (proto/family_request.h) under small limits
// (degree 8, 4 parameters, expressions of at most 64 characters, 500 terms, 50,000 work units).
// Invariants: never throws, never crashes; refuses only with InvalidArgument, LimitExceeded or
// Unsupported (with a message); text and tree decoders agree; an accepted family respects the
// limits it was decoded under and its documented shape (boxes ordered, free range ordered,
// parameter names distinct).
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "fuzz_common.h"
#include "proto/family_request.h"
#include "proto/json_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  static const dob::FamilyDecodeLimits limits = dob::fuzz::SmallFamilyDecodeLimits();

  const dob::StatusOr<dob::FamilyRequest> request = dob::DecodeFamilyRequest(body, limits);
  dob::fuzz::CheckDecodeStatus(request.status(), body);

  dob::fuzz::CheckTextAndTreeAgree(body, request, limits.decode.json,
                                   [&](const dob::JsonNode& root) { return dob::DecodeFamilyRequest(root, limits); });
  if (!request.ok()) return 0;

  const dob::FamilyProblem& p = request->problem;
  if (p.coefficients.empty()) dob::fuzz::Finding("accepted an empty coefficient list", body);
  if (p.degree() > limits.problem.max_degree) dob::fuzz::Finding("accepted a degree above the limit", body);
  if (p.parameters.size() > static_cast<std::size_t>(limits.problem.max_parameters)) {
    dob::fuzz::Finding("accepted more parameters than the limit", body);
  }
  std::set<std::string> names;
  for (const dob::FamilyParameter& q : p.parameters) {
    if (q.hi < q.lo) dob::fuzz::Finding("decoded parameter " + q.name + " with hi < lo", body);
    if (!names.insert(q.name).second) dob::fuzz::Finding("two parameters named " + q.name, body);
  }
  if (p.free) {
    if (p.free->min && p.free->max && *p.free->max < *p.free->min) {
      dob::fuzz::Finding("decoded a free range with max < min", body);
    }
    if (names.count(p.free->name) != 0) dob::fuzz::Finding("free name clashes with a parameter", body);
  }
  return 0;
}
