#include "server/family_handler.h"

#include "proto/family_request.h"
#include "proto/family_response.h"
#include "proto/wire_pointer.h"
#include "solvers/family_analysis.h"

namespace dob {

HttpReply HandleFamily(std::string_view body, const ServiceConfig& config, bool pretty) {
  return HandleFamily(body, config, Deadline::In(config.time_limit), pretty);
}

HttpReply HandleFamily(std::string_view body, const ServiceConfig& config, const Deadline& deadline, bool pretty) {
  if (std::optional<HttpReply> refusal = OversizedBodyReply(body, config)) return *refusal;
  StatusOr<FamilyRequest> request = DecodeFamilyRequest(body, {config.decode, config.analysis.limits, {}}, deadline);
  if (!request.ok()) return ProblemReply(request.status());
  FamilyOptions options{config.analysis.limits, deadline, request->method, request->margin, {}};
  const WrittenDegrees written = WrittenDegreesOf(request->problem);
  StatusOr<FamilyResult> result = AnalyzeFamily(request->problem, options);
  if (!result.ok()) return ProblemReply(WireStatus(result.status(), written));
  StatusOr<std::string> encoded = EncodeFamilyResult(*result, written, pretty ? 2 : -1, deadline);
  if (!encoded.ok()) return ProblemReply(encoded.status());
  return {200, kJsonContentType, std::move(encoded).value()};
}

}  // namespace dob
