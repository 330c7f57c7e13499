#include "server/batch_handler.h"

#include <exception>
#include <string>

#include "proto/response.h"
#include "server/problem.h"
#include "server/ordered_runner.h"

namespace dob {

// EncodeBatchResult/EncodeBatchError write {"id":…,"line":N, then "result" or "error". An id
// is a JSON number or an escaped string, so the first ,"line": is the member itself.
bool IsBatchErrorLine(std::string_view line) {
  std::size_t pos = line.find(",\"line\":");
  if (pos == std::string_view::npos) return false;
  pos += 8;
  while (pos < line.size() && line[pos] >= '0' && line[pos] <= '9') ++pos;
  return line.substr(pos, 9) == ",\"error\":";
}

std::optional<HttpReply> PrepareBatch(std::string_view body, std::optional<std::string_view> content_type,
                                      const ServiceConfig& config, std::vector<BatchLine>& lines) {
  if (content_type && !IsNdjsonContentType(*content_type)) {
    const std::string got = content_type->empty() ? "none" : "\"" + std::string(content_type->substr(0, 100)) + "\"";
    return ProblemReply(InvalidArgument("a batch is NDJSON, one g-lower request per line: send Content-Type: " +
                                        std::string(kNdjsonContentType) + " (got " + got + ")"),
                        415);
  }
  if (body.size() > config.batch.max_bytes) {
    return ProblemReply(LimitExceeded("the batch has " + std::to_string(body.size()) + " bytes; the limit is " +
                                      std::to_string(config.batch.max_bytes) + " (--max-batch-bytes)"),
                        413);
  }
  lines = SplitBatchLines(body);
  if (lines.size() > config.batch.max_lines) {
    return ProblemReply(LimitExceeded("the batch has " + std::to_string(lines.size()) + " request lines; the limit is " +
                                      std::to_string(config.batch.max_lines) +
                                      " (--max-batch-lines): split it, e.g. parallel --pipe -N 1000"));
  }
  return std::nullopt;
}

std::string AnswerBatchLine(const BatchLine& line, const ServiceConfig& config, const Deadline& deadline) {
  try {
    if (line.text.size() > config.decode.json.max_bytes) {
      return EncodeBatchError("null", line.number,
                              EncodeProblem(LimitExceeded("the line has " + std::to_string(line.text.size()) +
                                                          " bytes; the limit is " +
                                                          std::to_string(config.decode.json.max_bytes)),
                                            413));
    }
    BatchLineRequest decoded = DecodeBatchLine(line.text, config.decode, deadline);
    if (!decoded.request.ok()) {
      return EncodeBatchError(decoded.id_json, line.number, EncodeProblem(decoded.request.status()));
    }
    HttpReply reply = HandleGLowerRequest(*decoded.request, config, deadline);
    if (reply.status == 200) return EncodeBatchResult(decoded.id_json, line.number, reply.body);
    return EncodeBatchError(decoded.id_json, line.number, reply.body);
  } catch (const std::exception& e) {
    return EncodeBatchError("null", line.number, EncodeProblem(InternalError(std::string("internal fault: ") + e.what()), 500));
  } catch (...) {
    return EncodeBatchError("null", line.number, EncodeProblem(InternalError("internal fault"), 500));
  }
}

BatchStats RunBatch(const std::vector<BatchLine>& lines, const ServiceConfig& config,
                    const std::function<bool(std::string_view)>& emit, const Deadline& batch) {
  BatchStats stats;
  OrderedRunOptions options;
  options.workers = config.batch.workers;
  options.window = config.batch.window;
  OrderedRunStats run = RunInOrder(
      lines.size(), options, [&](std::size_t i) { return AnswerBatchLine(lines[i], config, batch.Within(config.time_limit)); },
      [&](std::size_t, std::string&& line) {
        ++(IsBatchErrorLine(line) ? stats.errors : stats.results);
        return emit(line);
      });
  stats.skipped = run.skipped;
  stats.stopped = run.stopped;
  return stats;
}

HttpReply HandleBatch(std::string_view body, std::string_view content_type, const ServiceConfig& config) {
  std::vector<BatchLine> lines;
  if (std::optional<HttpReply> refusal = PrepareBatch(body, content_type, config, lines)) return *refusal;
  HttpReply reply{200, kNdjsonContentType, ""};
  RunBatch(lines, config, [&](std::string_view line) {
    reply.body.append(line).append("\n");
    return true;
  });
  return reply;
}

}  // namespace dob
