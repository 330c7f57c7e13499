#include "detail/linear_substitution.h"

#include <cassert>

namespace dob {

Polynomial ComposeLinear(const Polynomial& p, const Rational& offset, const Rational& scale) {
  const Polynomial inner(std::vector<Rational>{offset, scale});
  Polynomial out;
  for (int k = p.degree(); k >= 0; --k) {
    out *= inner;
    out += Polynomial::Constant(p.coefficient(k));
  }
  return out;
}

MultiPolynomial SubstituteLinear(const MultiPolynomial& p, int variable, const Rational& offset, const Rational& scale) {
  assert(variable >= 0 && variable < p.num_variables());
  MultiPolynomial out(p.num_variables());
  for (const auto& [rest, univariate] : p.CollectIn(variable)) {
    const Polynomial composed = ComposeLinear(univariate, offset, scale);
    MultiPolynomial::Exponents e = rest;
    for (int k = 0; k <= composed.degree(); ++k) {
      if (composed.coefficient(k) == 0) continue;
      e[static_cast<std::size_t>(variable)] = k;
      out += MultiPolynomial::Monomial(e, composed.coefficient(k));
    }
  }
  return out;
}

AlgebraicNumber LinearImage(const AlgebraicNumber& x, const Rational& offset, const Rational& scale) {
  assert(scale != 0);
  if (x.is_rational()) return AlgebraicNumber(offset + scale * x.lower());
  // y = offset + scale·x  ⇔  x = (y − offset)/scale = −offset/scale + (1/scale)·y.
  const Rational inverse_scale = 1 / scale;
  Polynomial q = ComposeLinear(x.defining_polynomial(), -offset * inverse_scale, inverse_scale);
  Rational a = offset + scale * x.lower(), b = offset + scale * x.upper();
  if (scale < 0) std::swap(a, b);
  return AlgebraicNumber(std::move(q), std::move(a), std::move(b));
}

namespace {

Rational Floor(const Rational& x) {
  Integer q;
  mpz_fdiv_q(q.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
  return Rational(q);
}

// 0 <= lo < hi (hi == nullptr: +∞).
Rational SimplestNonNegative(const Rational& lo, const Rational* hi) {
  const Rational n = Floor(lo);
  if (hi == nullptr || n + 1 < *hi) return n + 1;
  // (lo, hi) ⊂ [n, n + 1] holds no integer: continue with the reciprocals of the fractional parts.
  const Rational next_lo = 1 / (*hi - n);
  if (lo == n) return n + 1 / SimplestNonNegative(next_lo, nullptr);
  const Rational next_hi = 1 / (lo - n);
  return n + 1 / SimplestNonNegative(next_lo, &next_hi);
}

}  // namespace

Rational SimplestRationalBetween(const Rational* lo, const Rational* hi) {
  assert(lo == nullptr || hi == nullptr || *lo < *hi);
  if ((lo == nullptr || *lo < 0) && (hi == nullptr || *hi > 0)) return 0;
  if (lo != nullptr && *lo >= 0) return SimplestNonNegative(*lo, hi);
  // hi <= 0: mirror.
  const Rational mirrored_lo = -*hi;
  if (lo == nullptr) return -SimplestNonNegative(mirrored_lo, nullptr);
  const Rational mirrored_hi = -*lo;
  return -SimplestNonNegative(mirrored_lo, &mirrored_hi);
}

}  // namespace dob
