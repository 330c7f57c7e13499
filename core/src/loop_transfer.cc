#include "core/loop_transfer.h"

#include <utility>
#include <vector>

namespace dob {
BivariatePolynomial DobDenominator(const DobFilter& dob) {
  const std::vector<Rational> a = dob.NormalisedDenominator();
  const int n = dob.order;
  std::vector<Polynomial> coefficients;
  coefficients.reserve(a.size());
  for (int k = 0; k <= n; ++k) coefficients.push_back(Polynomial::Monomial(a[static_cast<std::size_t>(k)], n - k));
  return BivariatePolynomial(std::move(coefficients));
}

LoopTransfers NominalLoopTransfers(const DobProblem& problem, Loop loop) {
  const BivariatePolynomial qd = DobDenominator(problem.dob);
  const BivariatePolynomial qn = BivariatePolynomial::InX(Polynomial::Monomial(1, problem.dob.order));  // g0^n
  const BivariatePolynomial one_minus_q = qd - qn;  // (1 − Q)·Qd
  const BivariatePolynomial nn = BivariatePolynomial::InY(problem.nominal.numerator);
  const BivariatePolynomial dn = BivariatePolynomial::InY(problem.nominal.denominator);
  if (loop == Loop::kInner) return {{one_minus_q, qd}, {qn, qd}, {qn * dn, qd * nn}};  // U = Q/Gn
  const Controller c = InLowestTerms(problem.controller).controller;
  const Polynomial& cn = c.numerator;
  const Polynomial& cd = c.denominator;
  const BivariatePolynomial plant_controller = BivariatePolynomial::InY(problem.nominal.numerator * cn);  // Nn·Nc
  const BivariatePolynomial open = BivariatePolynomial::InY(problem.nominal.denominator * cd);        // Dn·Dc
  const BivariatePolynomial closed = open + plant_controller;                                          // Dn·Dc + Nn·Nc
  const BivariatePolynomial denominator = qd * closed;
  // U = (C + Q/Gn)/(1 + Gn·C) = (Nc·Qd·Nn + g0^n·Dn·Dc)·Dn / (Qd·Nn·(Dn·Dc + Nn·Nc)).
  const BivariatePolynomial effort = (qd * plant_controller + qn * open) * dn;
  return {{one_minus_q * open, denominator}, {qn * open + qd * plant_controller, denominator}, {effort, nn * denominator}};
}

TransferInG0 Weighted(const Polynomial& weight_numerator, const Polynomial& weight_denominator, const TransferInG0& f) {
  return {BivariatePolynomial::InY(weight_numerator) * f.numerator, BivariatePolynomial::InY(weight_denominator) * f.denominator};
}

TransferInG0 Scaled(const TransferInG0& f, const Rational& c) {
  return {BivariatePolynomial::InY(Polynomial::Constant(c)) * f.numerator, f.denominator};
}

}  // namespace dob
