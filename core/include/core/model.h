// The domain of a request: an uncertain plant, its exact nominal model, an outer controller and
// a DOb low-pass filter, and which loops must be robustly stable.
//
// Conventions: polynomials in s are held in ASCENDING powers here (the wire's descending order
// is converted by proto/). A Status names its field by domain path (core/domain_path.h, e.g.
// "plant.denominator[s^2]"); proto/ maps it to the JSON pointer of the field as written. Every
// coefficient of the plant is an exact value or a closed interval [lo, hi]; each interval is one
// independent uncertain parameter.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "polynomial/polynomial.h"

namespace dob {

struct CoefficientRange {
  Rational lo, hi;  // lo <= hi; lo == hi for an exact coefficient
  bool is_exact() const { return lo == hi; }
};

// A polynomial in s with possibly uncertain coefficients, ascending powers.
struct UncertainPolynomial {
  std::vector<CoefficientRange> ascending;
  int degree() const { return static_cast<int>(ascending.size()) - 1; }
};

struct Plant {
  UncertainPolynomial numerator, denominator;  // G = N/D
};

struct NominalModel {
  Polynomial numerator, denominator;  // Gn = Nn/Dn, exact
};

// C(s) = numerator/denominator, exact. Pid() builds kp + ki/s + kd·s in lowest terms.
struct Controller {
  Polynomial numerator, denominator;
  static Controller Pid(const Rational& kp, const Rational& ki, const Rational& kd);
};

// Q(s) = g0^n / (s^n + c_{n−1}·g0·s^{n−1} + … + c_1·g0^{n−1}·s + g0^n), Q(0) = 1.
// `denominator` holds [c_{n−1}, …, c_1] as on the wire (descending); empty means the binomial
// filter (s + g0)^n. Its normalised denominator t^n + c_{n−1}t^{n−1} + … + 1 must be Hurwitz
// (ValidateProblem), else Qd hides an unstable mode.
struct DobFilter {
  int order = 1;
  std::vector<Rational> denominator;
  // Ascending coefficients [1, c_1, …, c_{n−1}, 1] of t^n + … + 1 (binomial when empty).
  std::vector<Rational> NormalisedDenominator() const;
};

// C in lowest terms with a monic denominator: a PID with ki = 0 has Cd = 1, not s. `common` is
// the factor cancelled (a constant when numerator and denominator were coprime). Cost: one gcd.
struct ControllerInLowestTerms {
  Controller controller;
  Polynomial common;
};
ControllerInLowestTerms InLowestTerms(const Controller& controller);

enum class Loop { kInner, kOuter };
const char* LoopName(Loop loop);  // "inner" / "outer"

struct DobProblem {
  Plant plant;
  NominalModel nominal;
  Controller controller;
  DobFilter dob;
  std::vector<Loop> require = {Loop::kInner, Loop::kOuter};  // eq. 3.25 by default
};

// Documented limits (docs/api.md "Limits"); the server and CLI may raise or lower them by flag.
struct ProblemLimits {
  int max_degree = 40;        // degree in s of either characteristic polynomial
  int max_parameters = 12;    // uncertain (interval) coefficients of the plant
  int max_dob_order = 6;
  // Uncertain parameters in a family analysed by the Edge theorem (m·2^(m−1) edges).
  int max_edge_parameters = 7;
  Status Validate() const;
};

// Checks what makes a problem meaningless or too large, with the offending field:
// zero leading coefficients of the plant range, nominal model or controller; a zero
// controller denominator; a nominal numerator and denominator with a common factor; DOb order
// outside 1..max_dob_order; too many parameters; a characteristic polynomial above
// max_degree; an empty `require`. Cost: one polynomial gcd.
Status ValidateProblem(const DobProblem& problem, const ProblemLimits& limits);

// The rule for a polynomial as written (its coefficient list, ascending), in one place: the list
// is not empty, and its leading coefficient is not exactly zero (the degree is the one written; a
// list of zeros is refused with `zero_message`). `field` is the polynomial's domain path, e.g.
// "plant.numerator"; an error about the leading coefficient names "<field>[s^<degree>]".
// Cost O(coefficients).
Status CheckWrittenDegree(const UncertainPolynomial& written, std::string_view field,
                          std::string_view zero_message = "the polynomial is zero");

// An exact polynomial from its written coefficients: each must be exact (`why_exact` says why the
// model needs it, e.g. the nominal model is exact), then CheckWrittenDegree. Cost O(coefficients).
StatusOr<Polynomial> ExactPolynomial(UncertainPolynomial written, std::string_view field, std::string_view why_exact,
                                     std::string_view zero_message = "the polynomial is zero");

// Relative degree of the nominal model, deg Dn − deg Nn.
int NominalRelativeDegree(const NominalModel& nominal);

}  // namespace dob
