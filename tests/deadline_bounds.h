// The bounds the deadline tests assert (docs/api.md "Limits"): work under a Deadline stops within
// kDeadlineSlack of its time point (the longest step between two checks), and an 80,000-key body
// is refused within 100 ms. Sanitizer builds make the exact arithmetic about ten times slower,
// so every bound is ten times larger there.
#pragma once

#include <chrono>

namespace dob::testing {

#if defined(__SANITIZE_ADDRESS__) || defined(DOB_SANITIZE_BUILD)
inline constexpr int kSlowdown = 10;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr int kSlowdown = 10;
#else
inline constexpr int kSlowdown = 1;
#endif
#else
inline constexpr int kSlowdown = 1;
#endif

inline constexpr std::chrono::milliseconds kDeadlineSlack{250 * kSlowdown};

// Milliseconds of wall clock since `start`.
inline double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace dob::testing
