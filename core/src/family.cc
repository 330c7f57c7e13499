#include "core/family.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace dob {

namespace fv = family_variable;

PolynomialFamily PolynomialFamily::FromPolynomial(MultiPolynomial p, std::vector<UncertainParameter> parameters) {
  PolynomialFamily f;
  f.parameters = std::move(parameters);
  f.coefficients = std::move(p).CoefficientsIn(fv::kS);
  return f;
}

const char* FamilyStructureName(FamilyStructure s) {
  switch (s) {
    case FamilyStructure::kInterval: return "interval";
    case FamilyStructure::kAffine: return "affine";
    case FamilyStructure::kMultilinear: return "multilinear";
    case FamilyStructure::kPolynomial: return "polynomial";
  }
  return "unknown";
}

FamilyStructure ClassifyStructure(const PolynomialFamily& family) {
  const std::size_t m = family.parameters.size();
  std::vector<int> home(m, -1);  // the coefficient a parameter appears in, or -2 for several
  bool products = false;
  for (std::size_t k = 0; k < family.coefficients.size(); ++k) {
    for (const auto& [e, c] : family.coefficients[k].terms()) {
      int parameter_degree = 0;
      for (std::size_t j = 0; j < m; ++j) {
        int d = e[fv::kFirstParameter + j];
        if (d > 1) return FamilyStructure::kPolynomial;
        if (d == 1) {
          ++parameter_degree;
          int& h = home[j];
          h = (h == -1 || h == static_cast<int>(k)) ? static_cast<int>(k) : -2;
        }
      }
      if (parameter_degree > 1) products = true;
    }
  }
  if (products) return FamilyStructure::kMultilinear;
  for (int h : home) {
    if (h == -2) return FamilyStructure::kAffine;
  }
  return FamilyStructure::kInterval;
}

namespace {

// True when the groups (the s-polynomials multiplying each monomial in (g0, q)) certainly have
// no common factor, read off the family's shape without arithmetic: some group is a monomial
// c·s^a (its key occurs in one coefficient only), so any common factor is a power of s, and
// some group has a constant term (coefficient 0 is not empty), so s is not one. The usual
// characteristic polynomials pass (the plant's exact leading term makes a monomial group).
bool VisiblyCoprimeGroups(const PolynomialFamily& family) {
  const std::vector<MultiPolynomial>& c = family.coefficients;
  if (c.empty() || c.front().is_zero()) return false;
  for (std::size_t k = 0; k < c.size(); ++k) {
    for (const auto& [e, unused] : c[k].terms()) {
      bool elsewhere = false;
      for (std::size_t j = 0; j < c.size() && !elsewhere; ++j) elsewhere = j != k && c[j].terms().count(e) != 0;
      if (!elsewhere) return true;
    }
  }
  return false;
}

}  // namespace

CommonFactorSplit SplitCommonFactor(PolynomialFamily family) {
  if (VisiblyCoprimeGroups(family)) return {Polynomial::Constant(1), std::move(family)};
  // Group the terms by their (g0, q) exponents: each group is a polynomial in s.
  std::map<MultiPolynomial::Exponents, std::vector<Rational>> ascending;
  const std::size_t n = family.coefficients.size();
  for (std::size_t k = 0; k < n; ++k) {
    for (const auto& [e, c] : family.coefficients[k].terms()) {
      std::vector<Rational>& a = ascending[e];
      if (a.empty()) a.resize(n);
      a[k] = c;
    }
  }
  std::vector<MultiPolynomial::Exponents> keys;
  std::vector<Polynomial> groups;
  for (auto& [e, a] : ascending) {
    keys.push_back(e);
    groups.emplace_back(std::move(a));
  }
  if (groups.empty()) return {Polynomial::Constant(1), std::move(family)};
  // Candidate: gcd(G_0, Σ c_i·G_i) for fixed small multipliers c_i. The true gcd divides it, so
  // a constant candidate proves there is no common factor with one gcd over Q (the costly part);
  // otherwise every group is divided (the quotients are needed anyway) and, should one not be
  // divisible, the gcd is taken with it and the divisions start again.
  // The multipliers are powers of two (2^1 … 2^31, distinct for the first 31 groups): scaling a
  // rational by 2^e is a shift, not a multiplication with gcds.
  std::vector<Rational> combined(n);
  Rational term;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const auto exponent = static_cast<mp_bitcnt_t>(1 + (7 * i) % 31);
    const std::vector<Rational>& g = groups[i].coefficients();
    for (std::size_t k = 0; k < g.size(); ++k) {
      if (g[k] == 0) continue;
      mpq_mul_2exp(term.get_mpq_t(), g[k].get_mpq_t(), exponent);
      mpq_add(combined[k].get_mpq_t(), combined[k].get_mpq_t(), term.get_mpq_t());
    }
  }
  Polynomial factor = Gcd(groups.front(), Polynomial(std::move(combined)));
  std::vector<Polynomial> quotients(groups.size());
  for (std::size_t i = 0; i < groups.size();) {
    if (factor.degree() < 1) return {Polynomial::Constant(1), std::move(family)};
    PolynomialDivision d = DivideWithRemainder(groups[i], factor);
    if (!d.remainder.is_zero()) {
      factor = Gcd(factor, groups[i]);
      i = 0;
      continue;
    }
    quotients[i++] = std::move(d.quotient);
  }
  PolynomialFamily rest;
  rest.parameters = family.parameters;
  int degree = 0;
  for (const auto& q : quotients) degree = std::max(degree, q.degree());
  rest.coefficients.assign(static_cast<std::size_t>(degree) + 1, MultiPolynomial(family.num_variables()));
  for (std::size_t i = 0; i < quotients.size(); ++i) {
    for (int k = 0; k <= quotients[i].degree(); ++k) {
      if (quotients[i].coefficient(k) == 0) continue;
      rest.coefficients[static_cast<std::size_t>(k)] += MultiPolynomial::Monomial(keys[i], quotients[i].coefficient(k));
    }
  }
  return {factor, std::move(rest)};
}

std::vector<AffineCoefficient> AffineForm(const PolynomialFamily& family) {
  std::vector<AffineCoefficient> out(family.coefficients.size());
  const std::size_t m = family.parameters.size();
  // The g0 coefficients of each group: slot 0 the constant c_k, slot 1 + j the multiplier of
  // q_j (affine: a term holds at most one parameter, to the first power).
  std::vector<std::vector<Rational>> slots(m + 1);
  for (std::size_t k = 0; k < family.coefficients.size(); ++k) {
    for (auto& slot : slots) slot.clear();
    for (const auto& [e, c] : family.coefficients[k].terms()) {
      std::size_t which = 0;
      for (std::size_t j = 0; j < m; ++j) {
        if (e[fv::kFirstParameter + j] == 0) continue;
        assert(which == 0 && e[fv::kFirstParameter + j] == 1);
        which = 1 + j;
      }
      std::vector<Rational>& slot = slots[which];
      const auto power = static_cast<std::size_t>(e[fv::kG0]);
      if (slot.size() <= power) slot.resize(power + 1);
      slot[power] = c;  // each (g0 power, parameter) is one term
    }
    out[k].constant = Polynomial(std::move(slots[0]));
    for (std::size_t j = 0; j < m; ++j) {
      if (!slots[1 + j].empty()) out[k].terms.push_back({static_cast<int>(j), Polynomial(std::move(slots[1 + j]))});
    }
  }
  return out;
}

std::optional<std::pair<Rational, Rational>> FixedLeadingRange(const PolynomialFamily& family) {
  if (family.coefficients.empty()) return std::nullopt;
  Rational lo = 0, hi = 0;
  for (const auto& [e, c] : family.coefficients.back().terms()) {
    if (e[fv::kG0] != 0) return std::nullopt;
    int parameter = -1;
    for (std::size_t j = fv::kFirstParameter; j < e.size(); ++j) {
      if (e[j] == 0) continue;
      if (e[j] > 1 || parameter != -1) return std::nullopt;
      parameter = static_cast<int>(j) - fv::kFirstParameter;
    }
    if (parameter == -1) {
      lo += c;
      hi += c;
      continue;
    }
    const UncertainParameter& q = family.parameters[static_cast<std::size_t>(parameter)];
    const Rational x = c * q.lo, y = c * q.hi;
    lo += x < y ? x : y;
    hi += x < y ? y : x;
  }
  return std::make_pair(lo, hi);
}

std::vector<Rational> MemberAt(const PolynomialFamily& family, const Rational& g0, const std::vector<Rational>& parameters) {
  assert(parameters.size() == family.parameters.size());
  std::vector<const Rational*> values(static_cast<std::size_t>(family.num_variables()), nullptr);
  values[fv::kG0] = &g0;
  for (std::size_t j = 0; j < parameters.size(); ++j) values[fv::kFirstParameter + j] = &parameters[j];
  std::vector<Rational> out;
  out.reserve(family.coefficients.size());
  for (const auto& c : family.coefficients) {
    MultiPolynomial v = c.Substitute(values);
    out.push_back(v.is_zero() ? Rational(0) : v.terms().begin()->second);
  }
  return out;
}

}  // namespace dob
