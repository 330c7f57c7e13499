// A polynomial family given directly (POST /v1/family): its box parameters, its optional free
// parameter, its coefficients — the domain of AnalyzeFamily (solvers/family_analysis.h), here so
// that its meaning is checked in core/ like the DOb problem's (model.h).
//
// Conventions: coefficients ascending in s, in core/family.h's variable layout; a Status names its
// field by domain path (core/domain_path.h: "coefficients[s^2]", "parameters.q1", "free.range").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/family.h"
#include "core/model.h"

namespace dob {

// One box parameter of the request: a named one, or an interval coefficient (anonymous on the
// wire; named "c<k>" after the power k of s it multiplies, with "_" appended until it differs
// from every other name).
struct FamilyParameter {
  std::string name;
  std::string origin;  // domain path: "parameters.q1" or "coefficients[s^0]"
  Rational lo, hi;     // lo <= hi; lo == hi is a constant
};

// The parameter without a box. A missing end is unbounded.
struct FreeParameter {
  std::string name;
  std::optional<Rational> min, max;  // min <= max when both are set
};

struct FamilyProblem {
  std::vector<FamilyParameter> parameters;
  std::optional<FreeParameter> free;
  // Ascending in s (coefficients[k] multiplies s^k; the wire's index is degree − k). Each has
  // 2 + parameters.size() variables: 0 = s (must not occur), 1 = the free parameter (must not
  // occur without `free`), 2 + j = parameters[j].
  std::vector<MultiPolynomial> coefficients;

  int degree() const { return static_cast<int>(coefficients.size()) - 1; }
  // The domain path of the coefficient of s^k: "coefficients[s^k]".
  static std::string CoefficientPath(int k);
};

// Checks what makes a family meaningless or too large, with the offending field:
// InvalidArgument for empty coefficients, a zero leading coefficient (as written, before
// constants are substituted), s or an undeclared free parameter in a coefficient, bad or
// duplicate names, lo > hi, min > max; LimitExceeded for a degree in s or in the free parameter
// above limits.max_degree or more than limits.max_parameters parameters. Cost O(terms).
Status ValidateFamilyProblem(const FamilyProblem& problem, const ProblemLimits& limits);

// The family to analyse: parameters with lo == hi substituted as constants, parameters that occur
// in no coefficient dropped (each with a note in `notes`, as is a free parameter that occurs
// nowhere). Expects a problem that passed ValidateFamilyProblem. Cost O(terms · parameters).
PolynomialFamily BuildFamily(const FamilyProblem& problem, std::vector<std::string>& notes);

}  // namespace dob
