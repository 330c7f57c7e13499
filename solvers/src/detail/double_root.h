// Private to solvers/: where two y-roots of a bivariate p(g0, y) meet, and where their double
// root lies — shared by the Edge theorem (y = κ ∈ [0, 1], exact/edge_stable_set.cc) and the gain
// bounds (y = ω² ∈ [0, ∞), exact/gain_bound_set.cc). docs/ARCHITECTURE.md §3, docs/window.md §2.
#pragma once

#include "base/deadline.h"
#include "detail/g0_sweep.h"
#include "polynomial/bivariate.h"

namespace dob {

struct Meetings {
  bool has_lead = false;          // p has y-degree ≥ 2: `lead` is a candidate
  Polynomial lead;                // the leading coefficient in y of p's square-free part
  bool has_discriminant = false;  // the square-free part has y-degree ≥ 2
  Polynomial discriminant;        // its discriminant in y, the leading coefficient divided out
  Polynomial s0, s1;              // first subresultant: the double root is y* = −s0/s1
};

// Eliminates y on `primitive` (p's primitive part in y), and on its square-free part only when
// p has a repeated factor (the resultant then vanishes identically). `stage` names the step for
// DeadlineExceeded. Cost: one or two EliminateY, at most one SquareFreePartInY.
StatusOr<Meetings> MeetingsInY(const BivariatePolynomial& primitive, const char* stage, const Deadline& deadline);

// The verdict at a candidate g where `meeting` (the discriminant) and/or `lead_zero` vanish:
// outside when the double root lies in the range — y* ≥ 0, and y* ≤ 1 as well when `up_to_one`
// (decided by exact signs of s0, s1, s0 + s1: no product of the polynomials is formed) — else
// like its neighbours. A meeting where the lead vanishes too, or where s1 does (several multiple
// roots), is decided conservatively as outside and clears `exact`.
StatusOr<PointVerdict> MeetingVerdict(const Meetings& m, bool meeting, bool lead_zero, const AlgebraicNumber& g,
                                      bool up_to_one, bool& exact, const Deadline& deadline);

}  // namespace dob
