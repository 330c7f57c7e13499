// The exact set of g0 > 0 where a rational transfer function F(s; g0) = N/D, with coefficients
// polynomial in g0, has sup_ω |F(jω; g0)| < 1: the set behind every frequency-domain constraint
// of the bandwidth window (‖W·T‖∞ < 1, ‖W_P·S‖∞ < 1, ‖S‖∞ < M, docs/window.md).
//
// Method (docs/window.md §2). With x = ω², |p(jω)|² = E(−x)² + x·O(−x)² for p(s) = E(s²) + s·O(s²),
// a polynomial in x with coefficients in g0. So sup |F| < 1 holds iff
//   P(x; g0) = |D(jω)|² − |N(jω)|² > 0 for every x ≥ 0, and
//   P's coefficient at the top power m of |D|² is > 0 (then |F(j∞)| < 1 too).
// Whether it holds can change only at the g0 where P(0; g0) = 0 (the gain reaches 1 at ω = 0), the
// top coefficient vanishes (at ω → ∞), P vanishes for every x (its content in x), or two x-roots
// of P's square-free part meet (its discriminant in x). These candidates are a superset of the
// set's ends: a meeting of two roots at a negative x (or of a complex pair) is no end. At such a
// point the double root x* = −s0/s1 of the first subresultant is located against 0 by exact
// signs. Gaps are decided at a rational sample by an exact count of P's positive roots. No
// frequency grid anywhere; only where two multiple roots meet at one g0 (s1 = 0) is the point
// decided conservatively (outside the set), reported through `exact`.
//
// Internal stability is not part of this set: intersect it with the loop's Hurwitz set (the
// characteristic polynomial of the whole loop, never F's reduced denominator).
#pragma once

#include <string>

#include "base/deadline.h"
#include "core/loop_transfer.h"
#include "polynomial/bivariate.h"
#include "solvers/exact/stable_set.h"

namespace dob {

// |p(jω)|² as a polynomial in x = ω² (the bivariate's y), with coefficients in g0. Exact.
BivariatePolynomial SquaredMagnitudeOnAxis(const BivariatePolynomial& p);

struct GainBoundSetResult {
  StableSetInG0 set;        // g0 > 0 with sup_ω |F(jω; g0)| < 1 (internal stability not included)
  bool exact = true;        // false if a degenerate point was decided conservatively (outside)
  int critical_points = 0;  // candidate g0 examined
  std::string note;         // why the set is empty for every g0 when that is structural (an improper F)
};

// An improper `f` (deg_s numerator > deg_s denominator) has no finite bound: the empty set, with
// `note` saying so. `evidence` is copied into every end's conditions (its source set to kGainBound, with the
// kind and, at a peak, the frequency filled in): the caller sets `constraint` and `loop`.
// InvalidArgument for a zero denominator; DeadlineExceeded within one step
// (an elimination, a root isolation, a gap or point test) of the deadline's passing. Cost: one
// discriminant and first subresultant in x (Sylvester determinants, bivariate.h), one root
// isolation of the candidates, one root isolation in x per gap.
StatusOr<GainBoundSetResult> GainBelowOneSet(const TransferInG0& f, const BoundaryCondition& evidence,
                                             const Deadline& deadline = Deadline::Never());

// sup_ω (|a(jω)| + |b(jω)|) < 1, the textbook robust-performance condition ‖|W_P·S| + |W·T|‖∞ < 1:
// over E = |Da|²|Db|², E − |Na|²|Db|² − |Nb|²|Da|² > 0 and (E − A − B)² − 4AB > 0 for every x ≥ 0,
// each decided as below (the second has a repeated factor whenever a or b vanishes, hence the
// square-free part). Same failures and evidence as GainBelowOneSet; cost two such sets, the
// second of twice the degree in x.
StatusOr<GainBoundSetResult> SumOfGainsBelowOneSet(const TransferInG0& a, const TransferInG0& b,
                                                   const BoundaryCondition& evidence,
                                                   const Deadline& deadline = Deadline::Never());

// The set behind both: g0 > 0 where p(x; g0) > 0 for every x ≥ 0 and p's coefficient of x^m (its
// formal degree) is > 0. InvalidArgument when p's degree in x is above m.
StatusOr<GainBoundSetResult> PositiveOnHalfLineSet(const BivariatePolynomial& p, int m, const BoundaryCondition& evidence,
                                                   const Deadline& deadline = Deadline::Never());

}  // namespace dob
