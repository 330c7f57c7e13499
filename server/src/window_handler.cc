#include "server/window_handler.h"

#include "proto/window_request.h"
#include "proto/window_response.h"
#include "proto/wire_pointer.h"

namespace dob {

HttpReply HandleWindow(std::string_view body, const ServiceConfig& config, bool pretty) {
  return HandleWindow(body, config, Deadline::In(config.time_limit), pretty);
}

HttpReply HandleWindow(std::string_view body, const ServiceConfig& config, const Deadline& deadline, bool pretty) {
  if (std::optional<HttpReply> refusal = OversizedBodyReply(body, config)) return *refusal;
  StatusOr<WindowRequest> request = DecodeWindowRequest(body, config.decode, deadline);
  if (!request.ok()) return ProblemReply(request.status());
  const WrittenDegrees written = WrittenDegreesOf(request->base.problem);
  StatusOr<WindowResult> result = AnalyzeWindow({request->base.problem, std::move(request->constraints)},
                                                AnalysisOptionsFor(request->base, config, deadline));
  if (!result.ok()) return ProblemReply(WireStatus(result.status(), written));
  StatusOr<std::string> encoded = EncodeWindowResult(*result, pretty ? 2 : -1, deadline);
  if (!encoded.ok()) return ProblemReply(encoded.status());
  return {200, kJsonContentType, std::move(encoded).value()};
}

}  // namespace dob
