// The Mikhailov criterion (dissertation Theorem 3.1, eq. 3.21–3.24) for one real polynomial, and
// the robust positive-real-root finder it rests on. NUMERIC: doubles throughout, never a certificate
// (the exact path is polynomial/hurwitz.h); every result says so (`exact == false`).
//
// Conventions: coefficients are ASCENDING powers (index k multiplies s^k, or x^k). Trailing exact
// zeros are dropped, so the degree n is that of the last non-zero coefficient; the sign is
// normalised internally so that a_n > 0 (p and −p have the same roots).
//
// Mikhailov, in Hermite–Biehler form: write p(jω) = U(ω) + jω·V(ω) with
//   U(ω) = a0 − a2ω² + a4ω⁴ − …   (Re p(jω)),
//   V(ω) = a1 − a3ω² + a5ω⁴ − …   (Im p(jω)/ω).
// p of degree n ≥ 1 is Hurwitz iff a0 > 0, a1 > 0 (a_n > 0 normalised), U has exactly ⌊n/2⌋ simple
// zeros ω > 0, V exactly ⌊(n−1)/2⌋, and they interlace starting with a zero of U:
// 0 < ωU1 < ωV1 < ωU2 < … . That is eq. 3.24: p(jω) passes n quadrants counterclockwise as ω goes
// from 0 to ∞. U and V are polynomials in x = ω², so the zeros are found in x and reported as √x.
#pragma once

#include <string>
#include <vector>

namespace dob {

// A real root x > 0 of a polynomial.
struct PositiveRealRoot {
  double x = 0;
  // true: p changes sign across x (odd multiplicity; almost always a simple root — a triple root
  // is reported once). false: p touches zero without changing sign (numerically a root of even
  // multiplicity, or two roots closer than the coefficients' rounding can separate).
  bool sign_change = true;
};

// The real roots x > 0 of the polynomial with ascending coefficients `ascending`, increasing.
//
// Method: Eigen's companion-matrix eigenvalues (PolynomialSolver) are ONLY starting guesses; an
// eigenvalue with positive real part and |Im z| ≤ 1e-2·|z| is a candidate. Every reported root is
// confirmed on the polynomial itself, evaluated by Horner's rule in long double:
//  - a sign change between consecutive sample points (a geometric grid of ≥ 64 + 8n points over
//    the Fujiwara bounds [L/2, 2B] on the roots' moduli, plus the midpoints between neighbouring
//    candidates) is refined by bisection until the bracket has no double strictly inside it;
//  - a candidate with no root in its bracket is refined by Newton's method on p' and kept, as a
//    touching root, only if |p(x)| ≤ η·Σ|a_k|x^k with η = 4(n+1)·DBL_EPSILON — that is, a relative
//    perturbation of the coefficients of at most η puts a double root there;
//  - two neighbouring roots are merged into one (their sign changes combine: two cancel) when p's
//    sign at their midpoint is within long-double rounding, or when they are closer than
//    η^(1/3)·x (how far rounding the coefficients splits a double or triple root) and
//    |p| ≤ η·Σ|a_k|x^k at their midpoint. Well-separated roots stay apart even where rounding the
//    coefficients could merge them (Wilkinson's polynomial): the given coefficients have them.
// So every root returned is genuine up to the coefficients' rounding; the grid catches roots the
// eigenvalues miss as long as they are farther apart than the grid's spacing (a few % relative;
// 2.7% for ∏(x − k), k = 1..20, whose eigenvalues come out as complex pairs near 13.4 and 15.6).
//
// Honest limits: a PAIR of real roots closer together than the grid spacing AND both missed by the
// eigenvalues (clustered or Wilkinson-type polynomials, where the companion eigenvalues may come
// out as a complex pair) shows no sign change and can be missed; a cluster the coefficients cannot
// resolve comes back as one (touching) root; a root of odd multiplicity ≥ 3 comes back once with
// sign_change = true and only about DBL_EPSILON^(1/m) relative accuracy. Roots at x = 0 are not
// positive and are divided out first. Accuracy of simple roots: full double precision up to the
// condition number (long-double noise band ≈ 1e-19·Σ|a_k|x^k / |p'(x)|).
//
// Failure: an empty result for the zero polynomial, a constant, or any non-finite coefficient.
// Cost: O(n³) for the eigenvalues, plus O(n·(grid + 64·roots)) evaluations.
std::vector<PositiveRealRoot> PositiveRealRoots(const std::vector<double>& ascending);

// The Mikhailov test of one polynomial.
struct MikhailovResult {
  bool stable = false;              // Hurwitz (numerically): all roots in Re s < 0
  bool exact = false;               // always false: the numeric path
  int degree = 0;                   // n, after trailing zeros are dropped
  std::vector<double> re_zeros;     // zeros ω > 0 of U = Re p(jω), increasing (touching ones too)
  std::vector<double> im_zeros;     // zeros ω > 0 of V = Im p(jω)/ω, increasing (touching ones too)
  // Quadrants p(jω) passes in counterclockwise order (I, II, III, …, from p(0) = a0 > 0) before
  // the order breaks; n when stable, 0 when a0 ≤ 0 or the curve starts clockwise (a1 ≤ 0).
  int quadrants = 0;
  // Empty when stable; else one sentence naming the first condition that failed, e.g.
  // "a0 and an have opposite signs (a real root in the right half plane)",
  // "Re p(jω) has 1 positive zero, 2 needed", "zeros do not interlace at ω = 1.23 (…)",
  // "root on the imaginary axis at ω = 1 (U and V vanish together)".
  std::string violation;
  // p has a root on the imaginary axis: s = 0 (a0 = 0) or ±jω where U and V vanish together (a
  // zero of one at which the other is zero up to the coefficients' rounding, as in
  // PositiveRealRoots). Other roots may still lie in the right half plane.
  bool marginal = false;
};

// Decides whether p (ascending coefficients, degree n after dropping trailing zeros) is Hurwitz by
// the Mikhailov/Hermite–Biehler conditions above. A non-zero constant (n = 0) has no roots and is
// stable with 0 quadrants. The zeros are always reported when they could be computed, also for an
// unstable p. Failure: non-finite coefficients or the zero polynomial give stable = false with a
// violation saying so (no exception). Cost: two PositiveRealRoots calls on polynomials of degree
// ⌊n/2⌋ and ⌊(n−1)/2⌋, i.e. O(n³).
MikhailovResult MikhailovTest(const std::vector<double>& ascending);

}  // namespace dob
