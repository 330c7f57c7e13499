// Gcds and square-free parts with CGAL's Polynomial package over GMP integers (its modular
// gcd): the second (and last) CGAL translation unit of the project. The resultants and
// subresultants of the elimination in κ are in bivariate.cc, by evaluation and interpolation.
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

// b = λ·a for a rational λ: compared term by term (equal leading coefficients: equal terms;
// otherwise a_k·lead(b) = b_k·lead(a)), stopping at the first difference.
bool Proportional(const Polynomial& a, const Polynomial& b) {
  if (a.degree() != b.degree()) return false;
  const std::vector<Rational>&ca = a.coefficients(), &cb = b.coefficients();
  const Rational &la = ca.back(), &lb = cb.back();
  if (la == lb) return ca == cb;
  Rational x, y;
  for (std::size_t k = 0; k + 1 < ca.size(); ++k) {
    mpq_mul(x.get_mpq_t(), ca[k].get_mpq_t(), lb.get_mpq_t());
    mpq_mul(y.get_mpq_t(), cb[k].get_mpq_t(), la.get_mpq_t());
    if (x != y) return false;
  }
  return true;
}

}  // namespace

Polynomial Gcd(const Polynomial& a, const Polynomial& b) {
  if (a.is_zero() && b.is_zero()) return Polynomial();
  if (a.is_zero() || b.is_zero()) {
    const Polynomial& p = a.is_zero() ? b : a;
    return p * Rational(1 / p.leading());
  }
  if (a.degree() == 0 || b.degree() == 0) return Polynomial::Constant(1);
  if (Proportional(a, b)) return a * Rational(1 / a.leading());  // the plant's numerator is the nominal one
  // Most gcds asked for are 1 (no common factor): a modular certificate settles those cheaply.
  if (CertainlyCoprime(a, b)) return Polynomial::Constant(1);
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
      ToKernelIntegers(PrimitiveIntegerCoefficients(a)), ToKernelIntegers(PrimitiveIntegerCoefficients(b))));
  return g * Rational(1 / g.leading());
}

StatusOr<BivariatePolynomial> SquareFreePartInY(const BivariatePolynomial& p, const Deadline& deadline) {
  if (p.degree_in_y() < 1) return p;
  // One CGAL call, which cannot be stopped: the deadline is looked at before and after it.
  DOB_RETURN_IF_ERROR(deadline.Check("the square-free part of an edge's Hurwitz determinant"));
  try {
    BivariatePolynomial out = FromKernel(Traits::Make_square_free()(ToKernel(p)));
    DOB_RETURN_IF_ERROR(deadline.Check("the square-free part of an edge's Hurwitz determinant"));
    return out;
  } catch (const std::exception& e) {
    return InternalError(std::string("square-free part failed: ") + e.what());
  }
}

}  // namespace dob
