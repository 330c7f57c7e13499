#include "core/loop.h"

#include <algorithm>

#include "core/domain_path.h"
#include "polynomial/hurwitz.h"

namespace dob {
namespace {

namespace fv = family_variable;

struct SymbolicPlant {
  std::vector<UncertainParameter> parameters;
  MultiPolynomial numerator, denominator;
};

SymbolicPlant MakeSymbolicPlant(const Plant& plant) {
  SymbolicPlant out;
  int m = 0;
  for (const auto* u : {&plant.numerator, &plant.denominator}) {
    for (const auto& c : u->ascending) m += c.is_exact() ? 0 : 1;
  }
  const int vars = fv::kFirstParameter + m;
  int next = 0;
  const auto build = [&](const UncertainPolynomial& u, const char* letter, const char* base) {
    MultiPolynomial p(vars);
    MultiPolynomial::Exponents e(static_cast<std::size_t>(vars), 0);
    for (int k = 0; k <= u.degree(); ++k) {
      const CoefficientRange& c = u.ascending[static_cast<std::size_t>(k)];
      e[fv::kS] = k;
      if (c.is_exact()) {  // c·s^k
        p.AddTerm(e, c.lo);
        continue;
      }
      out.parameters.push_back({std::string(letter) + std::to_string(k),
                                CoefficientPath(base, k), c.lo, c.hi});
      const auto parameter = static_cast<std::size_t>(fv::kFirstParameter + next++);
      e[parameter] = 1;  // q·s^k
      p.AddTerm(e, 1);
      e[parameter] = 0;
    }
    return p;
  };
  out.numerator = build(plant.numerator, "beta", "plant.numerator");
  out.denominator = build(plant.denominator, "alpha", "plant.denominator");
  return out;
}

// `p` is the characteristic polynomial divided by the monic `known` factor already;
// `known_hurwitz` says whether `known` is Hurwitz.
LoopFamily Finish(Loop loop, const Polynomial& known, bool known_hurwitz, MultiPolynomial p,
                  const std::vector<UncertainParameter>& parameters) {
  CommonFactorSplit split = SplitCommonFactor(PolynomialFamily::FromPolynomial(std::move(p), parameters));
  LoopFamily f;
  f.loop = loop;
  f.common_factor = known * split.factor;
  // The whole shared factor (a product is Hurwitz iff its factors are): `known` (e.g. Nn when
  // N = Nn) can hold a right-half-plane root too.
  f.common_factor_hurwitz = known_hurwitz && IsHurwitz(split.factor);
  f.reduced = std::move(split.rest);
  return f;
}

}  // namespace

DobLoops BuildLoopFamilies(const DobProblem& problem) {
  DobLoops out;
  ControllerInLowestTerms reduced = InLowestTerms(problem.controller);
  out.controller = std::move(reduced.controller);
  const Polynomial& common = reduced.common;
  if (common.degree() > 0) {
    out.warnings.push_back("controller reduced to lowest terms: the common factor " + common.ToString("s") +
                           " of its numerator and denominator was cancelled");
  }
  out.nominal_numerator_hurwitz = IsHurwitz(problem.nominal.numerator);
  out.nominal_denominator_hurwitz = IsHurwitz(problem.nominal.denominator);
  const int order = problem.dob.order;
  const int relative_degree = NominalRelativeDegree(problem.nominal);
  if (order < relative_degree) {
    out.warnings.push_back("Q/Gn is not realisable: the DOb order " + std::to_string(order) +
                           " is below the nominal model's relative degree " + std::to_string(relative_degree));
  }

  SymbolicPlant plant = MakeSymbolicPlant(problem.plant);
  const int vars = fv::kFirstParameter + static_cast<int>(plant.parameters.size());
  const auto in_s = [vars](const Polynomial& p) { return MultiPolynomial::FromUnivariate(vars, fv::kS, p); };
  // Qd = Σ_k c_k·g0^(n−k)·s^k, Qn = g0^n.
  const std::vector<Rational> c = problem.dob.NormalisedDenominator();
  MultiPolynomial qd(vars);
  MultiPolynomial::Exponents e(static_cast<std::size_t>(vars), 0);
  for (int k = 0; k <= order; ++k) {
    e[fv::kS] = k;
    e[fv::kG0] = order - k;
    qd += MultiPolynomial::Monomial(e, c[static_cast<std::size_t>(k)]);
  }
  e[fv::kS] = 0;
  e[fv::kG0] = order;
  const MultiPolynomial qn = MultiPolynomial::Monomial(e, 1);
  // inner = Nn·Pd·(Qd − Qn) + Pn·Dn·Qn and outer = Cd·inner + Pn·Nn·Cn·Qd. When the plant
  // numerator is exact, F = gcd(Nn, Pn) divides both (in the paper's setting Pn = Nn, the usual
  // shared factor): it is divided out before the products, so that SplitCommonFactor only has
  // to look for what else is shared — the same factor in the end, found at a fraction of the
  // cost (gcds and divisions over Q[s] of every coefficient group were a tenth of a request).
  Polynomial known = Polynomial::Constant(1);
  Polynomial nominal_numerator = problem.nominal.numerator;
  MultiPolynomial pn = plant.numerator;
  const auto& pn_ranges = problem.plant.numerator.ascending;
  if (std::all_of(pn_ranges.begin(), pn_ranges.end(), [](const CoefficientRange& c) { return c.is_exact(); })) {
    std::vector<Rational> ascending;
    for (const auto& c : pn_ranges) ascending.push_back(c.lo);
    const Polynomial exact(std::move(ascending));
    known = Gcd(nominal_numerator, exact);
    if (known.degree() >= 1) {
      nominal_numerator = DivideWithRemainder(nominal_numerator, known).quotient;
      pn = in_s(DivideWithRemainder(exact, known).quotient);
    } else {
      known = Polynomial::Constant(1);
    }
  }
  MultiPolynomial nn = in_s(nominal_numerator), dn = in_s(problem.nominal.denominator);
  MultiPolynomial inner = nn * plant.denominator * (qd - qn) + pn * dn * qn;
  MultiPolynomial outer =
      in_s(out.controller.denominator) * inner + pn * in_s(problem.nominal.numerator * out.controller.numerator) * qd;
  const bool known_hurwitz = known.degree() < 1 || IsHurwitz(known);
  out.inner = Finish(Loop::kInner, known, known_hurwitz, std::move(inner), plant.parameters);
  out.outer = Finish(Loop::kOuter, known, known_hurwitz, std::move(outer), plant.parameters);
  return out;
}

}  // namespace dob
