// Encoder of the POST /v1/window answer (docs/api.md "POST /v1/window"): the window as exact
// intervals of g0 with what binds at each end, the recommended interval and its rule, each
// constraint's own set per loop, the box's g_lower and set, `exact`, `joint` and the summary.
#pragma once

#include <string>

#include "base/deadline.h"
#include "solvers/window.h"

namespace dob {

// Compact JSON (`indent` < 0) or pretty-printed. Every end is refined to 1e-32 for its exact forms
// under `deadline`: DeadlineExceeded (→ 504) once it passes, no partial body. Cost: one
// refinement per distinct end, linear in the result otherwise.
StatusOr<std::string> EncodeWindowResult(const WindowResult& result, int indent = -1,
                                         const Deadline& deadline = Deadline::Never());

}  // namespace dob
