// POST /v1/sweep as a plain function (docs/api.md "Sweep"; the wire is proto/sweep.h): one g-lower
// request analysed at every value of a grid or list for one of its numbers.
//
// Inputs: the body and the service's limits. The body is bounded by DecodeLimits (413 beyond);
// a sweep that cannot run as a whole — malformed, a bad base (pointer below /base), a bad
// path or grid (pointer below /vary) — is the problem for its Status (400/422). Each point is
// then decoded and analysed like a POST /v1/g-lower request, under the usual per-analysis
// limits and deadline (AnalysisOptions::deadline applies to each point); a point that fails
// (invalid after substitution, a limit, its deadline) carries an "error" problem and the sweep
// goes on. Points run on BatchLimits::workers threads and are reported in order.
// Cost: one analysis per point, at most kMaxSweepPoints (1,001) points, so the wall time is
// bounded by points × deadline / workers.
#pragma once

#include <string_view>

#include "proto/sweep.h"
#include "server/handlers.h"

namespace dob {

// 200 with {"path", "scale", "values_exact", "points", "elapsed_ms"}, or the problem.
// `deadline` is the whole sweep's (config.batch.time_limit from its first byte): a point not
// done by then is a 504 error point; each point's own analysis gets at most config.time_limit.
// `pretty` indents the JSON. Without a deadline, one of config.batch.time_limit starts now.
HttpReply HandleSweep(std::string_view body, const ServiceConfig& config, const Deadline& deadline, bool pretty = false);
HttpReply HandleSweep(std::string_view body, const ServiceConfig& config, bool pretty = false);

// One point of a decoded sweep (the server schedules points itself): decode the point → Analyze
// → the encoded point (EncodeSweepPoint or EncodeSweepPointError), under `deadline`, the
// point's own. Never throws.
std::string AnswerSweepPoint(const SweepRequest& sweep, const SweepValue& value, const ServiceConfig& config,
                             const Deadline& deadline);

}  // namespace dob
