// The exact set of g0 > 0 for which every member of an affine family is Hurwitz, by the Edge
// theorem (Theorem 3.3): the family is stable iff every edge of the parameter box is.
//
// Method (docs/ARCHITECTURE.md §3). A vertex is a polynomial in g0; its stable set follows from its
// constant coefficient, leading coefficient and Hurwitz determinant Δ_{n−1}. Along an edge
// p_κ = p_a + κ(p_b − p_a), κ ∈ [0, 1], with both vertices Hurwitz, a root reaches the imaginary
// axis iff D(g0, κ) = Δ_{n−1}(p_κ) vanishes for some κ ∈ [0, 1] (the end coefficients are affine
// in κ, so they keep the vertices' sign). D is a bivariate polynomial; whether it has a root in
// [0, 1] can only change at the g0 where D(g0, 0) or D(g0, 1) vanishes, where two κ-roots meet
// (the discriminant in κ of D's square-free part), where D's leading coefficient in κ vanishes,
// or where D vanishes for every κ (its content). Gap samples are decided by isolating the
// κ-roots exactly; at a point where two κ-roots meet, the double root κ* = −s0/s1 from the first
// subresultant is located against 0 and 1 by exact signs, so a tangential zero inside the edge
// makes that single g0 unstable. Everything is exact; the only conservative case (several
// multiple roots at one g0, where s1 vanishes) is reported through `exact`.
#pragma once

#include "core/family.h"
#include "base/deadline.h"
#include "solvers/exact/stable_set.h"

namespace dob {

struct EdgeStableSetResult {
  StableSetInG0 set;
  int vertices = 0;          // 2^m
  int edges = 0;             // m·2^(m−1)
  int critical_points = 0;   // summed over vertices and edges
  bool exact = true;         // false if a degenerate point was decided conservatively (as unstable)
};

// Requires structure kInterval or kAffine (asserted by AffineForm).
// DeadlineExceeded when `deadline` passes (or is cancelled): it is handed to every step of every
// vertex and edge (Hurwitz determinants, interpolation, elimination, root isolation, the gap and
// point tests), so the analysis stops within one such step; InternalError if a library fails.
// Cost: per edge n Hurwitz determinants in g0, one discriminant and one subresultant in κ, one
// root isolation and one κ-root isolation per gap sample.
StatusOr<EdgeStableSetResult> EdgeStableSet(const PolynomialFamily& family, const Deadline& deadline);

}  // namespace dob
