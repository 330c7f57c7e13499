// Hurwitz matrices, Hurwitz determinants and the exact Hurwitz (Routh) stability test.
//
// Conventions: a polynomial p(s) = a_0 + a_1 s + ... + a_n s^n is given by its ASCENDING
// coefficient vector a (size n+1) and has nominal degree n = a.size()-1 even when a_n is zero:
// robust-stability questions need "degree n" to be part of the test, so a vanishing leading
// coefficient is never silently trimmed here. The Hurwitz matrix is H_ij = a_{n-2j+i}
// (1-based, a_k = 0 outside 0..n); Δ_k is its leading principal k×k minor, so
// Δ_1 = a_{n-1}, Δ_2 = a_{n-1}a_{n-2} − a_n a_{n-3}, and Orlando's formula gives
// Δ_{n−1} = (−1)^{n(n−1)/2} a_n^{n−1} ∏_{i<j}(r_i + r_j): it vanishes exactly when two roots
// sum to zero, which is how a root reaches the imaginary axis away from the origin.
//
// Deadlines: the determinants with polynomial entries (in g0) are the slow part of the exact
// path (a Δ_{39} in g0 of degree 40 coefficients is thousands of 39×39 minors of thousand-digit
// numbers), so they take the request's Deadline (base/deadline.h) and look at it between
// nodes, between pivot steps of each minor and between passes of the interpolation: they fail
// with DeadlineExceeded within one such step (milliseconds) of its passing. The tests on
// numbers (IsHurwitz, Δ_k of rationals) are O(n³) at most and take none.
#pragma once

#include <vector>

#include "base/deadline.h"
#include "polynomial/polynomial.h"
#include "base/status.h"

namespace dob {

// The n×n Hurwitz matrix of a, row-major. Requires a.size() >= 2.
std::vector<std::vector<Rational>> HurwitzMatrix(const std::vector<Rational>& ascending);

// Δ_k for 1 <= k <= n, exactly: the coefficients are scaled to integers and the minor is
// computed by fraction-free (Bareiss) elimination. Cost O(k^3) integer operations.
Rational HurwitzDeterminant(const std::vector<Rational>& ascending, int k);

// Δ_k of a polynomial whose coefficients are themselves polynomials in one variable (g0):
// the result is a polynomial in g0, computed exactly by evaluation at k·d+1 integer points
// (d = the largest coefficient degree) and interpolation. Fails only with DeadlineExceeded
// (see the top). Cost O(k·d · k^3).
StatusOr<Polynomial> HurwitzDeterminant(const std::vector<Polynomial>& ascending, int k,
                                        const Deadline& deadline = Deadline::Never());

// The same for integer coefficient polynomials (each ascending in g0): N!·Δ_k with N = k·d, d the
// longest coefficient's degree — a positive multiple, all its roots and signs Δ_k's, without
// any rational arithmetic. For callers that only need where Δ_k vanishes. DeadlineExceeded only.
StatusOr<std::vector<Integer>> ScaledHurwitzDeterminant(const std::vector<std::vector<Integer>>& ascending, int k,
                                                        const Deadline& deadline = Deadline::Never());

// The values of integer polynomials (each ascending in g0, degree ≤ d) at g0 = 0, 1, …, k·d:
// out[j][x] = ascending[j](x). With ScaledHurwitzDeterminantFromValues, callers that build
// several polynomials from the same coefficients (the four Kharitonov polynomials of an interval
// hull take each coefficient from one of two bounds) evaluate every coefficient once.
// DeadlineExceeded only (looked at once per coefficient). Cost O(k·d²) operations each.
StatusOr<std::vector<std::vector<Integer>>> ValuesAtNodes(const std::vector<std::vector<Integer>>& ascending, int k,
                                                          int d, const Deadline& deadline = Deadline::Never());

// ScaledHurwitzDeterminant from the coefficients' node values (values[j] for coefficient j,
// ascending in s, each of size k·d + 1, from ValuesAtNodes with the same k and d): N!·Δ_k.
// Cost O(N·k³ + N²) integer operations; for Δ_{n−1} with n ≤ 5 and values below 2^63 in
// checked 128-bit arithmetic unless that overflows (then GMP, from the start: exact either way).
// DeadlineExceeded only.
StatusOr<std::vector<Integer>> ScaledHurwitzDeterminantFromValues(const std::vector<const std::vector<Integer>*>& values,
                                                                  int k, int d,
                                                                  const Deadline& deadline = Deadline::Never());

// The determinant of an integer matrix (square, possibly 0×0), by fraction-free (Bareiss)
// elimination — the minors above, and the resultants of the elimination in κ (bivariate.h).
// DeadlineExceeded only (looked at before every pivot step). Cost O(k³) integer operations.
StatusOr<Integer> IntegerDeterminant(std::vector<std::vector<Integer>> matrix,
                                     const Deadline& deadline = Deadline::Never());

// True iff a_n != 0 and every root of p lies in the open left half plane, decided exactly with
// the Routh array (a zero in its first column means "not Hurwitz"), fraction-free in integers
// (each row scaled by the previous Hurwitz minor, so divisions are exact); for degrees 3–5, once
// every coefficient has the leading one's sign, by Liénard–Chipart (Δ_{n−1} > 0, and Δ_2 > 0 for
// n = 5, in closed form). Degree 0 (a non-zero constant) counts as Hurwitz: it has no roots.
// Cost O(n^2) integer operations.
bool IsHurwitz(const std::vector<Rational>& ascending);
// The same test for integer coefficients (no scaling needed), e.g. a family member evaluated
// homogeneously at a rational point. Cost O(n^2) integer operations of growing size.
bool IsHurwitz(std::vector<Integer> ascending);
// The same test on coefficients held elsewhere: ascending[0..n] point at a_0..a_n (nothing is
// copied up to degree 5; the Kharitonov gap tests run four of these per point).
bool IsHurwitz(const mpz_srcptr* ascending, int n);
inline bool IsHurwitz(const Polynomial& p) { return !p.is_zero() && IsHurwitz(p.coefficients()); }

}  // namespace dob
