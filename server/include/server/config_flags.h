// Command-line flags shared by dob-server and dob-analyze: the documented limits.
//
//   --max-degree N       characteristic-polynomial degree (default 40)
//   --max-parameters N   uncertain plant coefficients (default 12)
//   --max-edge-parameters N  parameters of a family analysed by the Edge theorem (default 7)
//   --max-body-bytes N   request size (default 1048576)
//   --max-json-depth N   nesting of arrays/objects (default 32)
//   --max-number-chars N text of one number or expression (default 10000)
//   --max-exponent N     |exponent| in scientific notation (default 400)
//   --deadline-ms N      time limit of one request, first byte to last (default 10000)
//   --batch-deadline-ms N  time limit of one whole batch or sweep request to the server (default
//                          300000; dob-analyze --batch has none, each line has --deadline-ms)
//   --max-batch-lines N  request lines of one POST /v1/batch or dob-analyze --batch (default 10000)
//   --max-batch-bytes N  body of one batch (default 67108864 = 64 MiB)
//   --batch-workers N    threads analysing one batch's lines or one sweep's points (default 2)
// Each flag may also be given in the environment as DOB_MAX_DEGREE, DOB_DEADLINE_MS, ...
// (flags win).
#pragma once

#include <string>
#include <vector>

#include "server/handlers.h"

namespace dob {

// Applies environment defaults, then consumes the limit flags ("--name value" or
// "--name=value") from `args`, leaving the rest in order. InvalidArgument names a bad value.
Status ApplyLimitFlags(std::vector<std::string>& args, ServiceConfig& config);

// Text for --help.
std::string LimitFlagsHelp();

}  // namespace dob
