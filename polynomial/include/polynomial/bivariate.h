// Polynomials in two variables over Q, and elimination in the second one.
//
// A BivariatePolynomial is Σ_k c_k(x)·y^k: ASCENDING in y, each coefficient a Polynomial in x.
// The algebra knows no theorem; its one user today is the Edge theorem (solvers/exact/
// edge_stable_set.h), where x is the DOb bandwidth g0 and y = κ ∈ [0, 1] the position on an edge
// of the parameter box (the Hurwitz determinant along the edge). Invariant: no trailing zero
// coefficient in y (the zero polynomial has no coefficients). The elimination functions are
// exact: the resultant and first subresultant by evaluation at integer points x and
// interpolation (src/bivariate.cc), the square-free part and the content's gcds with CGAL's
// Polynomial package (src/elimination.cc); nothing here is floating point.
//
// Deadlines: an edge's Δ_{n−1} can have degree 39 in y and degree in x in the hundreds, so every
// function that can run long takes the request's Deadline (base/deadline.h) and fails with
// DeadlineExceeded within one of its steps (a node, a pivot step, a pass of an interpolation, a
// gcd) of its passing. A CGAL call (one gcd, one square-free part) cannot be stopped: the deadline
// is looked at before and after it.
#pragma once

#include <utility>
#include <vector>

#include "base/deadline.h"
#include "polynomial/polynomial.h"
#include "base/status.h"

namespace dob {

class BivariatePolynomial {
 public:
  BivariatePolynomial() = default;
  explicit BivariatePolynomial(std::vector<Polynomial> ascending_in_y);

  int degree_in_y() const { return static_cast<int>(coefficients_.size()) - 1; }
  bool is_zero() const { return coefficients_.empty(); }
  const std::vector<Polynomial>& coefficients() const { return coefficients_; }
  // Leading coefficient in y (zero polynomial for zero).
  Polynomial leading() const { return is_zero() ? Polynomial() : coefficients_.back(); }

  Polynomial AtY(const Rational& y) const;  // a polynomial in x
  Polynomial AtX(const Rational& x) const;  // a polynomial in y
  BivariatePolynomial DerivativeInY() const;

  // p(y) with constant coefficients, and p(x) of degree 0 in y.
  static BivariatePolynomial InY(const Polynomial& p);
  static BivariatePolynomial InX(const Polynomial& p);
  // Exact ring operations. Cost O(deg_y a · deg_y b) products of polynomials in x.
  friend BivariatePolynomial operator+(const BivariatePolynomial& a, const BivariatePolynomial& b);
  friend BivariatePolynomial operator-(const BivariatePolynomial& a, const BivariatePolynomial& b);
  friend BivariatePolynomial operator*(const BivariatePolynomial& a, const BivariatePolynomial& b);
  friend bool operator==(const BivariatePolynomial& a, const BivariatePolynomial& b) {
    return a.coefficients_ == b.coefficients_;
  }

  // Newton interpolation in y through (y_i, values[i]) for y_i = 0, 1, ..., values.size()-1,
  // each value a polynomial in x: the unique bivariate polynomial of y-degree < values.size().
  // DeadlineExceeded only (looked at once per pass). Cost O(values.size()²) polynomial
  // operations.
  static StatusOr<BivariatePolynomial> InterpolateInY(const std::vector<Polynomial>& values,
                                                          const Deadline& deadline = Deadline::Never());

 private:
  std::vector<Polynomial> coefficients_;
};

// The monic gcd over Q[x] of the y-coefficients, and the quotient: D = content(x)·primitive.
// For D = 0 the content is 0 and the primitive part 0. DeadlineExceeded between the gcds.
// Cost: one gcd (CGAL's modular gcd once the inputs are large) and one division per coefficient.
struct ContentAndPrimitivePart {
  Polynomial content;
  BivariatePolynomial primitive;
};
StatusOr<ContentAndPrimitivePart> ContentAndPrimitivePartInY(const BivariatePolynomial& p,
                                                                 const Deadline& deadline = Deadline::Never());

// The square-free part of p as a polynomial in y over Q(x), with integer-primitive content:
// same zero set in (x, y) away from the roots of the content, every y-root simple for generic x.
// One CGAL call; DeadlineExceeded when the deadline has passed before or after it.
StatusOr<BivariatePolynomial> SquareFreePartInY(const BivariatePolynomial& p,
                                                    const Deadline& deadline = Deadline::Never());

// The resultant and first subresultant of p and ∂p/∂y (with their formal degrees m and m − 1),
// each up to one positive integer factor (p is scaled to integer coefficients first), exactly.
// resultant = Res_y(p, ∂p/∂y) = ±lead_y(p)·disc_y(p): its roots are the x where two y-roots of
// p meet or the y-degree drops. first = S1 = s0(x) + s1(x)·y: at a x* where p(x*, ·) has exactly
// one multiple root and s1(x*) ≠ 0, that root is y* = −s0(x*)/s1(x*). Requires y-degree m >= 2.
// Method: both are determinants of Sylvester matrices of the coefficients (size 2m − 1 and
// 2m − 3), so they are evaluated at x = 0, 1, …, N with N = (2m − 1)·d (d the degree of p in x)
// by integer Bareiss elimination, and interpolated exactly (Newton's divided differences of an
// integer polynomial at consecutive integers are integers). Every step is short and the
// deadline is looked at between them: DeadlineExceeded within one pivot step of its passing.
// Cost: N + 1 determinants of order 2m − 1 and two of order 2m − 3, O(N·m³) integer
// operations, plus O(N²) for the interpolation.
struct EliminationOfY {
  Polynomial resultant;
  Polynomial s0, s1;
};
StatusOr<EliminationOfY> EliminateY(const BivariatePolynomial& p, const Deadline& deadline = Deadline::Never());

}  // namespace dob
