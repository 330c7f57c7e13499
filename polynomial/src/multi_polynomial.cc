#include "polynomial/multi_polynomial.h"

#include <cassert>

namespace dob {

MultiPolynomial MultiPolynomial::Constant(int num_variables, const Rational& c) {
  MultiPolynomial p(num_variables);
  p.AddTerm(Exponents(static_cast<std::size_t>(num_variables), 0), c);
  return p;
}

MultiPolynomial MultiPolynomial::Variable(int num_variables, int index) {
  assert(index >= 0 && index < num_variables);
  MultiPolynomial p(num_variables);
  Exponents e(static_cast<std::size_t>(num_variables), 0);
  e[static_cast<std::size_t>(index)] = 1;
  p.AddTerm(e, 1);
  return p;
}

MultiPolynomial MultiPolynomial::Monomial(const Exponents& e, const Rational& c) {
  MultiPolynomial p(static_cast<int>(e.size()));
  p.AddTerm(e, c);
  return p;
}

MultiPolynomial MultiPolynomial::FromUnivariate(int num_variables, int index, const Polynomial& u) {
  MultiPolynomial p(num_variables);
  Exponents e(static_cast<std::size_t>(num_variables), 0);
  for (int k = 0; k <= u.degree(); ++k) {
    e[static_cast<std::size_t>(index)] = k;
    p.AddTerm(e, u.coefficients()[static_cast<std::size_t>(k)]);
  }
  return p;
}

void MultiPolynomial::AddTerm(const Exponents& e, const Rational& c) {
  if (c == 0) return;
  auto [it, inserted] = terms_.try_emplace(e, c);
  if (!inserted) {
    it->second += c;
    if (it->second == 0) terms_.erase(it);
  }
}

int MultiPolynomial::DegreeIn(int variable) const {
  int d = -1;
  for (const auto& [e, c] : terms_) d = std::max(d, e[static_cast<std::size_t>(variable)]);
  return d;
}

MultiPolynomial& MultiPolynomial::operator+=(const MultiPolynomial& other) {
  assert(other.num_variables_ == num_variables_);
  for (const auto& [e, c] : other.terms_) AddTerm(e, c);
  return *this;
}

MultiPolynomial& MultiPolynomial::operator-=(const MultiPolynomial& other) {
  assert(other.num_variables_ == num_variables_);
  for (const auto& [e, c] : other.terms_) AddTerm(e, -c);
  return *this;
}

MultiPolynomial& MultiPolynomial::operator*=(const Rational& c) {
  if (c == 0) {
    terms_.clear();
    return *this;
  }
  for (auto& [e, a] : terms_) a *= c;
  return *this;
}

namespace {

// The coefficient of a constant polynomial c ≠ 0 (one term, every exponent zero), else null.
const Rational* ConstantValue(const std::map<MultiPolynomial::Exponents, Rational>& terms) {
  if (terms.size() != 1) return nullptr;
  const auto& [e, c] = *terms.begin();
  for (int x : e) {
    if (x != 0) return nullptr;
  }
  return &c;
}

}  // namespace

MultiPolynomial operator*(const MultiPolynomial& a, const MultiPolynomial& b) {
  assert(a.num_variables_ == b.num_variables_);
  // A constant factor (the loops' numerators once the shared factor is divided out are often 1)
  // scales a copy: no exponent sums, no look-ups.
  for (const auto& [constant, other] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    if (const Rational* c = ConstantValue(constant->terms_)) {
      MultiPolynomial p = *other;
      if (*c != 1) p *= *c;
      return p;
    }
  }
  MultiPolynomial p(a.num_variables_);
  MultiPolynomial::Exponents e(static_cast<std::size_t>(a.num_variables_));
  Rational product;  // one temporary for the whole product, updated in place
  for (const auto& [ea, ca] : a.terms_) {
    for (const auto& [eb, cb] : b.terms_) {
      for (std::size_t i = 0; i < e.size(); ++i) e[i] = ea[i] + eb[i];
      auto [it, inserted] = p.terms_.try_emplace(e);
      if (inserted) {
        MultiplyInto(it->second, ca, cb);
      } else {
        MultiplyInto(product, ca, cb);
        mpq_add(it->second.get_mpq_t(), it->second.get_mpq_t(), product.get_mpq_t());
        if (it->second == 0) p.terms_.erase(it);
      }
    }
  }
  return p;
}

std::vector<MultiPolynomial> MultiPolynomial::CoefficientsIn(int variable) && {
  std::vector<MultiPolynomial> out(static_cast<std::size_t>(DegreeIn(variable) + 1), MultiPolynomial(num_variables_));
  const auto v = static_cast<std::size_t>(variable);
  while (!terms_.empty()) {
    auto node = terms_.extract(terms_.begin());
    auto& to = out[static_cast<std::size_t>(node.key()[v])].terms_;
    node.key()[v] = 0;
    // Keys arrive in increasing order within a coefficient when `variable` leads the
    // exponents (s, as the families have it): the end is then the right place at once.
    to.insert(to.end(), std::move(node));
  }
  return out;
}

std::vector<MultiPolynomial> MultiPolynomial::CoefficientsIn(int variable) const& {
  MultiPolynomial copy = *this;
  return std::move(copy).CoefficientsIn(variable);
}

std::map<MultiPolynomial::Exponents, Polynomial> MultiPolynomial::CollectIn(int variable) const {
  std::map<Exponents, std::vector<Rational>> grouped;
  for (const auto& [e, c] : terms_) {
    Exponents rest = e;
    auto k = static_cast<std::size_t>(rest[static_cast<std::size_t>(variable)]);
    rest[static_cast<std::size_t>(variable)] = 0;
    auto& coefficients = grouped[rest];
    if (coefficients.size() <= k) coefficients.resize(k + 1);
    coefficients[k] += c;
  }
  std::map<Exponents, Polynomial> out;
  for (auto& [e, coefficients] : grouped) out.emplace(e, Polynomial(std::move(coefficients)));
  return out;
}

MultiPolynomial MultiPolynomial::Substitute(const std::vector<const Rational*>& values) const {
  assert(static_cast<int>(values.size()) == num_variables_);
  MultiPolynomial p(num_variables_);
  for (const auto& [e, c] : terms_) {
    Exponents rest = e;
    Rational factor = c;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i] == nullptr || rest[i] == 0) continue;
      Rational power;
      mpz_pow_ui(power.get_num_mpz_t(), values[i]->get_num_mpz_t(), static_cast<unsigned long>(rest[i]));
      mpz_pow_ui(power.get_den_mpz_t(), values[i]->get_den_mpz_t(), static_cast<unsigned long>(rest[i]));
      factor *= power;
      rest[i] = 0;
    }
    p.AddTerm(rest, factor);
  }
  return p;
}

std::string MultiPolynomial::ToString(const std::vector<std::string>& names) const {
  if (terms_.empty()) return "0";
  std::string out;
  for (auto it = terms_.rbegin(); it != terms_.rend(); ++it) {
    const auto& [e, c] = *it;
    std::string monomial;
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (e[i] == 0) continue;
      if (!monomial.empty()) monomial += "*";
      monomial += names[i];
      if (e[i] > 1) monomial += "^" + std::to_string(e[i]);
    }
    Rational magnitude = abs(c);
    if (out.empty()) {
      if (c < 0) out += "-";
    } else {
      out += c < 0 ? " - " : " + ";
    }
    if (monomial.empty()) {
      out += dob::ToString(magnitude);
    } else if (magnitude == 1) {
      out += monomial;
    } else {
      out += dob::ToString(magnitude) + "*" + monomial;
    }
  }
  return out;
}

Polynomial MultiPolynomial::ToUnivariate(int variable) const {
  std::vector<Rational> a(static_cast<std::size_t>(std::max(DegreeIn(variable) + 1, 0)));
  for (const auto& [e, c] : terms_) {
    for (std::size_t i = 0; i < e.size(); ++i) assert(static_cast<int>(i) == variable || e[i] == 0);
    a[static_cast<std::size_t>(e[static_cast<std::size_t>(variable)])] += c;
  }
  return Polynomial(std::move(a));
}

}  // namespace dob
