// What was read, and the signs that it was not written as meant: the answer's "as_read" echo and
// its reading warnings (docs/api.md "Response").
//
// The echo writes each transfer function as a person does, in descending powers of s, an interval
// coefficient as [min, max] and every number exactly: as a decimal when it has a finite one (1/5 is
// "0.2"), else as p/q. The warnings never change an answer; they point at the mistakes users make:
// a nominal coefficient outside the plant's interval, a plant and nominal model of different
// degrees, a plant whose coefficients fit the nominal model only when reversed, and lists that
// look written in ascending powers.
#pragma once

#include <string>
#include <vector>

#include "core/model.h"

namespace dob {

// The request's model as read, e.g. plant "(s + 9)/([0.2, 8]s^2 + [3, 15]s + [12, 32])".
struct ProblemAsRead {
  std::string plant;       // G = N/D
  std::string nominal;     // Gn = Nn/Dn
  std::string controller;  // C = Cn/Cd, as given (a PID as (kd s^2 + kp s + ki)/s)
  std::string dob;         // Q, e.g. "g0/(s + g0)" or "g0^2/(s^2 + 1.4g0 s + g0^2)"
};

// Expects a problem that passed ValidateProblem. Cost O(coefficients).
ProblemAsRead AsRead(const DobProblem& problem);

// The reading warnings, in words; empty when nothing looks amiss. Cost O(coefficients).
std::vector<std::string> ReadingWarnings(const DobProblem& problem);

}  // namespace dob
