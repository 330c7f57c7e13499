// Elimination in κ for bivariate polynomials, with CGAL's Polynomial package over GMP
// integers: square-free parts, resultants and subresultants. The second (and last) CGAL
// translation unit of the project.
#include <CGAL/Gmpz.h>
#include <CGAL/Polynomial.h>
#include <CGAL/Polynomial_traits_d.h>

#include <exception>

#include "polynomial/bivariate.h"

namespace dob {
namespace {

using K1 = CGAL::Polynomial<CGAL::Gmpz>;  // in g
using K2 = CGAL::Polynomial<K1>;          // in κ (outermost), coefficients in g
using Traits = CGAL::Polynomial_traits_d<K2>;

K1 ToKernelIntegers(const std::vector<Integer>& ascending) {
  std::vector<CGAL::Gmpz> c;
  for (const auto& n : ascending) c.emplace_back(n.get_mpz_t());
  return K1(c.begin(), c.end());
}

// p scaled by a positive integer so that all coefficients are integers.
K2 ToKernel(const BivariatePolynomial& p) {
  Integer lcm = 1;
  for (const auto& c : p.coefficients()) {
    for (const auto& q : c.coefficients()) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), q.get_den_mpz_t());
  }
  std::vector<K1> outer;
  for (const auto& c : p.coefficients()) {
    std::vector<Integer> ints;
    for (const auto& q : c.coefficients()) ints.push_back(q.get_num() * (lcm / q.get_den()));
    outer.push_back(ToKernelIntegers(ints));
  }
  return K2(outer.begin(), outer.end());
}

Polynomial FromKernel(const K1& p) {
  std::vector<Rational> a;
  if (!CGAL::is_zero(p)) {
    for (int k = 0; k <= p.degree(); ++k) a.emplace_back(Integer(p[k].mpz()));
  }
  return Polynomial(std::move(a));
}

BivariatePolynomial FromKernel(const K2& p) {
  std::vector<Polynomial> c;
  if (!CGAL::is_zero(p)) {
    for (int k = 0; k <= p.degree(); ++k) c.push_back(FromKernel(p[k]));
  }
  return BivariatePolynomial(std::move(c));
}

// True when a and b (integer coefficients, degree ≥ 1) are certainly coprime: their gcd modulo
// the prime 2^61 − 1, which divides neither leading coefficient, is a constant. (The image of
// the gcd over Q divides both images, so a constant gcd mod p means a constant gcd over Q.)
// False means "not shown" — the caller computes the gcd properly. Cost: O(deg²) word operations.
bool CertainlyCoprime(const std::vector<Integer>& a, const std::vector<Integer>& b) {
  using u64 = unsigned long long;
  __extension__ typedef unsigned __int128 u128;  // a GCC/Clang extension, on every 64-bit target here
  constexpr u64 kP = (1ULL << 61) - 1;
  const auto mul = [](u64 x, u64 y) { return static_cast<u64>((static_cast<u128>(x) * y) % kP); };
  const auto inverse = [&](u64 x) {  // x^(p−2)
    u64 result = 1, base = x;
    for (u64 e = kP - 2; e > 0; e >>= 1) {
      if (e & 1) result = mul(result, base);
      base = mul(base, base);
    }
    return result;
  };
  const auto reduce = [](const std::vector<Integer>& c) {
    std::vector<u64> out;
    for (const auto& x : c) out.push_back(static_cast<u64>(mpz_fdiv_ui(x.get_mpz_t(), kP)));
    return out;
  };
  std::vector<u64> x = reduce(a), y = reduce(b);
  if (x.back() == 0 || y.back() == 0) return false;  // p divides a leading coefficient: say nothing
  if (x.size() < y.size()) std::swap(x, y);
  while (y.size() > 1) {  // Euclid over F_p; y has degree ≥ 1 here
    const u64 lead = inverse(y.back());
    while (x.size() >= y.size()) {
      const u64 factor = mul(x.back(), lead);
      const std::size_t shift = x.size() - y.size();
      for (std::size_t i = 0; i < y.size(); ++i) x[shift + i] = (x[shift + i] + kP - mul(factor, y[i])) % kP;
      while (!x.empty() && x.back() == 0) x.pop_back();
      if (x.empty()) return false;  // y divides x: a gcd of degree ≥ 1 mod p
    }
    std::swap(x, y);
  }
  return y.size() == 1;  // a non-zero constant remainder
}

}  // namespace

Polynomial Gcd(const Polynomial& a, const Polynomial& b) {
  if (a.is_zero() && b.is_zero()) return Polynomial();
  if (a.is_zero() || b.is_zero()) {
    const Polynomial& p = a.is_zero() ? b : a;
    return p * Rational(1 / p.leading());
  }
  if (a.degree() == 0 || b.degree() == 0) return Polynomial::Constant(1);
  // Most gcds asked for are 1 (no common factor): a modular certificate settles those cheaply.
  const std::vector<Integer> ia = PrimitiveIntegerCoefficients(a), ib = PrimitiveIntegerCoefficients(b);
  if (CertainlyCoprime(ia, ib)) return Polynomial::Constant(1);
  const auto small = [](const Polynomial& p) {
    if (p.degree() > 8) return false;
    for (const auto& c : p.coefficients()) {
      if (mpz_sizeinbase(c.get_num_mpz_t(), 2) + mpz_sizeinbase(c.get_den_mpz_t(), 2) > 256) return false;
    }
    return true;
  };
  if (small(a) && small(b)) {
    // Small inputs (the interval path's common factors): Euclid over Q beats the modular set-up;
    // large ones (edge determinants) would explode in it.
    Polynomial x = a, y = b;
    while (!y.is_zero()) {
      Polynomial r = DivideWithRemainder(x, y).remainder;
      x = std::move(y);
      y = std::move(r);
    }
    return x * Rational(1 / x.leading());
  }
  Polynomial g = FromKernel(CGAL::Polynomial_traits_d<K1>::Gcd_up_to_constant_factor()(
      ToKernelIntegers(ia), ToKernelIntegers(ib)));
  return g * Rational(1 / g.leading());
}

StatusOr<BivariatePolynomial> SquareFreePartInKappa(const BivariatePolynomial& p) {
  if (p.degree_in_kappa() < 1) return p;
  try {
    return FromKernel(Traits::Make_square_free()(ToKernel(p)));
  } catch (const std::exception& e) {
    return InternalError(std::string("square-free part failed: ") + e.what());
  }
}

StatusOr<KappaElimination> EliminateKappa(const BivariatePolynomial& p) {
  if (p.degree_in_kappa() < 2) return InternalError("elimination in κ needs κ-degree >= 2");
  try {
    K2 k = ToKernel(p);
    std::vector<K2> sres;
    Traits::Polynomial_subresultants()(k, Traits::Differentiate()(k), std::back_inserter(sres));
    if (sres.size() < 2) return InternalError("subresultant sequence too short");
    KappaElimination out;
    const K2& s0 = sres[0];  // the resultant, constant in κ
    out.resultant = CGAL::is_zero(s0) ? Polynomial() : FromKernel(s0[0]);
    const K2& s1 = sres[1];
    if (!CGAL::is_zero(s1)) {
      out.s0 = FromKernel(s1[0]);
      if (s1.degree() >= 1) out.s1 = FromKernel(s1[1]);
    }
    return out;
  } catch (const std::exception& e) {
    return InternalError(std::string("elimination in κ failed: ") + e.what());
  }
}

}  // namespace dob
