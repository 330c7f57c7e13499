// POST /v1/batch and dob-analyze --batch as plain functions (docs/api.md "Batch"): many g-lower
// requests in one NDJSON body, analysed on a small pool of threads, answered one line per
// input line in input order (the line format is proto/batch.h's).
//
// A batch is refused as a whole only before it starts — wrong media type (415), body above
// BatchLimits::max_bytes (413), more than BatchLimits::max_lines non-blank lines (422 at no
// pointer). Once it runs, a bad line never fails it: that line's output is an "error" object
// holding the problem POST /v1/g-lower would have answered for the same body (413 for a line
// above DecodeLimits' body limit, 400/422 for invalid input, 504 when the line's own analysis
// deadline passes, 500 for an internal fault).
//
// Threads and memory: BatchLimits::workers threads analyse lines while the calling thread emits
// the output in order; at most BatchLimits::window lines are analysed ahead of the output
// (server/ordered_runner.h). The body must stay alive while the batch runs (lines are views).
// Cost: one g-lower analysis per line; the wall time of a batch is about the sum of its lines'
// times divided by the workers, bounded by lines × deadline / workers.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "proto/batch.h"
#include "server/handlers.h"

namespace dob {

struct BatchStats {
  std::size_t results = 0;  // lines answered with a result
  std::size_t errors = 0;   // lines answered with an error
  std::size_t skipped = 0;  // lines never analysed because the output was closed
  bool stopped = false;     // emit returned false (the client went away)
};

// Checks a batch and splits it into lines. Returns nullopt (and fills `lines`) when it may run,
// otherwise the refusal: 415 when `content_type` is given and is not application/x-ndjson, 413
// when the body exceeds config.batch.max_bytes, 422 when it has more than
// config.batch.max_lines non-blank lines. Pass no content type for a file (dob-analyze).
std::optional<HttpReply> PrepareBatch(std::string_view body, std::optional<std::string_view> content_type,
                                      const ServiceConfig& config, std::vector<BatchLine>& lines);

// True when an output line of AnswerBatchLine is an "error" line (else a "result" one).
bool IsBatchErrorLine(std::string_view line);

// The output line (without "\n") for one input line: decode → Analyze → encode, as
// POST /v1/g-lower, under `deadline` (the line's own). Never throws.
std::string AnswerBatchLine(const BatchLine& line, const ServiceConfig& config, const Deadline& deadline);

// Answers every line on config.batch.workers threads and calls emit with each output line
// (without "\n") in input order, on the calling thread. emit returning false stops the batch:
// no further line is started (BatchStats::skipped counts them). Each line's deadline is
// config.time_limit from its start, and never later than `batch` (the whole request's).
BatchStats RunBatch(const std::vector<BatchLine>& lines, const ServiceConfig& config,
                    const std::function<bool(std::string_view)>& emit, const Deadline& batch = Deadline::Never());

// The whole batch at once, for tests and small batches: 200 application/x-ndjson with every
// output line followed by "\n" (an empty body for a batch of blank lines), or the refusal.
HttpReply HandleBatch(std::string_view body, std::string_view content_type, const ServiceConfig& config);

}  // namespace dob
