#include "core/model.h"

#include "core/domain_path.h"
#include "polynomial/hurwitz.h"

#include <algorithm>
#include <iterator>

namespace dob {

Controller Controller::Pid(const Rational& kp, const Rational& ki, const Rational& kd) {
  // kp + ki/s + kd·s = (kd s^2 + kp s + ki)/s; with ki = 0 the s cancels: a PD, Cd = 1.
  if (ki == 0) return {Polynomial(std::vector<Rational>{kp, kd}), Polynomial::Constant(1)};
  return {Polynomial(std::vector<Rational>{ki, kp, kd}), Polynomial::Monomial(1, 1)};
}

std::vector<Rational> DobFilter::NormalisedDenominator() const {
  std::vector<Rational> a(static_cast<std::size_t>(order) + 1);
  a[0] = 1;
  a[static_cast<std::size_t>(order)] = 1;
  for (int k = 1; k < order; ++k) {
    if (denominator.empty()) {
      Integer binomial;
      mpz_bin_uiui(binomial.get_mpz_t(), static_cast<unsigned long>(order), static_cast<unsigned long>(k));
      a[static_cast<std::size_t>(k)] = Rational(binomial);
    } else {
      a[static_cast<std::size_t>(k)] = denominator[static_cast<std::size_t>(order - 1 - k)];  // wire order c_{n−1} first
    }
  }
  return a;
}

ControllerInLowestTerms InLowestTerms(const Controller& c) {
  ControllerInLowestTerms out;
  out.common = Gcd(c.numerator, c.denominator);
  if (out.common.degree() >= 1) {
    out.controller.numerator = DivideWithRemainder(c.numerator, out.common).quotient;
    out.controller.denominator = DivideWithRemainder(c.denominator, out.common).quotient;
  } else {  // coprime (the usual case): nothing to divide
    out.controller = c;
  }
  const Rational lead = out.controller.denominator.leading();
  out.controller.numerator *= Rational(1 / lead);
  out.controller.denominator *= Rational(1 / lead);
  return out;
}

const char* LoopName(Loop loop) { return loop == Loop::kInner ? "inner" : "outer"; }

Status ProblemLimits::Validate() const {
  if (max_degree < 1 || max_degree > 200) return InvalidArgument("max_degree must be in 1..200");
  if (max_parameters < 0 || max_parameters > 30) return InvalidArgument("max_parameters must be in 0..30");
  if (max_dob_order < 1 || max_dob_order > 20) return InvalidArgument("max_dob_order must be in 1..20");
  if (max_edge_parameters < 0 || max_edge_parameters > 20) return InvalidArgument("max_edge_parameters must be in 0..20");
  return Status::Ok();
}

int NominalRelativeDegree(const NominalModel& nominal) {
  return nominal.denominator.degree() - nominal.numerator.degree();
}

Status CheckWrittenDegree(const UncertainPolynomial& u, std::string_view field, std::string_view zero_message) {
  if (u.ascending.empty()) return InvalidArgument("the coefficient list is empty", std::string(field));
  const CoefficientRange& lead = u.ascending.back();
  if (lead.lo != 0 || lead.hi != 0) return Status::Ok();
  const bool all_zero = std::all_of(u.ascending.begin(), u.ascending.end(),
                                    [](const CoefficientRange& c) { return c.lo == 0 && c.hi == 0; });
  if (all_zero) return InvalidArgument(std::string(zero_message), std::string(field));
  return InvalidArgument("the leading coefficient is zero; drop it or give the polynomial's true degree",
                         CoefficientPath(field, u.degree()));
}

StatusOr<Polynomial> ExactPolynomial(UncertainPolynomial u, std::string_view field, std::string_view why_exact,
                                     std::string_view zero_message) {
  for (int k = 0; k <= u.degree(); ++k) {
    if (!u.ascending[static_cast<std::size_t>(k)].is_exact()) {
      return InvalidArgument("an interval is not allowed here: " + std::string(why_exact), CoefficientPath(field, k));
    }
  }
  DOB_RETURN_IF_ERROR(CheckWrittenDegree(u, field, zero_message));
  std::vector<Rational> a;
  a.reserve(u.ascending.size());
  for (auto& c : u.ascending) a.push_back(std::move(c.lo));
  return Polynomial(std::move(a));
}

Status ValidateProblem(const DobProblem& p, const ProblemLimits& limits) {
  DOB_RETURN_IF_ERROR(limits.Validate());
  DOB_RETURN_IF_ERROR(CheckWrittenDegree(p.plant.numerator, "plant.numerator"));
  DOB_RETURN_IF_ERROR(CheckWrittenDegree(p.plant.denominator, "plant.denominator"));
  if (p.nominal.numerator.is_zero()) return InvalidArgument("the nominal numerator is zero", "nominal.numerator");
  if (p.nominal.denominator.is_zero()) return InvalidArgument("the nominal denominator is zero", "nominal.denominator");
  if (p.controller.denominator.is_zero()) {
    return InvalidArgument("the controller denominator is zero", "controller.denominator");
  }
  if (p.controller.numerator.is_zero()) {
    return InvalidArgument("the controller is zero (C(s) = 0): give a controller with at least one non-zero gain",
                           "controller");
  }
  Polynomial common = Gcd(p.nominal.numerator, p.nominal.denominator);
  if (common.degree() > 0) {
    return InvalidArgument("the nominal numerator and denominator share the factor " + common.ToString("s") +
                               "; cancel it (a DOb built on a non-minimal nominal model hides that mode)",
                           "nominal");
  }
  if (p.dob.order < 1 || p.dob.order > limits.max_dob_order) {
    return InvalidArgument("the DOb order must be an integer from 1 to " + std::to_string(limits.max_dob_order),
                           "dob.order");
  }
  if (!p.dob.denominator.empty()) {
    if (static_cast<int>(p.dob.denominator.size()) != p.dob.order - 1) {
      return InvalidArgument("a DOb filter of order " + std::to_string(p.dob.order) + " has " +
                                 std::to_string(p.dob.order - 1) + " free denominator coefficients [c_{n−1}, …, c_1]; got " +
                                 std::to_string(p.dob.denominator.size()),
                             "dob.denominator");
    }
    if (!IsHurwitz(p.dob.NormalisedDenominator())) {
      return InvalidArgument("the DOb filter's denominator t^n + c_{n−1}t^{n−1} + … + c_1 t + 1 is not Hurwitz: Q would "
                             "hide an unstable mode for every g0",
                             "dob.denominator");
    }
  }
  int parameters = 0;
  for (const auto* u : {&p.plant.numerator, &p.plant.denominator}) {
    for (const auto& c : u->ascending) parameters += c.is_exact() ? 0 : 1;
  }
  if (parameters > limits.max_parameters) {
    return LimitExceeded("the plant has " + std::to_string(parameters) + " uncertain coefficients; the limit is " +
                             std::to_string(limits.max_parameters),
                         "plant");
  }
  // Degree of P_o = deg Cd + deg Nn + max(deg D + n, deg N + deg Dn) (an upper bound; cancellation can only
  // lower it), with the numerator of C possibly dominating.
  const int n = p.dob.order;
  const int inner = p.nominal.numerator.degree() + std::max(p.plant.denominator.degree() + n,
                                                             p.plant.numerator.degree() + p.nominal.denominator.degree());
  const int outer = std::max(p.controller.denominator.degree() + inner,
                             p.plant.numerator.degree() + p.nominal.numerator.degree() + p.controller.numerator.degree() + n);
  if (std::max(inner, outer) > limits.max_degree) {
    // Point at the polynomial that contributes most to the degree.
    struct Part {
      int degree;
      const char* path;
      const char* name;
    };
    const Part parts[] = {{p.plant.denominator.degree(), "plant.denominator", "the plant's denominator"},
                          {p.plant.numerator.degree(), "plant.numerator", "the plant's numerator"},
                          {p.nominal.denominator.degree(), "nominal.denominator", "the nominal denominator"},
                          {p.nominal.numerator.degree(), "nominal.numerator", "the nominal numerator"},
                          {p.controller.denominator.degree(), "controller.denominator", "the controller's denominator"},
                          {p.controller.numerator.degree(), "controller.numerator", "the controller's numerator"},
                          {p.dob.order, "dob.order", "the DOb order"}};
    const Part* largest = std::max_element(std::begin(parts), std::end(parts),
                                           [](const Part& a, const Part& b) { return a.degree < b.degree; });
    return LimitExceeded("the characteristic polynomials would have degree " + std::to_string(std::max(inner, outer)) +
                             "; the limit is " + std::to_string(limits.max_degree) + " (the largest contribution: " +
                             largest->name + ", degree " + std::to_string(largest->degree) + ")",
                         largest->path);
  }
  if (p.require.empty()) return InvalidArgument("require must name at least one loop", "require");
  return Status::Ok();
}

}  // namespace dob
