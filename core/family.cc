#include "core/family.h"

#include <algorithm>
#include <cassert>

namespace dob {

namespace fv = family_variable;

PolynomialFamily PolynomialFamily::FromPolynomial(const MultiPolynomial& p, std::vector<UncertainParameter> parameters) {
  PolynomialFamily f;
  f.parameters = std::move(parameters);
  f.coefficients = p.CoefficientsIn(fv::kS);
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

CommonFactorSplit SplitCommonFactor(const PolynomialFamily& family) {
  MultiPolynomial whole(family.num_variables());
  for (std::size_t k = 0; k < family.coefficients.size(); ++k) {
    whole += family.coefficients[k] * MultiPolynomial::FromUnivariate(family.num_variables(), fv::kS,
                                                                      Polynomial::Monomial(1, static_cast<int>(k)));
  }
  const std::map<MultiPolynomial::Exponents, Polynomial> groups = whole.CollectIn(fv::kS);
  // The gcd of the two lowest-degree groups is the candidate; each other group is then only
  // divided (its quotient is needed anyway), and a gcd is taken again only for a group the
  // candidate does not divide. Gcds over Q are the costly part: most families need one.
  std::vector<const std::pair<const MultiPolynomial::Exponents, Polynomial>*> order;
  for (const auto& g : groups) order.push_back(&g);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) { return a->second.degree() < b->second.degree(); });
  Polynomial factor;
  std::vector<Polynomial> quotients(order.size());
  bool divided_all = false;
  while (!divided_all) {
    divided_all = true;
    if (factor.is_zero()) {
      for (std::size_t i = 0; i < order.size() && i < 2; ++i) factor = Gcd(factor, order[i]->second);
    }
    if (factor.degree() < 1) return {Polynomial::Constant(1), family};
    for (std::size_t i = 0; i < order.size(); ++i) {
      PolynomialDivision d = DivideWithRemainder(order[i]->second, factor);
      if (!d.remainder.is_zero()) {
        factor = Gcd(factor, order[i]->second);
        divided_all = false;
        break;
      }
      quotients[i] = std::move(d.quotient);
    }
  }
  MultiPolynomial rest(family.num_variables());
  for (std::size_t i = 0; i < order.size(); ++i) {
    MultiPolynomial::Exponents full = order[i]->first;  // this group's (g0, q) exponents, with s re-attached
    for (int k = 0; k <= quotients[i].degree(); ++k) {
      full[fv::kS] = k;
      rest += MultiPolynomial::Monomial(full, quotients[i].coefficient(k));
    }
  }
  return {factor, PolynomialFamily::FromPolynomial(rest, family.parameters)};
}

std::vector<AffineCoefficient> AffineForm(const PolynomialFamily& family) {
  std::vector<AffineCoefficient> out(family.coefficients.size());
  const int m = static_cast<int>(family.parameters.size());
  for (std::size_t k = 0; k < family.coefficients.size(); ++k) {
    // Group by parameter exponents; the g0 polynomial of each group is the multiplier.
    for (const auto& [e, p] : family.coefficients[k].CollectIn(fv::kG0)) {
      int which = -1;
      for (int j = 0; j < m; ++j) {
        if (e[static_cast<std::size_t>(fv::kFirstParameter + j)] == 0) continue;
        assert(which == -1 && e[static_cast<std::size_t>(fv::kFirstParameter + j)] == 1);
        which = j;
      }
      if (which == -1) {
        out[k].constant = p;
      } else {
        out[k].terms.push_back({which, p});
      }
    }
    std::sort(out[k].terms.begin(), out[k].terms.end(),
              [](const AffineCoefficient::Term& a, const AffineCoefficient::Term& b) { return a.parameter < b.parameter; });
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
