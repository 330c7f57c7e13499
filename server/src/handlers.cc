#include "server/handlers.h"

#include <optional>
#include <utility>

#include "proto/response.h"
#include "proto/wire_pointer.h"
#include "server/problem.h"

namespace dob {

Status ServiceConfig::Validate() const {
  DOB_RETURN_IF_ERROR(analysis.Validate());
  if (decode.json.max_bytes < 64) return InvalidArgument("the body limit must be at least 64 bytes");
  if (decode.json.max_depth < 4) return InvalidArgument("the JSON depth limit must be at least 4");
  if (batch.max_lines < 1 || batch.max_bytes < 1) return InvalidArgument("the batch limits must be at least 1");
  if (batch.workers < 1 || batch.workers > 64) return InvalidArgument("the batch workers must be from 1 to 64");
  if (batch.window < 1) return InvalidArgument("the batch window must be at least 1");
  if (batch.time_limit.count() < 1) return InvalidArgument("the batch time limit must be at least 1 ms");
  if (time_limit.count() < 1) return InvalidArgument("the time limit must be at least 1 ms");
  return Status::Ok();
}

HttpReply ProblemReply(const Status& status, int http_status) {
  return {http_status, kProblemContentType, EncodeProblem(status, http_status)};
}

std::optional<HttpReply> OversizedBodyReply(std::string_view body, const ServiceConfig& config) {
  if (body.size() <= config.decode.json.max_bytes) return std::nullopt;
  return ProblemReply(LimitExceeded("the body has " + std::to_string(body.size()) + " bytes; the limit is " +
                                    std::to_string(config.decode.json.max_bytes)),
                      413);
}

HttpReply HandleGLower(std::string_view body, const ServiceConfig& config, bool pretty) {
  return HandleGLower(body, config, Deadline::In(config.time_limit), pretty);
}

HttpReply HandleGLower(std::string_view body, const ServiceConfig& config, const Deadline& deadline, bool pretty) {
  if (std::optional<HttpReply> refusal = OversizedBodyReply(body, config)) return *refusal;
  StatusOr<GLowerRequest> request = DecodeGLowerRequest(body, config.decode, deadline);
  if (!request.ok()) return ProblemReply(request.status());
  return HandleGLowerRequest(*request, config, deadline, pretty);
}

AnalysisOptions AnalysisOptionsFor(const GLowerRequest& request, const ServiceConfig& config, const Deadline& deadline) {
  AnalysisOptions options = request.options;  // the request's own options, as decoded
  options.limits = config.analysis.limits;    // and the fields the service owns
  options.numeric = config.analysis.numeric;
  options.deadline = deadline;
  return options;
}

HttpReply HandleGLowerRequest(const GLowerRequest& request, const ServiceConfig& config, const Deadline& deadline,
                              bool pretty) {
  const WrittenDegrees written = WrittenDegreesOf(request.problem);
  StatusOr<AnalysisResult> result = Analyze(request.problem, AnalysisOptionsFor(request, config, deadline));
  if (!result.ok()) return ProblemReply(WireStatus(result.status(), written));
  std::optional<PlotData> plots;
  if (request.plots) {
    PlotOptions plot_options;
    plot_options.point_budget = *request.plots;
    for (const auto& list : {request.options.at_g0, request.options.margins_g0}) {
      for (const Rational& g0 : list) plot_options.at_g0.push_back(ToDouble(g0));
    }
    StatusOr<PlotData> made = MakePlots(*result, plot_options, deadline);
    if (!made.ok()) return ProblemReply(WireStatus(made.status(), written));
    plots = std::move(made).value();
  }
  StatusOr<std::string> body = EncodeAnalysis(*result, written, pretty ? 2 : -1, plots ? &*plots : nullptr, deadline);
  if (!body.ok()) return ProblemReply(body.status());
  return {200, kJsonContentType, std::move(body).value()};
}

HttpReply HandleHealth() { return {200, kJsonContentType, R"({"status":"ok"})"}; }

int ExitCodeFor(const Status& status) {
  switch (status.code()) {
    case StatusCode::kOk: return 0;
    case StatusCode::kInvalidArgument:
    case StatusCode::kUnsupported: return 2;
    case StatusCode::kLimitExceeded:
    case StatusCode::kDeadlineExceeded: return 3;
    case StatusCode::kInternal: return 1;
  }
  return 1;
}

}  // namespace dob
