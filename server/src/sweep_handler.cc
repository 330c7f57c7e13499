#include "server/sweep_handler.h"

#include <chrono>
#include <exception>
#include <string>
#include <vector>

#include "proto/response.h"
#include "server/problem.h"
#include "proto/sweep.h"
#include "proto/wire_pointer.h"
#include "server/ordered_runner.h"

namespace dob {

std::string AnswerSweepPoint(const SweepRequest& sweep, const SweepValue& value, const ServiceConfig& config,
                             const Deadline& deadline) {
  try {
    StatusOr<GLowerRequest> request = DecodeSweepPoint(sweep, value, config.decode, deadline);
    if (!request.ok()) return EncodeSweepPointError(value, EncodeProblem(request.status()));
    StatusOr<AnalysisResult> result = Analyze(request->problem, AnalysisOptionsFor(*request, config, deadline));
    // The point's request sits under "base".
    if (!result.ok()) {
      return EncodeSweepPointError(value, EncodeProblem(WireStatus(result.status(), WrittenDegreesOf(request->problem), "/base")));
    }
    StatusOr<std::string> point = EncodeSweepPoint(value, *result, deadline);
    if (!point.ok()) return EncodeSweepPointError(value, EncodeProblem(point.status()));
    return std::move(point).value();
  } catch (const std::exception& e) {
    return EncodeSweepPointError(value, EncodeProblem(InternalError(std::string("internal fault: ") + e.what()), 500));
  } catch (...) {
    return EncodeSweepPointError(value, EncodeProblem(InternalError("internal fault"), 500));
  }
}

HttpReply HandleSweep(std::string_view body, const ServiceConfig& config, bool pretty) {
  return HandleSweep(body, config, Deadline::In(config.batch.time_limit), pretty);
}

HttpReply HandleSweep(std::string_view body, const ServiceConfig& config, const Deadline& deadline, bool pretty) {
  const auto start = std::chrono::steady_clock::now();
  if (std::optional<HttpReply> refusal = OversizedBodyReply(body, config)) return *refusal;
  StatusOr<SweepRequest> sweep = DecodeSweepRequest(body, config.decode, deadline);
  if (!sweep.ok()) return ProblemReply(sweep.status());
  std::vector<std::string> points;
  points.reserve(sweep->values.size());
  OrderedRunOptions options;
  options.workers = config.batch.workers;
  options.window = config.batch.window;
  RunInOrder(
      sweep->values.size(), options, [&](std::size_t i) {
        return AnswerSweepPoint(*sweep, sweep->values[i], config, deadline.Within(config.time_limit));
      },
      [&](std::size_t, std::string&& point) {
        points.push_back(std::move(point));
        return true;
      });
  const double elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return {200, kJsonContentType, EncodeSweep(*sweep, points, elapsed_ms, pretty ? 2 : -1)};
}

}  // namespace dob
