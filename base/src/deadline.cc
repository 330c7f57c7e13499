#include "base/deadline.h"

#include <algorithm>
#include <limits>

namespace dob {

double Deadline::SecondsLeft(double floor) const {
  if (cancelled()) return floor;
  if (at_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
  return std::max(floor, std::chrono::duration<double>(at_ - Clock::now()).count());
}

Status Deadline::Expired(const char* stage) const {
  if (cancelled()) {
    return Status(StatusCode::kDeadlineExceeded,
                  std::string("the request was cancelled during ") + stage + ": its client went away");
  }
  return Status(StatusCode::kDeadlineExceeded, std::string("the analysis deadline passed during ") + stage);
}

}  // namespace dob
