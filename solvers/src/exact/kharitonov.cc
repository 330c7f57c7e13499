#include "solvers/exact/kharitonov.h"

#include <algorithm>

namespace dob {

const char* KharitonovLabelName(KharitonovLabel label) {
  switch (label) {
    case KharitonovLabel::kMinusMinus: return "--";
    case KharitonovLabel::kMinusPlus: return "-+";
    case KharitonovLabel::kPlusMinus: return "+-";
    case KharitonovLabel::kPlusPlus: return "++";
  }
  return "??";
}

bool TakesUpperBound(KharitonovLabel label, int k) {
  // Rows: eq. 3.15 sign of q_k for k mod 4 = 0, 1, 2, 3.
  static constexpr bool kUpper[4][4] = {
      {false, false, true, true},   // --
      {false, true, true, false},   // -+
      {true, false, false, true},   // +-
      {true, true, false, false},   // ++
  };
  return kUpper[static_cast<int>(label)][k % 4];
}

namespace {

// m(g0) > 0 at the sample (g0 > 0): no evaluation when every coefficient is non-negative (the
// usual multipliers, c·g0^k with c > 0), which a non-zero m then is.
bool PositiveAt(const Polynomial& m, const Rational& g0) {
  const std::vector<Rational>& c = m.coefficients();
  if (sgn(g0) > 0 && std::all_of(c.begin(), c.end(), [](const Rational& x) { return sgn(x) >= 0; })) return !m.is_zero();
  return m.Evaluate(g0) > 0;
}

}  // namespace

CoefficientBoundsInG0 IntervalHullBounds(const std::vector<AffineCoefficient>& form,
                                         const std::vector<UncertainParameter>& parameters,
                                         const Rational& sample_g0) {
  CoefficientBoundsInG0 out;
  for (const auto& coefficient : form) {
    Polynomial lo = coefficient.constant, hi = coefficient.constant;
    for (const auto& term : coefficient.terms) {
      const UncertainParameter& q = parameters[static_cast<std::size_t>(term.parameter)];
      bool positive = PositiveAt(term.multiplier, sample_g0);
      lo.AddMultiple(term.multiplier, positive ? q.lo : q.hi);
      hi.AddMultiple(term.multiplier, positive ? q.hi : q.lo);
    }
    out.lo.push_back(std::move(lo));
    out.hi.push_back(std::move(hi));
  }
  return out;
}

CoefficientBounds IntervalHullAt(const std::vector<AffineCoefficient>& form,
                                 const std::vector<UncertainParameter>& parameters, const Rational& g0) {
  CoefficientBounds out;
  for (const auto& coefficient : form) {
    Rational c = coefficient.constant.Evaluate(g0), lo = c, hi = c;
    for (const auto& term : coefficient.terms) {
      const UncertainParameter& q = parameters[static_cast<std::size_t>(term.parameter)];
      Rational m = term.multiplier.Evaluate(g0);
      Rational a = m * q.lo, b = m * q.hi;
      lo += a < b ? a : b;
      hi += a < b ? b : a;
    }
    out.lo.push_back(std::move(lo));
    out.hi.push_back(std::move(hi));
  }
  return out;
}

}  // namespace dob
