// Sets of DOb bandwidths g0 > 0, as finite unions of open intervals with algebraic endpoints.
//
// The robustly stable set of a loop is open (docs/ARCHITECTURE.md §3), so it is held as disjoint open
// intervals in increasing order; `to` absent means +∞, a `from` of 0 means the interval reaches
// down to g0 → 0⁺. Each finite endpoint carries the conditions that vanish there (evidence).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solvers/exact/kharitonov.h"
#include "core/model.h"
#include "polynomial/algebraic_number.h"

namespace dob {

// A stability condition that becomes zero at a boundary point, and the member it concerns.
struct BoundaryCondition {
  enum class Kind {
    kConstantTerm,         // a_0 = 0: a root crosses at s = 0
    kLeadingCoefficient,   // a_n = 0: degree drop, a root escapes through infinity
    kHurwitzDeterminant,   // Δ_{n−1} = 0: a root pair crosses at s = ±jω, ω > 0
    // Source kGainBound, sup_ω |F(jω)| < 1 (solvers/exact/gain_bound_set.h): where the gain
    // reaches 1 —
    kGainAtZero,           // at ω = 0
    kGainAtInfinity,       // as ω → ∞
    kGainPeak,             // at a peak ω > 0 (`omega`, numeric)
    kGainEverywhere,       // at every ω (|F(jω)| ≡ 1 at this g0)
  };
  enum class Source {
    kKharitonov,  // one of the four Kharitonov polynomials (eq. 3.15)
    kVertex,      // a vertex of the parameter box
    kEdge,        // the inside of an edge of the box (Edge theorem)
    kGainBound,   // a bound sup_ω |F(jω)| < 1 on a loop's transfer function (`constraint` names it)
  };
  // The DOb loop whose family this is: set by Analyze (solvers/analyze.h), which analyses two
  // families and intersects their sets; absent for a family analysed on its own.
  std::optional<Loop> loop;
  Source source = Source::kKharitonov;
  KharitonovLabel polynomial = KharitonovLabel::kMinusMinus;  // source kKharitonov
  Kind kind = Kind::kHurwitzDeterminant;
  int order = 0;  // n−1 for a Hurwitz determinant, else the coefficient index (0 or n)
  // Source kVertex/kEdge: the parameters held at a bound (name, value); for an edge, the one
  // that runs over its interval and, when known, where on the edge the condition vanishes
  // (κ ∈ [0, 1] from the lower to the upper bound; numeric, for information).
  std::vector<std::pair<std::string, Rational>> fixed;
  std::string varying;
  std::optional<double> kappa;
  bool whole_edge = false;  // Δ_{n−1} vanishes along the whole edge at this g0
  // Vertex/edge Hurwitz-determinant conditions at g_lower: the frequency ω > 0 of the member's
  // root pair on the imaginary axis there (numeric, from the member's roots; for information).
  // kGainPeak: the frequency where the gain touches 1 (numeric, for information).
  std::optional<double> omega;
  // Source kGainBound: the bound, e.g. "‖W·T‖∞ < 1", shared by its set's conditions (a null
  // pointer costs the many Hurwitz conditions nothing when they are copied).
  std::shared_ptr<const std::string> constraint;
  std::string Describe() const;  // e.g. "outer loop, Kharitonov polynomial -+: Hurwitz determinant Δ3 = 0"
};

struct Boundary {
  AlgebraicNumber value;
  std::vector<BoundaryCondition> conditions;  // empty for g0 = 0 (the axis' end)
};

struct G0Interval {
  Boundary from;
  std::optional<Boundary> to;  // nullopt: +∞
};

struct StableSetInG0 {
  std::vector<G0Interval> intervals;  // disjoint, increasing, each non-empty and open

  bool empty() const { return intervals.empty(); }
  // g_lower: the left end of the unbounded interval — 0 when the set is all of (0, ∞),
  // nullptr when the set is bounded or empty. Points into `intervals` (valid until they change):
  // no copy of the number and its conditions.
  const Boundary* LowerBound() const;
  // Exact membership test for a rational g0 > 0.
  bool Contains(const Rational& g0) const;
};

// Exact intersection (exact comparisons of algebraic endpoints). Where both sets end at the
// same point the conditions of both are kept. Cost O(|a| + |b|) comparisons.
StableSetInG0 Intersect(const StableSetInG0& a, const StableSetInG0& b);

// The member of `family` a boundary condition names, at `g0` (ascending in s): the Kharitonov
// polynomial of the interval hull, the vertex, or the edge point at κ. nullopt when the
// condition does not name one member (an edge whose κ is unknown, a whole edge, a gain bound).
// Cost O(terms).
std::optional<std::vector<Rational>> BoundaryMember(const PolynomialFamily& family, const BoundaryCondition& condition,
                                                    const Rational& g0);

}  // namespace dob
