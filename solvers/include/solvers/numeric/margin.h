// Robustness margins (dissertation Theorems 3.5, 3.6) and the numeric g_lower built on them.
//
// The margin ρ of an interval or affine family at one g0 is the largest factor by which every
// parameter's interval can be scaled about its midpoint while every member stays Hurwitz of full
// degree: ρ > 1 ⇔ the family is robustly stable; ρ = 0 when the midpoint member is not Hurwitz;
// unbounded (nullopt) when no scaling destabilises. It is found by zero exclusion: at each ω the
// value set of the scaled family is the zonotope p_c(jω) + r·Σ_j h_j[−1, 1]·p_j(jω) (p_c the
// midpoint member, p_j the multiplier of parameter j, h_j its half-width), and 0 enters it first
// at r*(ω) = max over directions d of |d·p_c| / Σ_j h_j |d·p_j|, attained at a normal of one
// generator. For an interval family the zonotope is the Kharitonov rectangle and r*(ω) is the
// Tsypkin–Polyak max(|U|/S, |V|/T) of eq. 3.29–3.31. ρ is the least of r*(ω) over ω > 0, its
// value at ω = 0 and the degree-drop bound |a_n(centre)| / Σ_j h_j |∂a_n/∂q_j| (ω = ∞).
//
// Everything here is NUMERIC (double). The family's exact coefficient polynomials in g0 are
// rounded once, in PrepareMargin, through ToDouble — this module's one exactness boundary. The
// ω minimisation samples a geometric grid over a range set by the midpoint member's root bounds
// and refines the smallest samples by Brent's minimisation; a dip narrower than the grid
// spacing could be missed (results say `numeric`; the exact path is the authority).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/family.h"
#include "base/status.h"

namespace dob {

enum class MarginCause {
  kCrossing,         // a root pair reaches the imaginary axis at ω* > 0
  kZeroFrequency,    // a real root reaches s = 0 (ω = 0)
  kDegreeDrop,       // the leading coefficient reaches 0 (ω = ∞)
  kNominalUnstable,  // the midpoint member is not Hurwitz: ρ = 0
  kUnbounded,        // no scaling destabilises: ρ = nullopt
};
const char* MarginCauseName(MarginCause cause);  // "crossing", "zero_frequency", "degree_drop", ...

struct Margin {
  std::optional<double> value;  // ρ; nullopt = unbounded
  MarginCause cause = MarginCause::kUnbounded;
  double frequency = 0;  // ω* for kCrossing; 0 for kZeroFrequency; +∞ for kDegreeDrop
};

// The family at double precision, ready for many margin evaluations in g0.
struct PreparedMargin {
  int degree = 0;
  std::vector<std::vector<double>> centre;  // [k] = ascending-in-g0 coefficients of a_k(g0, mid)
  // [j][k] = ascending-in-g0 coefficients of h_j·∂a_k/∂q_j (half-width folded in)
  std::vector<std::vector<std::vector<double>>> generators;
  bool interval = false;  // each parameter in one coefficient: Tsypkin–Polyak form applies
};

// Requires an interval or affine family (Unsupported otherwise, e.g. multilinear: its value set
// is not a zonotope). Cost O(terms).
StatusOr<PreparedMargin> PrepareMargin(const PolynomialFamily& family);

struct MarginOptions {
  int grid_points = 120;      // ω samples (geometric) before refinement
  int refine_candidates = 3;  // local minima of the grid refined by golden section
};

// ρ at one g0 ≥ 0. Cost O(grid_points · degree · parameters).
Margin RobustnessMargin(const PreparedMargin& family, double g0, const MarginOptions& options = {});

// r*(ω) at one ω > 0 (the distance from 0 to the value set, in units of the scaling), and the
// Tsypkin–Polyak point Z(ω) = U/S + jV/T for interval families (plots, Fig. 3-8): nullopt for
// affine ones or where S or T vanishes.
double ZeroExclusionRadius(const PreparedMargin& family, double g0, double omega);
std::optional<std::pair<double, double>> TsypkinPolyakPoint(const PreparedMargin& family, double g0,
                                                           double omega);
// The midpoint member at g0, ascending in s.
std::vector<double> CentreMember(const PreparedMargin& family, double g0);
// Bounds lo ≤ |root| ≤ hi on the roots of a polynomial (ascending, a_n ≠ 0): Cauchy's bound
// above, the reciprocal polynomial's below (a_0 = 0: lo = `zero_fallback`·hi). Unwidened.
std::pair<double, double> RootMagnitudeBounds(const std::vector<double>& ascending, double zero_fallback = 1e-6);
// A frequency range [lo, hi] that holds every ω where r*(ω) can be least for the member at g0:
// from root bounds of the midpoint member, widened by 10^3 each way.
std::pair<double, double> MarginFrequencyRange(const PreparedMargin& family, double g0);

// --- numeric g_lower: root finding on the continuous margin ρ(g0) − 1 ---

struct NumericInterval {
  double from = 0;
  std::optional<double> to;  // nullopt: +∞ (within the scanned range)
};

struct NumericBoundOptions {
  double g0_min = 1e-6, g0_max = 1e7;  // scanned range (geometric grid)
  int scan_points = 40;
  double relative_tolerance = 1e-12;  // Brent's bracket on g0, relative
  MarginOptions margin;
};

struct NumericBound {
  std::optional<double> g_lower;  // left end of the unbounded part; nullopt: none in the range
  std::vector<NumericInterval> stable_set;  // where ρ(g0) > 1, within [g0_min, g0_max]
  Margin at_g_lower;        // the margin's cause at g_lower (ρ = 1 there)
  double tolerance = 0;     // half-width of g_lower's final bracket (absolute), ≥ 1e-12·g_lower
  int margin_evaluations = 0;
  // The largest scanned g0 below g_lower where ρ ≤ 1 (nullopt when g_lower is 0 or absent):
  // every g0 in (unstable_below, g_lower) is unstable, so [unstable_below, g0_max] is a box in
  // which "the least robustly stable g0" is g_lower (the optimisation cross-check's problem).
  std::optional<double> unstable_below;
};

// ρ(g0) − 1 is continuous, so every end of the stable set is a sign change: the scan brackets
// each one and Brent's method (in log g0) narrows it. Cost: (scan_points + ~40 per end) margin
// evaluations.
NumericBound NumericGLower(const PreparedMargin& family, const NumericBoundOptions& options = {});

}  // namespace dob
