// Polynomials in two variables over Q, and elimination in the second one.
//
// A BivariatePolynomial is Σ_k c_k(g)·κ^k: ASCENDING in κ, each coefficient a Polynomial in g.
// It is the shape of a Hurwitz determinant along an edge of a parameter box, with g the DOb
// bandwidth and κ ∈ [0, 1] the position on the edge. Invariant: no trailing zero coefficient
// in κ (the zero polynomial has no coefficients). The elimination functions are exact: the
// resultant and first subresultant by evaluation at integer points g and interpolation
// (bivariate.cc), the square-free part and the content's gcds with CGAL's Polynomial package
// (elimination.cc); nothing here is floating point.
//
// Deadlines: an edge's Δ_{n−1} can have κ-degree 39 and degree in g in the hundreds, so every
// function that can run long takes the request's Deadline (polynomial/deadline.h) and fails with
// DeadlineExceeded within one of its steps (a node, a pivot step, a pass of an interpolation, a
// gcd) of its passing. A CGAL call (one gcd, one square-free part) cannot be stopped: the deadline
// is looked at before and after it.
#pragma once

#include <utility>
#include <vector>

#include "polynomial/deadline.h"
#include "polynomial/polynomial.h"
#include "polynomial/status.h"

namespace dob {

class BivariatePolynomial {
 public:
  BivariatePolynomial() = default;
  explicit BivariatePolynomial(std::vector<Polynomial> ascending_in_kappa);

  int degree_in_kappa() const { return static_cast<int>(coefficients_.size()) - 1; }
  bool is_zero() const { return coefficients_.empty(); }
  const std::vector<Polynomial>& coefficients() const { return coefficients_; }
  // Leading coefficient in κ (zero polynomial for zero).
  Polynomial leading() const { return is_zero() ? Polynomial() : coefficients_.back(); }

  Polynomial AtKappa(const Rational& kappa) const;  // a polynomial in g
  Polynomial AtG(const Rational& g) const;          // a polynomial in κ
  BivariatePolynomial DerivativeInKappa() const;
  friend bool operator==(const BivariatePolynomial& a, const BivariatePolynomial& b) {
    return a.coefficients_ == b.coefficients_;
  }

  // Newton interpolation in κ through (κ_i, values[i]) for κ_i = 0, 1, ..., values.size()-1,
  // each value a polynomial in g: the unique bivariate polynomial of κ-degree < values.size().
  // DeadlineExceeded only (looked at once per pass). Cost O(values.size()²) polynomial
  // operations.
  static StatusOr<BivariatePolynomial> InterpolateInKappa(const std::vector<Polynomial>& values,
                                                          const Deadline& deadline = Deadline::Never());

 private:
  std::vector<Polynomial> coefficients_;
};

// The monic gcd over Q[g] of the κ-coefficients, and the quotient: D = content(g)·primitive.
// For D = 0 the content is 0 and the primitive part 0. DeadlineExceeded between the gcds.
// Cost: one gcd (CGAL's modular gcd once the inputs are large) and one division per coefficient.
struct ContentAndPrimitivePart {
  Polynomial content;
  BivariatePolynomial primitive;
};
StatusOr<ContentAndPrimitivePart> ContentAndPrimitivePartInKappa(const BivariatePolynomial& p,
                                                                 const Deadline& deadline = Deadline::Never());

// The square-free part of p as a polynomial in κ over Q(g), with integer-primitive content:
// same zero set in (g, κ) away from the roots of the content, every κ-root simple for generic g.
// One CGAL call; DeadlineExceeded when the deadline has passed before or after it.
StatusOr<BivariatePolynomial> SquareFreePartInKappa(const BivariatePolynomial& p,
                                                    const Deadline& deadline = Deadline::Never());

// The resultant and first subresultant of p and ∂p/∂κ (with their formal degrees m and m − 1),
// each up to one positive integer factor (p is scaled to integer coefficients first), exactly.
// resultant = Res_κ(p, ∂p/∂κ) = ±lead_κ(p)·disc_κ(p): its roots are the g where two κ-roots of
// p meet or the κ-degree drops. first = S1 = s0(g) + s1(g)·κ: at a g* where p(g*, ·) has exactly
// one multiple root and s1(g*) ≠ 0, that root is κ* = −s0(g*)/s1(g*). Requires κ-degree m >= 2.
// Method: both are determinants of Sylvester matrices of the coefficients (size 2m − 1 and
// 2m − 3), so they are evaluated at g = 0, 1, …, N with N = (2m − 1)·d (d the degree of p in g)
// by integer Bareiss elimination, and interpolated exactly (Newton's divided differences of an
// integer polynomial at consecutive integers are integers). Every step is short and the
// deadline is looked at between them: DeadlineExceeded within one pivot step of its passing.
// Cost: N + 1 determinants of order 2m − 1 and two of order 2m − 3, O(N·m³) integer
// operations, plus O(N²) for the interpolation.
struct KappaElimination {
  Polynomial resultant;
  Polynomial s0, s1;
};
StatusOr<KappaElimination> EliminateKappa(const BivariatePolynomial& p, const Deadline& deadline = Deadline::Never());

}  // namespace dob
