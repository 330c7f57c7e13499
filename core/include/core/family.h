// Polynomial families: a characteristic polynomial whose coefficients depend on the DOb
// bandwidth g0 and on uncertain parameters in a box.
//
// Variable layout of every MultiPolynomial here: index 0 = s, 1 = g0, 2 + j = parameter j
// (FamilyVariables). A family is held in ascending powers of s; coefficient k is a polynomial
// in (g0, q) with no s. The structure of a family (docs/ARCHITECTURE.md §3) decides which theorem is exact:
// interval → Kharitonov, affine → Edge theorem, multilinear/polynomial → neither.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "polynomial/multi_polynomial.h"

namespace dob {

namespace family_variable {
inline constexpr int kS = 0;
inline constexpr int kG0 = 1;
inline constexpr int kFirstParameter = 2;
}  // namespace family_variable

struct UncertainParameter {
  std::string name;    // "q1", "q2", ... in the order of appearance
  std::string origin;  // domain path of what introduced it, e.g. "plant.denominator[s^2]" (core/domain_path.h)
  Rational lo, hi;     // lo < hi
};

struct PolynomialFamily {
  std::vector<UncertainParameter> parameters;
  std::vector<MultiPolynomial> coefficients;  // ascending in s; each in (g0, q) only

  int degree() const { return static_cast<int>(coefficients.size()) - 1; }
  int num_variables() const { return family_variable::kFirstParameter + static_cast<int>(parameters.size()); }
  // Builds the family from a MultiPolynomial in (s, g0, q): splits it by powers of s.
  static PolynomialFamily FromPolynomial(MultiPolynomial p, std::vector<UncertainParameter> parameters);
};

enum class FamilyStructure {
  kInterval,     // every parameter in one coefficient, linearly: Kharitonov is exact
  kAffine,       // coefficients affine in the parameters: Edge theorem is exact
  kMultilinear,  // affine in each parameter separately, with products
  kPolynomial,   // a parameter to a power > 1
};
const char* FamilyStructureName(FamilyStructure s);  // "interval", "affine", ...

// Cost O(terms).
FamilyStructure ClassifyStructure(const PolynomialFamily& family);

// A factor F(s), free of g0 and the parameters, that divides every member: the monic gcd over
// Q[s] of the s-polynomials multiplying each monomial in (g0, q). Returns the factor (1 when
// none) and the family divided by it. Cost: none beyond O(terms·deg·log terms) look-ups when
// the family's shape shows there is no factor (a group c·s^a beside one with a constant term,
// as in the usual characteristic polynomials); otherwise one gcd (against a fixed combination of
// the groups) and one division per monomial, another gcd only when a group is not divisible.
struct CommonFactorSplit {
  Polynomial factor;  // monic, in s
  PolynomialFamily rest;
};
CommonFactorSplit SplitCommonFactor(PolynomialFamily family);  // by value: without a factor it comes back as is

// Coefficient k of an affine family as c_k(g0) + Σ_j m_kj(g0)·q_j.
struct AffineCoefficient {
  Polynomial constant;  // c_k(g0)
  struct Term {
    int parameter;       // j
    Polynomial multiplier;  // m_kj(g0), non-zero
  };
  std::vector<Term> terms;  // ascending in `parameter`
};
// Requires structure kInterval or kAffine (asserted). Cost O(terms).
std::vector<AffineCoefficient> AffineForm(const PolynomialFamily& family);

// The range [lo, hi] of the leading coefficient over the parameter box when it depends neither
// on g0 nor on a product of parameters; nullopt otherwise. A range containing 0 means some
// member drops degree at every g0: not robustly stable anywhere. Cost O(terms).
std::optional<std::pair<Rational, Rational>> FixedLeadingRange(const PolynomialFamily& family);

// The member at one g0 and one parameter point, ascending in s (nominal degree kept: the
// leading entry may be zero). `parameters.size()` must equal family.parameters.size().
std::vector<Rational> MemberAt(const PolynomialFamily& family, const Rational& g0,
                               const std::vector<Rational>& parameters);

}  // namespace dob
