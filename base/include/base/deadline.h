// Deadline: the one form in which a time limit crosses the code (docs/api.md "Limits").
//
// A request gets one Deadline when its first byte arrives (server/), and everything that works
// for it — decoding, classification, root isolation, elimination, the edge loop, the worst-case
// search, the optimisers, encoding — checks that same object. It is an absolute time point on
// the steady clock plus an optional cancellation flag: the transport raises the flag when the
// client goes away, and every check then fails as if the time had run out, so work for a reader
// who is gone stops at the next check.
//
// Conventions:
// - A deadline is checked between steps, never inside a library call (a CGAL call cannot be
//   interrupted): the slack after the time point is the longest step between two checks.
// - Check() is the one way a deadline becomes a Status: DeadlineExceeded naming the stage.
// - Copying is cheap (a time point and a shared pointer); pass by const reference.
// - Thread safety: const members may be called from any thread at once; the flag is atomic.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>

#include "base/status.h"

namespace dob {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  // Never expires and cannot be cancelled.
  static Deadline Never() { return Deadline(Clock::time_point::max(), nullptr); }
  // Expires `budget` from now (a budget ≤ 0 is already expired).
  static Deadline In(std::chrono::milliseconds budget) { return Deadline(Clock::now() + budget, nullptr); }
  // Expires at `at`, or as soon as `*cancelled` becomes true (nullptr: no flag). The flag is
  // shared, so it outlives whichever of the transport or the work lets go last.
  static Deadline At(Clock::time_point at, std::shared_ptr<const std::atomic<bool>> cancelled = nullptr) {
    return Deadline(at, std::move(cancelled));
  }

  // The earlier of this deadline and `budget` from now, keeping the cancellation flag: a
  // per-item limit inside a request (a batch line, a sweep point) that never outlives it.
  Deadline Within(std::chrono::milliseconds budget) const {
    const Clock::time_point other = Clock::now() + budget;
    return Deadline(other < at_ ? other : at_, cancelled_);
  }

  Clock::time_point at() const { return at_; }
  bool never() const { return at_ == Clock::time_point::max() && !cancelled_; }
  bool cancelled() const { return cancelled_ && cancelled_->load(std::memory_order_relaxed); }
  // The time point has passed, or the work was cancelled.
  bool expired() const { return cancelled() || (at_ != Clock::time_point::max() && Clock::now() >= at_); }
  // Time left (zero once expired; Clock::duration::max() for Never()).
  Clock::duration remaining() const {
    if (cancelled()) return Clock::duration::zero();
    if (at_ == Clock::time_point::max()) return Clock::duration::max();
    const Clock::time_point now = Clock::now();
    return now >= at_ ? Clock::duration::zero() : at_ - now;
  }
  // Seconds left as a double, at least `floor` (libraries that take a time budget: NLopt, Ipopt);
  // +infinity for a deadline without a time point.
  double SecondsLeft(double floor = 1e-3) const;

  // OK while time is left; DeadlineExceeded naming `stage` otherwise ("the analysis deadline
  // passed during <stage>", or "the request was cancelled during <stage>: its client went away").
  Status Check(const char* stage) const {
    if (!expired()) return Status::Ok();
    return Expired(stage);
  }

 private:
  Deadline(Clock::time_point at, std::shared_ptr<const std::atomic<bool>> cancelled)
      : at_(at), cancelled_(std::move(cancelled)) {}
  Status Expired(const char* stage) const;

  Clock::time_point at_;
  std::shared_ptr<const std::atomic<bool>> cancelled_;
};

}  // namespace dob
