// Kharitonov polynomials (eq. 3.15) and interval bounds of family coefficients.
//
// Labels follow eq. 3.15, read on ASCENDING powers: "--" is q0⁻ + q1⁻s + q2⁺s² + q3⁺s³ + q4⁻s⁴…,
// "-+" is q0⁻ q1⁺ q2⁺ q3⁻, "+-" is q0⁺ q1⁻ q2⁻ q3⁺, "++" is q0⁺ q1⁺ q2⁻ q3⁻, each pattern
// repeating with period 4. All four are always used (the reduced sets for low degree need extra
// positivity checks that are easy to lose across g0 splits).
#pragma once

#include <array>
#include <cassert>
#include <vector>

#include "core/family.h"

namespace dob {

enum class KharitonovLabel { kMinusMinus, kMinusPlus, kPlusMinus, kPlusPlus };
inline constexpr std::array<KharitonovLabel, 4> kKharitonovLabels = {
    KharitonovLabel::kMinusMinus, KharitonovLabel::kMinusPlus, KharitonovLabel::kPlusMinus,
    KharitonovLabel::kPlusPlus};

const char* KharitonovLabelName(KharitonovLabel label);  // "--", "-+", "+-", "++"

// Whether coefficient k (ascending) of the Kharitonov polynomial `label` takes the upper bound.
bool TakesUpperBound(KharitonovLabel label, int k);

// Coefficient k (ascending) of the Kharitonov polynomial `label` from bounds lo[k] <= a_k <= hi[k]:
// one of the two, by reference (T: Rational, Integer, Polynomial, a vector of node values, ...).
template <class T>
const T& KharitonovCoefficient(const std::vector<T>& lo, const std::vector<T>& hi, KharitonovLabel label, std::size_t k) {
  return TakesUpperBound(label, static_cast<int>(k)) ? hi[k] : lo[k];
}

// The Kharitonov polynomial `label` from coefficient bounds lo[k] <= a_k <= hi[k] (ascending).
// T is Rational (a fixed g0) or Polynomial (bounds as polynomials in g0 on one piece).
template <class T>
std::vector<T> KharitonovPolynomial(const std::vector<T>& lo, const std::vector<T>& hi, KharitonovLabel label) {
  assert(lo.size() == hi.size());
  std::vector<T> out;
  out.reserve(lo.size());
  for (std::size_t k = 0; k < lo.size(); ++k) out.push_back(KharitonovCoefficient(lo, hi, label, k));
  return out;
}

// Coefficient bounds of the interval hull of an affine family, as polynomials in g0, valid on
// a range of g0 on which no multiplier m_kj changes sign; the signs are read at `sample_g0`,
// a point of that range where no multiplier vanishes. For an interval family the hull is the
// family itself (Kharitonov is exact); for an affine family it is a superset (conservative).
// lo_k = c_k + Σ_j (m_kj ≥ 0 ? m_kj·q_j⁻ : m_kj·q_j⁺), hi_k symmetric.
struct CoefficientBoundsInG0 {
  std::vector<Polynomial> lo, hi;  // ascending in s
};
CoefficientBoundsInG0 IntervalHullBounds(const std::vector<AffineCoefficient>& form,
                                         const std::vector<UncertainParameter>& parameters,
                                         const Rational& sample_g0);

// The same bounds evaluated exactly at one g0 (> 0).
struct CoefficientBounds {
  std::vector<Rational> lo, hi;
};
CoefficientBounds IntervalHullAt(const std::vector<AffineCoefficient>& form,
                                 const std::vector<UncertainParameter>& parameters, const Rational& g0);

}  // namespace dob
