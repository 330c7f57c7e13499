#include "polynomial/polynomial.h"

#include <algorithm>
#include <cassert>
#include <ostream>
#include <utility>

namespace dob {

Polynomial::Polynomial(std::vector<Rational> ascending) : coefficients_(std::move(ascending)) { Trim(); }

Polynomial Polynomial::Constant(const Rational& c) { return Polynomial(std::vector<Rational>{c}); }

Polynomial Polynomial::Monomial(const Rational& c, int power) {
  assert(power >= 0);
  std::vector<Rational> a(static_cast<std::size_t>(power) + 1);
  a.back() = c;
  return Polynomial(std::move(a));
}

void Polynomial::Trim() {
  while (!coefficients_.empty() && coefficients_.back() == 0) coefficients_.pop_back();
}

Rational Polynomial::coefficient(int k) const {
  if (k < 0 || k > degree()) return 0;
  return coefficients_[static_cast<std::size_t>(k)];
}

Rational Polynomial::leading() const { return is_zero() ? Rational(0) : coefficients_.back(); }

Rational Polynomial::Evaluate(const Rational& x) const {
  Rational value = 0;
  for (auto it = coefficients_.rbegin(); it != coefficients_.rend(); ++it) value = value * x + *it;
  return value;
}

Polynomial Polynomial::Derivative() const {
  if (degree() < 1) return {};
  std::vector<Rational> d(coefficients_.size() - 1);
  for (std::size_t k = 1; k < coefficients_.size(); ++k) d[k - 1] = coefficients_[k] * static_cast<long>(k);
  return Polynomial(std::move(d));
}

Polynomial Polynomial::operator-() const {
  Polynomial r = *this;
  for (auto& c : r.coefficients_) c = -c;
  return r;
}

Polynomial& Polynomial::operator+=(const Polynomial& other) {
  if (other.coefficients_.size() > coefficients_.size()) coefficients_.resize(other.coefficients_.size());
  for (std::size_t k = 0; k < other.coefficients_.size(); ++k) coefficients_[k] += other.coefficients_[k];
  Trim();
  return *this;
}

Polynomial& Polynomial::AddMultiple(const Polynomial& p, const Rational& c) {
  if (p.coefficients_.size() > coefficients_.size()) coefficients_.resize(p.coefficients_.size());
  Rational term;
  for (std::size_t k = 0; k < p.coefficients_.size(); ++k) {
    if (sgn(p.coefficients_[k]) == 0) continue;  // multipliers in g0 are mostly monomials
    MultiplyInto(term, p.coefficients_[k], c);
    mpq_add(coefficients_[k].get_mpq_t(), coefficients_[k].get_mpq_t(), term.get_mpq_t());
  }
  Trim();
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& other) {
  if (other.coefficients_.size() > coefficients_.size()) coefficients_.resize(other.coefficients_.size());
  for (std::size_t k = 0; k < other.coefficients_.size(); ++k) coefficients_[k] -= other.coefficients_[k];
  Trim();
  return *this;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  if (a.is_zero() || b.is_zero()) return {};
  // A constant factor scales a copy (·1, the usual common factor, is then a copy).
  if (a.degree() == 0) return b * a.coefficients_.front();
  if (b.degree() == 0) return a * b.coefficients_.front();
  std::vector<Rational> c(a.coefficients_.size() + b.coefficients_.size() - 1);
  Rational term;
  for (std::size_t i = 0; i < a.coefficients_.size(); ++i) {
    if (a.coefficients_[i] == 0) continue;
    for (std::size_t j = 0; j < b.coefficients_.size(); ++j) {
      if (b.coefficients_[j] == 0) continue;
      MultiplyInto(term, a.coefficients_[i], b.coefficients_[j]);
      mpq_add(c[i + j].get_mpq_t(), c[i + j].get_mpq_t(), term.get_mpq_t());
    }
  }
  return Polynomial(std::move(c));
}

Polynomial& Polynomial::operator*=(const Polynomial& other) { return *this = *this * other; }

Polynomial& Polynomial::operator*=(const Rational& c) {
  if (c == 0) {
    coefficients_.clear();
    return *this;
  }
  if (c == 1) return *this;
  for (auto& a : coefficients_) a *= c;
  return *this;
}

std::string Polynomial::ToString(const std::string& variable) const {
  if (is_zero()) return "0";
  std::string out;
  for (int k = degree(); k >= 0; --k) {
    const Rational& c = coefficients_[static_cast<std::size_t>(k)];
    if (c == 0) continue;
    Rational magnitude = abs(c);
    if (out.empty()) {
      if (c < 0) out += "-";
    } else {
      out += c < 0 ? " - " : " + ";
    }
    bool unit = magnitude == 1 && k > 0;
    if (!unit) out += dob::ToString(magnitude);
    if (k > 0) {
      if (!unit) out += "*";
      out += variable;
      if (k > 1) out += "^" + std::to_string(k);
    }
  }
  return out;
}

std::ostream& operator<<(std::ostream& out, const Polynomial& p) { return out << p.ToString("x"); }

Polynomial Power(const Polynomial& p, int k) {
  Polynomial result = Polynomial::Constant(1);
  for (int i = 0; i < k; ++i) result *= p;
  return result;
}

PolynomialDivision DivideWithRemainder(const Polynomial& a, const Polynomial& b) {
  assert(!b.is_zero());
  std::vector<Rational> r = a.coefficients();
  int db = b.degree();
  if (a.degree() < db) return {Polynomial(), a};
  std::vector<Rational> q(static_cast<std::size_t>(a.degree() - db) + 1);
  const std::vector<Rational>& bc = b.coefficients();
  const Rational& lead = bc.back();
  const bool monic = lead == 1;  // the usual divisor (a monic gcd): no divisions
  Rational product;
  for (int k = a.degree(); k >= db; --k) {
    Rational& factor = q[static_cast<std::size_t>(k - db)];
    if (monic) {
      factor = r[static_cast<std::size_t>(k)];
    } else {
      mpq_div(factor.get_mpq_t(), r[static_cast<std::size_t>(k)].get_mpq_t(), lead.get_mpq_t());
    }
    if (factor == 0) continue;
    // r −= factor·x^(k−db)·b below x^k (r's x^k term cancels and is dropped with the rest).
    for (int j = 0; j < db; ++j) {
      Rational& c = r[static_cast<std::size_t>(k - db + j)];
      mpq_mul(product.get_mpq_t(), factor.get_mpq_t(), bc[static_cast<std::size_t>(j)].get_mpq_t());
      mpq_sub(c.get_mpq_t(), c.get_mpq_t(), product.get_mpq_t());
    }
  }
  r.resize(static_cast<std::size_t>(db));
  return {Polynomial(std::move(q)), Polynomial(std::move(r))};
}

int CountRealRootsIn(const Polynomial& p, const Rational& a, const Rational& b) {
  assert(!p.is_zero() && a <= b);
  Polynomial f = SquareFreePart(p);
  if (f.degree() < 1) return 0;
  const std::vector<Integer> c = PrimitiveIntegerCoefficients(f);
  const std::vector<std::vector<Integer>> sturm = IntegerSturmSequence(c);
  assert(!sturm.empty());  // f is square-free
  // V(a) − V(b) counts the roots in (a, b]; a root at a itself is added.
  const bool root_at_a = sgn(HomogeneousValue(c, a.get_num(), a.get_den())) == 0;
  return SturmVariationsAt(sturm, a) - SturmVariationsAt(sturm, b) + (root_at_a ? 1 : 0);
}

std::vector<std::vector<Integer>> IntegerSturmSequence(const std::vector<Integer>& p) {
  std::vector<std::vector<Integer>> s;
  s.reserve(p.size());
  s.push_back(p);
  s.push_back(IntegerDerivative(p));
  Integer content;
  while (s.back().size() > 1) {
    std::vector<Integer> r = s[s.size() - 2];
    const std::vector<Integer>& b = s.back();
    const Integer lead = b.back();
    // lead^m·A = Q·B + R: each step cancels r's top term against lead·x^shift·b.
    int m = 0;
    while (r.size() >= b.size()) {
      const Integer top = r.back();
      const std::size_t shift = r.size() - b.size();
      for (auto& c : r) mpz_mul(c.get_mpz_t(), c.get_mpz_t(), lead.get_mpz_t());
      for (std::size_t i = 0; i + 1 < b.size(); ++i) mpz_submul(r[shift + i].get_mpz_t(), top.get_mpz_t(), b[i].get_mpz_t());
      r.pop_back();  // lead·top − top·lead
      ++m;
      while (!r.empty() && r.back() == 0) r.pop_back();
    }
    if (r.empty()) return {};  // B divides A: p and p' share a factor
    // −rem(A, B) = −R / lead^m: negate R unless lead^m < 0.
    const bool negate = m % 2 == 0 || sgn(lead) > 0;
    content = 0;
    for (const auto& c : r) mpz_gcd(content.get_mpz_t(), content.get_mpz_t(), c.get_mpz_t());
    for (auto& c : r) {
      mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), content.get_mpz_t());
      if (negate) mpz_neg(c.get_mpz_t(), c.get_mpz_t());
    }
    s.push_back(std::move(r));
  }
  return s;
}

int SturmVariationsAt(const std::vector<std::vector<Integer>>& sequence, const Rational& x) {
  return SignChanges(sequence, [&x](const std::vector<Integer>& q) { return sgn(HomogeneousValue(q, x.get_num(), x.get_den())); });
}

int SturmVariationsAtZero(const std::vector<std::vector<Integer>>& sequence) {
  return SignChanges(sequence, [](const std::vector<Integer>& q) { return sgn(q.front()); });
}

int SturmVariationsAtInfinity(const std::vector<std::vector<Integer>>& sequence) {
  return SignChanges(sequence, [](const std::vector<Integer>& q) { return sgn(q.back()); });
}

Polynomial SquareFreePart(const Polynomial& p) {
  if (p.degree() < 1) return p.is_zero() ? p : Polynomial::Constant(1);
  Polynomial g = Gcd(p, p.Derivative());
  Polynomial q = DivideWithRemainder(p, g).quotient;
  return q * Rational(1 / q.leading());
}

std::vector<Integer> PrimitiveIntegerCoefficients(const Polynomial& p) {
  assert(!p.is_zero());
  Integer lcm_den = 1;
  for (const auto& c : p.coefficients()) {
    if (mpz_cmp_ui(c.get_den_mpz_t(), 1) != 0) mpz_lcm(lcm_den.get_mpz_t(), lcm_den.get_mpz_t(), c.get_den_mpz_t());
  }
  const bool integral = lcm_den == 1;  // the usual case for determinants: no scaling at all
  std::vector<Integer> out;
  out.reserve(p.coefficients().size());
  Integer content = 0;
  for (const auto& c : p.coefficients()) {
    Integer n;
    if (integral) {
      n = c.get_num();
    } else {
      ScaleToInteger(n, c, lcm_den);
    }
    if (content != 1) mpz_gcd(content.get_mpz_t(), content.get_mpz_t(), n.get_mpz_t());
    out.push_back(std::move(n));
  }
  if (p.leading() < 0) content = -content;
  if (content != 1) {
    for (auto& n : out) mpz_divexact(n.get_mpz_t(), n.get_mpz_t(), content.get_mpz_t());
  }
  return out;
}

namespace {

using u64 = unsigned long long;
__extension__ typedef unsigned __int128 u128;  // a GCC/Clang extension, on every 64-bit target here
constexpr u64 kP = (1ULL << 61) - 1;

u64 MulModP(u64 x, u64 y) {  // x·y mod 2^61 − 1 for x, y < p: fold the high bits (2^61 ≡ 1)
  const u128 t = static_cast<u128>(x) * y;
  u64 r = static_cast<u64>(t & kP) + static_cast<u64>(t >> 61);  // < 2^62
  r = (r & kP) + (r >> 61);
  return r >= kP ? r - kP : r;
}

u64 InverseModP(u64 x) {  // x^(p−2), x ≠ 0
  u64 result = 1, base = x;
  for (u64 e = kP - 2; e > 0; e >>= 1) {
    if (e & 1) result = MulModP(result, base);
    base = MulModP(base, base);
  }
  return result;
}

// Whether the images x, y (leading entries non-zero, degrees ≥ 1) have a constant gcd over F_p.
bool CoprimeModP(std::vector<u64> x, std::vector<u64> y) {
  if (x.size() < y.size()) std::swap(x, y);
  while (y.size() > 1) {  // Euclid over F_p, division-free: x ← lead(y)·x − lead(x)·X^shift·y
    const u64 lead = y.back();  // scaling by a non-zero constant keeps the gcd's degree
    while (x.size() >= y.size()) {
      const u64 factor = x.back();
      const std::size_t shift = x.size() - y.size();
      for (std::size_t i = 0; i < shift; ++i) x[i] = MulModP(x[i], lead);
      for (std::size_t i = 0; i < y.size(); ++i) {
        const u64 left = MulModP(x[shift + i], lead), right = MulModP(factor, y[i]);
        x[shift + i] = left >= right ? left - right : left + kP - right;
      }
      while (!x.empty() && x.back() == 0) x.pop_back();
      if (x.empty()) return false;  // y divides x: a gcd of degree ≥ 1 mod p
    }
    std::swap(x, y);
  }
  return y.size() == 1;  // a non-zero constant remainder
}

}  // namespace

bool CertainlyCoprime(const std::vector<Integer>& a, const std::vector<Integer>& b) {
  const auto reduce = [](const std::vector<Integer>& c) {
    std::vector<u64> out;
    out.reserve(c.size());
    for (const auto& x : c) out.push_back(static_cast<u64>(mpz_fdiv_ui(x.get_mpz_t(), kP)));
    return out;
  };
  std::vector<u64> x = reduce(a), y = reduce(b);
  if (x.back() == 0 || y.back() == 0) return false;  // p divides a leading coefficient: say nothing
  return CoprimeModP(std::move(x), std::move(y));
}

bool CertainlyCoprime(const Polynomial& a, const Polynomial& b) {
  // Each coefficient n/d becomes n·d⁻¹ mod p (a multiple of the primitive integer polynomial, by
  // a unit mod p: the same gcd degree). No certificate when p divides a denominator or a leading
  // coefficient. All the denominators are inverted together (Montgomery's trick: one
  // exponentiation and three multiplications per coefficient).
  if (a.degree() < 1 || b.degree() < 1) return false;
  const std::size_t na = a.coefficients().size(), total = na + b.coefficients().size();
  std::vector<u64> numerator(total), prefix(total);
  u64 running = 1;
  for (std::size_t i = 0; i < total; ++i) {
    const Rational& c = i < na ? a.coefficients()[i] : b.coefficients()[i - na];
    numerator[i] = static_cast<u64>(mpz_fdiv_ui(c.get_num_mpz_t(), kP));
    const u64 d = static_cast<u64>(mpz_fdiv_ui(c.get_den_mpz_t(), kP));
    if (d == 0) return false;
    prefix[i] = running;  // product of the denominators before i
    running = MulModP(running, d);
  }
  u64 inverse = InverseModP(running);  // of the product of all denominators
  std::vector<u64> x(na), y(total - na);
  for (std::size_t i = total; i-- > 0;) {
    const Rational& c = i < na ? a.coefficients()[i] : b.coefficients()[i - na];
    const u64 d_inverse = MulModP(inverse, prefix[i]);  // 1/d_i
    inverse = MulModP(inverse, static_cast<u64>(mpz_fdiv_ui(c.get_den_mpz_t(), kP)));
    (i < na ? x[i] : y[i - na]) = MulModP(numerator[i], d_inverse);
  }
  if (x.back() == 0 || y.back() == 0) return false;
  return CoprimeModP(std::move(x), std::move(y));
}

std::vector<Integer> IntegerDerivative(const std::vector<Integer>& a) {
  std::vector<Integer> out;
  if (a.size() < 2) return out;
  out.reserve(a.size() - 1);
  for (std::size_t i = 1; i < a.size(); ++i) out.push_back(a[i] * static_cast<unsigned long>(i));
  return out;
}

Integer HomogeneousValue(const std::vector<Integer>& a, const Integer& p, const Integer& q) {
  assert(!a.empty());
  const std::size_t n = a.size() - 1;
  // Each step multiplies by p and adds a coefficient times a power of q: the result has at most
  // n·max(bits p, bits q) + max bits a_i + n + 1 bits. Allocating that once saves a reallocation
  // (and copy) per step, which is most of the cost for the small inputs of the sweep.
  std::size_t coefficient_bits = 0;
  for (const auto& c : a) coefficient_bits = std::max(coefficient_bits, mpz_sizeinbase(c.get_mpz_t(), 2));
  const std::size_t step_bits = std::max(mpz_sizeinbase(p.get_mpz_t(), 2), mpz_sizeinbase(q.get_mpz_t(), 2));
  Integer value, q_power;
  mpz_realloc2(value.get_mpz_t(), static_cast<mp_bitcnt_t>(n * step_bits + coefficient_bits + n + 2));
  mpz_realloc2(q_power.get_mpz_t(), static_cast<mp_bitcnt_t>(n * step_bits + 1));
  value = a.back();
  q_power = 1;
  for (std::size_t i = n; i-- > 0;) {  // in place: no gmpxx temporaries
    mpz_mul(q_power.get_mpz_t(), q_power.get_mpz_t(), q.get_mpz_t());
    mpz_mul(value.get_mpz_t(), value.get_mpz_t(), p.get_mpz_t());
    mpz_addmul(value.get_mpz_t(), a[i].get_mpz_t(), q_power.get_mpz_t());
  }
  return value;
}

Polynomial PrimitivePart(const Polynomial& p) { return FromIntegerCoefficients(PrimitiveIntegerCoefficients(p)); }

Polynomial FromIntegerCoefficients(const std::vector<Integer>& ascending) {
  std::vector<Rational> a;
  a.reserve(ascending.size());
  for (const auto& n : ascending) a.emplace_back(n);
  return Polynomial(std::move(a));
}

}  // namespace dob
