// Exact real-root isolation and comparison of algebraic numbers.
//
// In integer arithmetic (real_roots.cc): Descartes' rule of signs, integer Sturm sequences for
// small degrees, Descartes' method (Collins–Akritas bisection) for the rest, certified Newton
// refinement (algebraic_number.h). Nothing here is floating point: roots come back as
// AlgebraicNumber (defining polynomial + isolating rational interval) and all comparisons are
// exact.
//
// Deadlines: every function that can run long takes the request's Deadline
// (base/deadline.h) and looks at it between polynomials and inside every loop that can run
// long (Descartes' bisection and its Taylor shifts, the refinement of each root, the parting of
// close roots), so it fails with DeadlineExceeded within milliseconds of its passing. The one
// step that cannot be stopped is a gcd (CGAL's modular gcd, elimination.cc): of a polynomial and
// its derivative when a modular certificate does not show it square-free, and of two defining
// polynomials when two numbers' intervals overlap (they may be equal).
#pragma once

#include <memory>
#include <vector>

#include "polynomial/algebraic_number.h"
#include "base/deadline.h"

namespace dob {

// The distinct positive real roots of a set of polynomials, merged and sorted, with a rational
// sample in every gap between them.
struct PositiveRootSet {
  std::vector<AlgebraicNumber> roots;          // strictly increasing, all > 0
  std::vector<std::vector<int>> vanishing;     // vanishing[i]: indices of the inputs zero at roots[i]
  // gap_samples.size() == roots.size() + 1; gap_samples[0] ∈ (0, roots[0]),
  // gap_samples[i] ∈ (roots[i-1], roots[i]), gap_samples.back() > roots.back()
  // (with no roots at all: one sample, 1).
  std::vector<Rational> gap_samples;
};

// Remembers the positive roots of polynomials already isolated, so that an analysis that meets
// the same condition polynomial many times (a vertex's Hurwitz determinant on each of its edges)
// isolates it once. Keyed by the primitive integer polynomial. Not thread-safe: one per analysis.
class RootIsolationCache {
 public:
  RootIsolationCache();
  ~RootIsolationCache();
  RootIsolationCache(const RootIsolationCache&) = delete;
  RootIsolationCache& operator=(const RootIsolationCache&) = delete;
  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Isolates every positive real root of every input. Zero polynomials and constants contribute
// no roots (a zero polynomial is the caller's business: it vanishes everywhere). Fails on an
// internal library fault (InternalError) and with DeadlineExceeded (see the top); a cache is
// only filled with complete answers. Cost per distinct input: nothing when its
// coefficients never change sign (Descartes' rule of signs: no positive root); one certified
// Newton bracket when they change sign once and it is square-free (exactly one positive root,
// isolated by 0 and Cauchy's bound), or for a quadratic with two sign changes (its
// discriminant decides); up to degree 6 and square-free, an integer Sturm sequence counts the
// positive roots and bisection parts them (a few exact evaluations per point); otherwise —
// higher degree, or roots too close for 64 bisections — Descartes' method (Collins–Akritas
// bisection with Taylor shifts, O(d²) operations per piece), after one gcd (CGAL's modular gcd)
// for an input not shown square-free. Then O(r log r) comparisons for r roots, almost all
// decided by the refined intervals (relative width about 2^-46). Rational roots with small
// denominators come back rational. Gap samples are the simplest rationals between disjoint
// isolating intervals (short numbers make the callers' tests cheap). `cache` (optional) is
// consulted and filled.
StatusOr<PositiveRootSet> IsolatePositiveRoots(const std::vector<Polynomial>& polynomials,
                                               RootIsolationCache* cache = nullptr,
                                               const Deadline& deadline = Deadline::Never());
// The same for polynomials held elsewhere (no copies; none may be null).
StatusOr<PositiveRootSet> IsolatePositiveRoots(const std::vector<const Polynomial*>& polynomials,
                                               RootIsolationCache* cache = nullptr,
                                               const Deadline& deadline = Deadline::Never());

// All real roots of one polynomial, ascending (p != 0): its square-free part's positive roots
// and those of its reflection x → −x, as IsolatePositiveRoots finds them, and 0. InternalError on
// a library fault, DeadlineExceeded as above.
StatusOr<std::vector<AlgebraicNumber>> IsolateRealRoots(const Polynomial& p,
                                                        const Deadline& deadline = Deadline::Never());

// Exact three-way comparison: -1, 0 or +1 as a <, ==, > b. Decided by the intervals when they
// are apart (the usual case: no arithmetic); a rational against an irrational number by one
// sign; two irrational numbers whose intervals overlap are equal iff the gcd of their defining
// polynomials changes sign across the overlap (CGAL's modular gcd, the one step that cannot be
// stopped, skipped when a modular certificate shows the polynomials coprime or they are the
// same), else both are refined until apart. DeadlineExceeded once `deadline` passes during that.
StatusOr<int> Compare(const AlgebraicNumber& a, const AlgebraicNumber& b, const Deadline& deadline);
int Compare(const AlgebraicNumber& a, const AlgebraicNumber& b);  // without a deadline

// Sign of p at the algebraic number x (exact): zero iff gcd(p, x's polynomial) vanishes at x
// (one gcd, as in Compare, unless a modular certificate shows them coprime), otherwise x's
// interval is narrowed until Descartes' rule shows p without a root in it (two Taylor shifts of
// p per step, each looking at the deadline). DeadlineExceeded once `deadline` passes.
StatusOr<int> SignAt(const Polynomial& p, const AlgebraicNumber& x, const Deadline& deadline);
int SignAt(const Polynomial& p, const AlgebraicNumber& x);  // without a deadline

}  // namespace dob
