#include "core/family_problem.h"

#include "core/domain_path.h"

#include <algorithm>
#include <set>

namespace dob {

namespace fv = family_variable;

std::string FamilyProblem::CoefficientPath(int k) { return dob::CoefficientPath("coefficients", k); }

Status ValidateFamilyProblem(const FamilyProblem& p, const ProblemLimits& limits) {
  if (p.coefficients.empty()) return InvalidArgument("the coefficient list is empty", "coefficients");
  if (p.degree() > limits.max_degree) {
    return LimitExceeded("the family has degree " + std::to_string(p.degree()) + " in s; the limit is " +
                             std::to_string(limits.max_degree),
                         "coefficients");
  }
  const int m = static_cast<int>(p.parameters.size());
  if (m > limits.max_parameters) {
    return LimitExceeded("the family has " + std::to_string(m) +
                             " parameters (named ones and interval coefficients); the limit is " +
                             std::to_string(limits.max_parameters),
                         "parameters");
  }
  std::set<std::string> names;
  for (const auto& q : p.parameters) {
    if (q.name.empty()) return InvalidArgument("a parameter needs a name", q.origin);
    if (!names.insert(q.name).second) return InvalidArgument("the parameter name \"" + q.name + "\" is used twice", q.origin);
    if (q.lo > q.hi) {
      return InvalidArgument("interval minimum " + ToString(q.lo) + " exceeds its maximum " + ToString(q.hi), q.origin);
    }
  }
  if (p.free) {
    if (p.free->name.empty()) return InvalidArgument("the free parameter needs a name", "free.name");
    if (names.count(p.free->name) != 0) {
      return InvalidArgument("the free parameter \"" + p.free->name + "\" has the name of a box parameter", "free.name");
    }
    if (p.free->min && p.free->max && *p.free->min > *p.free->max) {
      return InvalidArgument("range minimum " + ToString(*p.free->min) + " exceeds its maximum " + ToString(*p.free->max),
                             "free.range");
    }
  }
  const int nv = fv::kFirstParameter + m;
  for (int k = 0; k <= p.degree(); ++k) {
    const MultiPolynomial& c = p.coefficients[static_cast<std::size_t>(k)];
    const std::string path = FamilyProblem::CoefficientPath(k);
    if (c.num_variables() != nv) {
      return InvalidArgument("the coefficient has " + std::to_string(c.num_variables()) + " variables, expected " +
                                 std::to_string(nv),
                             path);
    }
    if (c.DegreeIn(fv::kS) > 0) return InvalidArgument("a coefficient must not depend on s", path);
    if (!p.free && c.DegreeIn(fv::kG0) > 0) {
      return InvalidArgument("the coefficient uses a free parameter, but none is declared", path);
    }
    if (c.DegreeIn(fv::kG0) > limits.max_degree) {
      return LimitExceeded("the coefficient has degree " + std::to_string(c.DegreeIn(fv::kG0)) + " in the free parameter \"" +
                               p.free->name + "\"; the limit is " + std::to_string(limits.max_degree),
                           path);
    }
  }
  if (p.coefficients.back().is_zero()) {
    return InvalidArgument("the leading coefficient is zero; drop it or give the polynomial's true degree",
                           FamilyProblem::CoefficientPath(p.degree()));
  }
  return Status::Ok();
}

namespace {

// p with variable i moved to new_index[i] in a layout of `num_variables` (every variable with
// new_index −1 must be absent).
MultiPolynomial Reindex(const MultiPolynomial& p, const std::vector<int>& new_index, int num_variables) {
  MultiPolynomial out(num_variables);
  for (const auto& [e, c] : p.terms()) {
    MultiPolynomial::Exponents f(static_cast<std::size_t>(num_variables), 0);
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (e[i] != 0) f[static_cast<std::size_t>(new_index[i])] = e[i];
    }
    out += MultiPolynomial::Monomial(f, c);
  }
  return out;
}

}  // namespace

PolynomialFamily BuildFamily(const FamilyProblem& p, std::vector<std::string>& notes) {
  const int m = static_cast<int>(p.parameters.size());
  const int nv = fv::kFirstParameter + m;
  std::vector<const Rational*> values(static_cast<std::size_t>(nv), nullptr);
  for (int j = 0; j < m; ++j) {
    const FamilyParameter& q = p.parameters[static_cast<std::size_t>(j)];
    if (q.lo == q.hi) values[static_cast<std::size_t>(fv::kFirstParameter + j)] = &q.lo;
  }
  std::vector<MultiPolynomial> substituted;
  for (const auto& c : p.coefficients) substituted.push_back(c.Substitute(values));

  std::vector<int> new_index(static_cast<std::size_t>(nv), -1);
  new_index[fv::kS] = fv::kS;
  new_index[fv::kG0] = fv::kG0;
  std::vector<UncertainParameter> kept;
  for (int j = 0; j < m; ++j) {
    const FamilyParameter& q = p.parameters[static_cast<std::size_t>(j)];
    if (q.lo == q.hi) continue;
    const int variable = fv::kFirstParameter + j;
    const bool used = std::any_of(substituted.begin(), substituted.end(),
                                  [&](const MultiPolynomial& c) { return c.DegreeIn(variable) > 0; });
    if (!used) {
      notes.push_back("the parameter " + q.name + " occurs in no coefficient");
      continue;
    }
    new_index[static_cast<std::size_t>(variable)] = fv::kFirstParameter + static_cast<int>(kept.size());
    kept.push_back({q.name, q.origin, q.lo, q.hi});
  }
  PolynomialFamily family;
  family.parameters = std::move(kept);
  for (const auto& c : substituted) family.coefficients.push_back(Reindex(c, new_index, family.num_variables()));
  if (p.free && std::all_of(family.coefficients.begin(), family.coefficients.end(),
                            [](const MultiPolynomial& c) { return c.DegreeIn(fv::kG0) <= 0; })) {
    notes.push_back("the free parameter " + p.free->name + " occurs in no coefficient: the answer is the same for every " +
                    p.free->name);
  }
  return family;
}

}  // namespace dob
