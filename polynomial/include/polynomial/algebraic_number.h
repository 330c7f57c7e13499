// Real algebraic numbers: a defining polynomial and an isolating rational interval.
//
// Invariant: either the number is rational (lower() == upper() == the value, and the defining
// polynomial is the primitive linear q·x − p), or defining_polynomial() is square-free with
// integer coprime coefficients and positive leading coefficient, lower() < upper(), neither
// endpoint is a root, and exactly one root lies in the open interval (lower, upper). Every
// operation keeps the invariant, so the interval can always be refined by exact bisection.
// Comparison of two numbers lives in real_roots.h (it needs the algebraic kernel).
#pragma once

#include <string>

#include "base/deadline.h"
#include "polynomial/polynomial.h"
#include "base/status.h"

namespace dob {

class AlgebraicNumber {
 public:
  AlgebraicNumber() : AlgebraicNumber(Rational(0)) {}
  explicit AlgebraicNumber(const Rational& value);
  // Requires the invariant above for an irrational root (checked by assertion): `polynomial`
  // square-free, exactly one root strictly inside (lower, upper), none at the endpoints.
  AlgebraicNumber(Polynomial polynomial, Rational lower, Rational upper);
  // The same from integer coefficients (ascending) of a square-free polynomial with exactly one
  // root in [lower, upper] (lower < upper): made primitive with a positive leading coefficient
  // here, without rational arithmetic; an endpoint that is the root gives the rational number.
  // For root isolation, which has integer polynomials at hand.
  static AlgebraicNumber FromIntegerPolynomial(std::vector<Integer> ascending, Rational lower, Rational upper);

  bool is_rational() const { return lower_ == upper_; }
  const Polynomial& defining_polynomial() const { return polynomial_; }
  const Rational& lower() const { return lower_; }
  const Rational& upper() const { return upper_; }

  // Narrows the isolating interval to a width of at most `width` (> 0): Newton steps on dyadic
  // iterates certified by an exact sign change, bisection when that fails. Cost: a few exact
  // evaluations (quadratic convergence), one per halving in the fallback; an evaluation of a
  // defining polynomial of degree ~10³ with thousand-digit coefficients takes milliseconds, so
  // `deadline` is looked at before each: DeadlineExceeded once it has passed, the interval then
  // narrowed part of the way (still isolating). OK otherwise; with Never() always OK.
  Status RefineToWidth(const Rational& width, const Deadline& deadline = Deadline::Never());

  // A rational root p/q (lowest terms) of the primitive defining polynomial has q | a_n, so
  // a_n·x is an integer: rounding a_n·x at the interval's middle gives the one candidate, which
  // is tested exactly when it lies inside the interval; if it is the root, the number becomes
  // that rational (exact forms follow). Decisive once the interval is narrower than 1/(2·a_n);
  // otherwise a rational root may be missed (never invented). Cost: at most one evaluation.
  void RecogniseRational();

  // Nearest double (within one unit in the last place): refines to a relative width of 2^-70
  // and rounds the midpoint through dob::ToDouble — the exactness boundary.
  double ToDouble() const;

  // Decimal approximation with `digits` digits after the point, correct to within one unit
  // of the last digit.
  std::string ToDecimal(int digits) const;

  // A bracketing pair of decimals with `digits` digits after the point: lower rounded down,
  // upper rounded up, so the pair still isolates the number.
  std::pair<std::string, std::string> DecimalInterval(int digits) const;

 private:
  // Exact sign of the defining polynomial at x, in integer arithmetic (no gcds).
  int SignAt(const Rational& x) const;
  // One certified Newton refinement to `width`; false (interval unchanged) when it fails.
  bool TryNewton(const Rational& width, const Deadline& deadline);

  Polynomial polynomial_;
  std::vector<Integer> integer_coefficients_;  // of polynomial_, ascending
  Rational lower_, upper_;
  int sign_at_lower_ = 0;  // sign of the defining polynomial at lower_ (irrational case)
};

}  // namespace dob
