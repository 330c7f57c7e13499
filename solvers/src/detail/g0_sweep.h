// The sweep along g0 > 0 behind the exact stable sets: isolate the positive roots of the
// condition polynomials, decide one rational sample per gap, then each critical point.
//
// A set whose membership can only change where one of the conditions vanishes is a finite
// union of open intervals with endpoints among the conditions' roots (docs/ARCHITECTURE.md §3). The caller
// says how to decide a gap sample (exactly) and what a critical point is: outside the set for
// certain, or in it exactly when both neighbouring gaps are. The vanishing conditions become the
// evidence of each endpoint.
#pragma once

#include <functional>
#include <vector>

#include "polynomial/real_roots.h"
#include "base/deadline.h"
#include "solvers/exact/stable_set.h"

namespace dob {

struct SweepCondition {
  Polynomial polynomial;  // in g0; a zero polynomial is ignored (the gap test sees it)
  BoundaryCondition what;
};

enum class PointVerdict {
  kOutside,         // not in the set, whatever the neighbours
  kLikeNeighbours,  // in the set iff both neighbouring gaps are
};

struct SweepResult {
  StableSetInG0 set;
  int critical_points = 0;
};

using GapTest = std::function<StatusOr<bool>(const Rational& g0)>;
// `vanishing`: indices into the conditions that are zero at the point.
using PointTest = std::function<StatusOr<PointVerdict>(const AlgebraicNumber& g0, const std::vector<int>& vanishing)>;

// Cost: one root isolation of all conditions, one gap test per gap, one point test per root.
// `deadline` is passed to the isolation and looked at before every gap and point test:
// DeadlineExceeded within one test of its passing.
// Which of the vanishing conditions are the evidence of an endpoint (default: all of them).
using EvidenceFilter = std::function<std::vector<int>(const AlgebraicNumber& g0, const std::vector<int>& vanishing)>;

// `cache` (optional) shares root isolations across sweeps of one analysis.
StatusOr<SweepResult> SweepG0(const std::vector<SweepCondition>& conditions, const GapTest& gap_inside,
                              const PointTest& point_verdict, const Deadline& deadline,
                              RootIsolationCache* cache = nullptr, const EvidenceFilter& evidence = nullptr);

}  // namespace dob
