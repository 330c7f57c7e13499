// The exact set of g0 > 0 for which the interval hull of a family is Hurwitz for every member,
// by Kharitonov's theorem (eq. 3.15) with g0-dependent coefficient bounds.
//
// Method (docs/ARCHITECTURE.md §3): the bounds lo_k(g0), hi_k(g0) are polynomial in g0 on each piece of
// the g0 axis where no parameter multiplier changes sign; on each piece, each of the four
// Kharitonov polynomials can only gain or lose stability where its constant coefficient, its
// leading coefficient or its Hurwitz determinant Δ_{n−1} vanishes (Orlando: Δ_{n−1} = 0 iff two
// roots sum to zero). The positive roots of all those polynomials are isolated exactly; one
// rational sample per gap is decided exactly (Routh over Q); a critical point is itself
// unstable iff some condition vanishes there (a root pair summing to zero always has a member
// with Re ≥ 0), otherwise it takes its neighbours' verdict. Exact for interval families;
// sufficient (conservative) for affine ones.
#pragma once

#include "core/family.h"
#include "base/deadline.h"
#include "solvers/exact/stable_set.h"

namespace dob {

struct KharitonovStableSetResult {
  StableSetInG0 set;
  int critical_points = 0;   // distinct positive critical g0 values examined
  int pieces = 0;            // pieces of the g0 axis (multiplier sign changes + 1)
};

// Requires structure kInterval or kAffine (the hull of an affine family). Fails with
// DeadlineExceeded once `deadline` passes or is cancelled (it is handed to the determinants, the root isolation and the sample tests, so the work stops within one of
// their steps), InternalError if a library fails. Cost: four Hurwitz determinants per piece
// (k·d + 1 exact determinant evaluations each) and one root isolation of all conditions.
StatusOr<KharitonovStableSetResult> KharitonovStableSet(const PolynomialFamily& family, const Deadline& deadline);

}  // namespace dob
