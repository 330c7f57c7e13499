// Exact real-root isolation and comparison of algebraic numbers.
//
// Backed by CGAL's univariate algebraic kernel (Algebraic_kernel_d_1 over GMP integers, with
// MPFI) in real_roots.cc, the only translation unit of the project that includes CGAL. Nothing
// here is floating point: roots come back as AlgebraicNumber (defining polynomial + isolating
// rational interval) and all comparisons are exact.
#pragma once

#include <memory>
#include <vector>

#include "polynomial/algebraic_number.h"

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
// no roots (a zero polynomial is the caller's business: it vanishes everywhere). Fails only on
// an internal library fault (InternalError). Cost per distinct input: nothing when its
// coefficients never change sign (Descartes' rule of signs: no positive root); one certified
// Newton bracket when they change sign once and it is square-free (exactly one positive root,
// isolated by 0 and Cauchy's bound), or for a quadratic with two sign changes (its
// discriminant decides); up to degree 6 and square-free, an integer Sturm sequence counts the
// positive roots and bisection parts them (a few exact evaluations per point); otherwise —
// not shown square-free, higher degree, or roots too close for 64 bisections — CGAL's
// Descartes isolation. Then O(r log r) comparisons for r roots, almost all decided by the
// refined intervals (relative width about 2^-46). Rational roots with small denominators come
// back rational. Gap samples are the simplest rationals between disjoint isolating intervals
// (short numbers make the callers' tests cheap). `cache` (optional) is consulted and filled.
StatusOr<PositiveRootSet> IsolatePositiveRoots(const std::vector<Polynomial>& polynomials,
                                               RootIsolationCache* cache = nullptr);
// The same for polynomials held elsewhere (no copies; none may be null).
StatusOr<PositiveRootSet> IsolatePositiveRoots(const std::vector<const Polynomial*>& polynomials,
                                               RootIsolationCache* cache = nullptr);

// All real roots of one polynomial, ascending (p != 0).
StatusOr<std::vector<AlgebraicNumber>> IsolateRealRoots(const Polynomial& p);

// Exact three-way comparison: -1, 0 or +1 as a <, ==, > b.
int Compare(const AlgebraicNumber& a, const AlgebraicNumber& b);

// Sign of p at the algebraic number x (exact).
int SignAt(const Polynomial& p, const AlgebraicNumber& x);

}  // namespace dob
