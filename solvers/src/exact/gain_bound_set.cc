#include "solvers/exact/gain_bound_set.h"

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "polynomial/real_roots.h"
#include "detail/double_root.h"
#include "detail/g0_sweep.h"

namespace dob {

using Kind = BoundaryCondition::Kind;

namespace {

// An improper F: its gain grows without bound in ω, so no g0 meets the bound. An answer (the
// empty set, with why), not a failure: a PID's derivative term makes the outer noise-to-control
// transfer improper.
std::optional<GainBoundSetResult> Unbounded(const TransferInG0& f) {
  if (f.numerator.degree_in_y() <= f.denominator.degree_in_y()) return std::nullopt;
  GainBoundSetResult none;
  none.note = "the transfer function is improper (degree " + std::to_string(f.numerator.degree_in_y()) + " over " +
              std::to_string(f.denominator.degree_in_y()) + " in s): its gain grows without bound, for every g0";
  return none;
}

}  // namespace

BivariatePolynomial SquaredMagnitudeOnAxis(const BivariatePolynomial& p) {
  // p(jω) = E(−x) + jω·O(−x) with x = ω²: Re = Σ (−1)^i c_2i x^i, Im/ω = Σ (−1)^i c_2i+1 x^i.
  std::vector<Polynomial> even, odd;
  const std::vector<Polynomial>& c = p.coefficients();
  for (std::size_t k = 0; k < c.size(); ++k) {
    Polynomial term = (k / 2) % 2 == 0 ? c[k] : -c[k];
    (k % 2 == 0 ? even : odd).push_back(std::move(term));
  }
  const BivariatePolynomial e(std::move(even)), o(std::move(odd));
  const BivariatePolynomial x = BivariatePolynomial::InY(Polynomial::X());
  return e * e + x * o * o;
}

StatusOr<GainBoundSetResult> GainBelowOneSet(const TransferInG0& f, const BoundaryCondition& evidence,
                                             const Deadline& deadline) {
  if (f.denominator.is_zero()) return InvalidArgument("the transfer function's denominator is zero");
  if (std::optional<GainBoundSetResult> unbounded = Unbounded(f)) return *unbounded;
  const BivariatePolynomial d2 = SquaredMagnitudeOnAxis(f.denominator);
  return PositiveOnHalfLineSet(d2 - SquaredMagnitudeOnAxis(f.numerator), d2.degree_in_y(), evidence, deadline);
}

StatusOr<GainBoundSetResult> SumOfGainsBelowOneSet(const TransferInG0& a, const TransferInG0& b,
                                                   const BoundaryCondition& evidence, const Deadline& deadline) {
  for (const TransferInG0* f : {&a, &b}) {
    if (f->denominator.is_zero()) return InvalidArgument("a transfer function's denominator is zero");
    if (std::optional<GainBoundSetResult> unbounded = Unbounded(*f)) return *unbounded;
  }
  // Over the common denominator E = |Da|²|Db|²: |a|² = A/E and |b|² = B/E, so |a| + |b| < 1 iff
  // E − A − B > 0 and (E − A − B)² − 4AB > 0 (docs/window.md §2).
  const BivariatePolynomial da = SquaredMagnitudeOnAxis(a.denominator), db = SquaredMagnitudeOnAxis(b.denominator);
  const BivariatePolynomial e = da * db;
  const BivariatePolynomial big_a = SquaredMagnitudeOnAxis(a.numerator) * db;
  const BivariatePolynomial big_b = SquaredMagnitudeOnAxis(b.numerator) * da;
  const BivariatePolynomial first = e - big_a - big_b;
  const BivariatePolynomial four = BivariatePolynomial::InY(Polynomial::Constant(4));
  DOB_ASSIGN_OR_RETURN(GainBoundSetResult squares, PositiveOnHalfLineSet(first, e.degree_in_y(), evidence, deadline));
  if (squares.set.empty()) return squares;
  DOB_ASSIGN_OR_RETURN(GainBoundSetResult sum,
                       PositiveOnHalfLineSet(first * first - four * big_a * big_b, 2 * e.degree_in_y(), evidence, deadline));
  sum.set = Intersect(squares.set, sum.set);
  sum.exact = sum.exact && squares.exact;
  sum.critical_points += squares.critical_points;
  return sum;
}

StatusOr<GainBoundSetResult> PositiveOnHalfLineSet(const BivariatePolynomial& p, int m, const BoundaryCondition& evidence,
                                                   const Deadline& deadline) {
  GainBoundSetResult result;
  if (p.degree_in_y() > m) {
    return InvalidArgument("the polynomial's degree in x is above the formal degree " + std::to_string(m));
  }
  // The coefficient at the formal top power: the bound at ω → ∞ needs it > 0. Zero for every g0
  // (|F(j∞)| = 1 identically): no g0 meets the bound.
  if (p.degree_in_y() < m) return result;
  const Polynomial top = p.coefficients()[static_cast<std::size_t>(m)];
  DOB_RETURN_IF_ERROR(deadline.Check("a gain bound"));
  DOB_ASSIGN_OR_RETURN(ContentAndPrimitivePart split, ContentAndPrimitivePartInY(p, deadline));
  const BivariatePolynomial& primitive = split.primitive;

  enum Role { kContent, kAtZero, kTop, kMeeting, kLead };
  std::vector<SweepCondition> conditions;
  std::vector<Role> roles;
  const auto add = [&](Role role, Polynomial q, Kind kind) {
    BoundaryCondition what = evidence;
    what.source = BoundaryCondition::Source::kGainBound;
    what.kind = kind;
    conditions.push_back({std::move(q), std::move(what)});
    roles.push_back(role);
  };
  add(kContent, split.content, Kind::kGainEverywhere);
  add(kAtZero, p.AtY(0), Kind::kGainAtZero);
  add(kTop, top, Kind::kGainAtInfinity);
  // As for an edge of the Edge theorem: only a repeated factor (robust performance squares one
  // in) needs the square-free part.
  DOB_ASSIGN_OR_RETURN(const Meetings meetings, MeetingsInY(primitive, "the discriminant of a gain bound", deadline));
  if (meetings.has_discriminant) add(kMeeting, meetings.discriminant, Kind::kGainPeak);
  if (meetings.has_lead) add(kLead, meetings.lead, Kind::kGainAtInfinity);
  const Polynomial& s0 = meetings.s0;
  const Polynomial& s1 = meetings.s1;

  RootIsolationCache cache;
  const auto gap_inside = [&](const Rational& g) -> StatusOr<bool> {
    if (sgn(top.Evaluate(g)) <= 0) return false;
    const Polynomial in_x = p.AtX(g);
    if (sgn(in_x.coefficient(0)) <= 0) return false;
    DOB_ASSIGN_OR_RETURN(const PositiveRootSet roots, IsolatePositiveRoots(std::vector<Polynomial>{in_x}, &cache, deadline));
    return roots.roots.empty();
  };
  const auto point_verdict = [&](const AlgebraicNumber& g, const std::vector<int>& vanishing) -> StatusOr<PointVerdict> {
    bool meeting = false, lead_zero = false;
    for (int index : vanishing) {
      switch (roles[static_cast<std::size_t>(index)]) {
        case kContent:
        case kAtZero:
        case kTop: return PointVerdict::kOutside;
        case kMeeting: meeting = true; break;
        case kLead: lead_zero = true; break;
      }
    }
    // The gain touches 1 at ω = √x* when the double root x* ≥ 0; a meeting at x* < 0 is no end.
    return MeetingVerdict(meetings, meeting, lead_zero, g, /*up_to_one=*/false, result.exact, deadline);
  };
  // kLead is evidence only where nothing else vanishes.
  const auto ends_evidence = [&](const AlgebraicNumber&, const std::vector<int>& vanishing) {
    std::vector<int> out;
    for (int i : vanishing) {
      if (roles[static_cast<std::size_t>(i)] != kLead) out.push_back(i);
    }
    return out.empty() ? vanishing : out;
  };
  DOB_ASSIGN_OR_RETURN(SweepResult swept, SweepG0(conditions, gap_inside, point_verdict, deadline, &cache, ends_evidence));
  result.critical_points = swept.critical_points;
  result.set = std::move(swept.set);
  // The frequency where the peak touches 1, for the evidence (numeric, for information).
  for (auto& interval : result.set.intervals) {
    for (Boundary* end : {&interval.from, interval.to ? &*interval.to : nullptr}) {
      if (end == nullptr || s1.is_zero()) continue;
      for (BoundaryCondition& c : end->conditions) {
        if (c.kind != Kind::kGainPeak) continue;
        const Rational g(end->value.ToDouble());
        const double den = ToDouble(s1.Evaluate(g));
        const double x = den != 0 ? -ToDouble(s0.Evaluate(g)) / den : -1;
        if (x >= 0) c.omega = std::sqrt(x);
      }
    }
  }
  return result;
}

}  // namespace dob
