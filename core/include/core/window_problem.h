// The bandwidth window's constraints (docs/window.md): frequency-domain bounds on a loop of the
// DOb problem, each sup_ω |F(jω; g0)| < 1 for an F built from the nominal loop's S or T.
//
// Conventions: weights are exact transfer functions in s (polynomials ascending, as everywhere in
// core/). A Status names its field by domain path (core/domain_path.h): "unstructured.weight",
// "performance.weight.denominator", "sensitivity_peak.limit", "<constraint>.loops".
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "core/model.h"

namespace dob {

// W(s) = numerator/denominator, exact; proper, with a Hurwitz denominator, in lowest terms.
struct Weight {
  Polynomial numerator, denominator;
};

// Unmodelled dynamics G = Gn(1 + ΔW), Δ complex with ‖Δ‖∞ ≤ 1 (eq. 3.3/3.13): robust
// stability iff the nominal loop is internally stable and ‖W·T‖∞ < 1 (small gain).
struct UnmodelledDynamics {
  Weight weight;
};

// Nominal performance ‖W_P·S‖∞ < 1; with `robust`, robust performance ‖|W_P·S| + |W·T|‖∞ < 1 too,
// with the unstructured weight W of the same loop (the textbook condition; costly: docs/window.md).
struct NominalPerformance {
  Weight weight;
  bool robust = false;
};

// The control effort that sensor noise causes: ‖W_n·U‖∞ < 1, U the loop's noise-to-control
// transfer (core/loop_transfer.h).
struct SensorNoise {
  Weight weight;
};

// A peak limit ‖S‖∞ < M (e.g. M = 2, 6 dB).
struct SensitivityPeak {
  Rational limit;  // M > 0
};

using ConstraintKind = std::variant<UnmodelledDynamics, NominalPerformance, SensorNoise, SensitivityPeak>;

struct WindowConstraint {
  ConstraintKind kind;
  std::vector<Loop> loops;  // the loops it bounds: one or both, each once
};

// The constraint's field name on the wire and its domain path: "unstructured", "performance",
// "noise", "sensitivity_peak".
const char* ConstraintField(const ConstraintKind& kind);
// Its bound in words, e.g. "unmodelled dynamics, ‖W·T‖∞ < 1".
std::string ConstraintName(const ConstraintKind& kind);

// The largest degree of a weight's denominator (its numerator's is at most that, a proper weight):
// the gain bound's polynomial in ω² grows with it (docs/api.md "Limits").
inline constexpr int kMaxWeightDegree = 10;

// Checks what makes a constraint meaningless: a weight that is zero, improper (it has no finite
// bound), with a denominator that is not Hurwitz (an unstable weight bounds nothing), or with a
// common factor (cancel it); a limit M ≤ 0; no loop, or a loop named twice (InvalidArgument); a
// weight above kMaxWeightDegree (LimitExceeded). Cost: one gcd and one Hurwitz test per weight.
Status ValidateWindowConstraint(const WindowConstraint& constraint);

}  // namespace dob
