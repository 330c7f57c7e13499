#include "solvers/exact/edge_stable_set.h"

#include <algorithm>

#include "polynomial/bivariate.h"
#include "polynomial/hurwitz.h"
#include "polynomial/real_roots.h"
#include "detail/double_root.h"
#include "detail/g0_sweep.h"

namespace dob {
namespace {

using Kind = BoundaryCondition::Kind;
using Source = BoundaryCondition::Source;

// Coefficients in g0 (ascending in s) of the member with every parameter at a bound:
// bit j of `corner` set = parameter j at its upper bound.
std::vector<Polynomial> VertexCoefficients(const std::vector<AffineCoefficient>& form,
                                           const std::vector<UncertainParameter>& parameters, unsigned corner) {
  std::vector<Polynomial> out;
  out.reserve(form.size());
  for (const auto& c : form) {
    Polynomial v = c.constant;
    for (const auto& t : c.terms) {
      const UncertainParameter& q = parameters[static_cast<std::size_t>(t.parameter)];
      v += t.multiplier * ((corner >> t.parameter) & 1u ? q.hi : q.lo);
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<Rational> AtG0(const std::vector<Polynomial>& coefficients, const Rational& g0) {
  std::vector<Rational> out;
  out.reserve(coefficients.size());
  for (const auto& c : coefficients) out.push_back(c.Evaluate(g0));
  return out;
}

BoundaryCondition Evidence(Source source, Kind kind, int order,
                           const std::vector<UncertainParameter>& parameters, unsigned corner, int varying) {
  BoundaryCondition b;
  b.source = source;
  b.kind = kind;
  b.order = order;
  for (std::size_t j = 0; j < parameters.size(); ++j) {
    if (static_cast<int>(j) == varying) continue;
    b.fixed.emplace_back(parameters[j].name, (corner >> j) & 1u ? parameters[j].hi : parameters[j].lo);
  }
  if (varying >= 0) b.varying = parameters[static_cast<std::size_t>(varying)].name;
  return b;
}

StatusOr<SweepResult> VertexSet(const std::vector<Polynomial>& v, const Polynomial& delta,
                                const std::vector<UncertainParameter>& parameters, unsigned corner,
                                RootIsolationCache& cache, const Deadline& deadline) {
  const int n = static_cast<int>(v.size()) - 1;
  std::vector<SweepCondition> conditions;
  const auto add = [&](Kind kind, int order, Polynomial p) {
    conditions.push_back({std::move(p), Evidence(Source::kVertex, kind, order, parameters, corner, -1)});
  };
  add(Kind::kConstantTerm, 0, v.front());
  if (n >= 1) add(Kind::kLeadingCoefficient, n, v.back());
  if (n >= 2) add(Kind::kHurwitzDeterminant, n - 1, delta);
  return SweepG0(
      conditions, [&](const Rational& g) -> StatusOr<bool> { return IsHurwitz(AtG0(v, g)); },
      // A root of a_0, a_n or Δ_{n−1} of one polynomial is never Hurwitz.
      [](const AlgebraicNumber&, const std::vector<int>&) -> StatusOr<PointVerdict> { return PointVerdict::kOutside; },
      deadline, &cache);
}

// Bernstein coefficients on [0, 1] of Σ a_k κ^k: b_i = Σ_{k≤i} C(i,k)/C(d,k)·a_k. T is Rational
// (a polynomial in κ at a fixed g0) or Polynomial (coefficients that are polynomials in g0, of
// degree in the hundreds: O(d²) polynomial operations, so `deadline` is looked at per
// coefficient). DeadlineExceeded only.
template <class T>
StatusOr<std::vector<T>> BernsteinCoefficients(const std::vector<T>& a, const Deadline& deadline) {
  const int degree = static_cast<int>(a.size()) - 1;
  std::vector<T> out;
  for (int i = 0; i <= degree; ++i) {
    DOB_RETURN_IF_ERROR(deadline.Check("the Bernstein form of an edge's Hurwitz determinant"));
    T b{};
    Integer c_ik = 1, c_dk = 1;  // C(i, k), C(degree, k)
    for (int k = 0; k <= i; ++k) {
      if (k > 0) {
        c_ik = c_ik * (i - k + 1) / k;
        c_dk = c_dk * (degree - k + 1) / k;
      }
      b += a[static_cast<std::size_t>(k)] * MakeRational(c_ik, c_dk);
    }
    out.push_back(std::move(b));
  }
  return out;
}

// True when d(g, κ) has one strict sign for every g > 0 and κ ∈ [0, 1], certified by its
// Bernstein coefficients in κ on [0, 1]: each is a polynomial in g; if all of them have
// coefficients of one sign (and none is zero), d is a positive combination of non-negative
// Bernstein basis functions summing to 1. A cheap, exact, sufficient test.
StatusOr<bool> BernsteinCertifiesNoRoot(const BivariatePolynomial& d, const Deadline& deadline) {
  int sign = 0;
  DOB_ASSIGN_OR_RETURN(const std::vector<Polynomial> bernstein, BernsteinCoefficients(d.coefficients(), deadline));
  for (const Polynomial& b : bernstein) {
    if (b.is_zero()) return false;
    for (const auto& c : b.coefficients()) {
      if (c == 0) continue;
      if (sign == 0) sign = sgn(c);
      if (sgn(c) != sign) return false;
    }
  }
  return sign != 0;
}

// {g0 > 0 : Δ_{n−1} of the edge has no zero for κ ∈ [0, 1]} (vertices aside).
StatusOr<SweepResult> EdgeInteriorSet(const std::vector<Polynomial>& a, const std::vector<Polynomial>& b,
                                      const Polynomial& delta_a, const Polynomial& delta_b,
                                      const std::vector<UncertainParameter>& parameters, unsigned corner, int varying,
                                      bool& exact, RootIsolationCache& cache, const Deadline& deadline) {
  const int n = static_cast<int>(a.size()) - 1;
  if (n < 2) {
    // Degree ≤ 1: Hurwitz iff the coefficients share a strict sign, which the vertices settle
    // except for a sign change of the leading coefficient along the edge.
    std::vector<SweepCondition> ends;
    BoundaryCondition what = Evidence(Source::kEdge, Kind::kLeadingCoefficient, n, parameters, corner, varying);
    ends.push_back({a.back(), what});
    ends.push_back({b.back(), what});
    return SweepG0(
        ends, [&](const Rational& g) -> StatusOr<bool> { return sgn(a.back().Evaluate(g)) * sgn(b.back().Evaluate(g)) > 0; },
        [](const AlgebraicNumber&, const std::vector<int>&) -> StatusOr<PointVerdict> { return PointVerdict::kOutside; },
        deadline, &cache);
  }
  // D(g0, κ): Δ_{n−1} is a polynomial of degree n−1 in the coefficients, which are affine in κ.
  std::vector<Polynomial> samples = {delta_a, delta_b};  // κ = 0, 1: the vertices' own Δ_{n−1}
  for (int i = 2; i < n; ++i) {
    std::vector<Polynomial> c;
    for (int k = 0; k <= n; ++k) {
      c.push_back(a[static_cast<std::size_t>(k)] + (b[static_cast<std::size_t>(k)] - a[static_cast<std::size_t>(k)]) * Rational(i));
    }
    DOB_ASSIGN_OR_RETURN(Polynomial sample, HurwitzDeterminant(c, n - 1, deadline));
    samples.push_back(std::move(sample));
  }
  DOB_ASSIGN_OR_RETURN(const BivariatePolynomial d, BivariatePolynomial::InterpolateInY(samples, deadline));
  const BoundaryCondition base = Evidence(Source::kEdge, Kind::kHurwitzDeterminant, n - 1, parameters, corner, varying);
  if (d.is_zero()) return SweepResult{};  // Δ_{n−1} ≡ 0 on the edge: never stable
  // Two Hurwitz vertices may have leading coefficients of opposite sign (one all negative): the
  // leading coefficient, affine in κ, then vanishes inside the edge — a degree drop. The edge
  // needs lead_a·lead_b > 0; the roots of lead_a, lead_b are vertex conditions already.
  const Polynomial lead_a = a.back(), lead_b = b.back();
  const auto same_lead_sign = [&](const Rational& g) { return sgn(lead_a.Evaluate(g)) * sgn(lead_b.Evaluate(g)) > 0; };
  DOB_ASSIGN_OR_RETURN(ContentAndPrimitivePart split, ContentAndPrimitivePartInY(d, deadline));
  const Polynomial& content = split.content;
  const BivariatePolynomial& primitive = split.primitive;

  std::vector<SweepCondition> conditions;
  enum Role { kContent, kEnd0, kEnd1, kDiscriminant, kLead };
  std::vector<Role> roles;
  const auto add = [&](Role role, Polynomial p, std::optional<double> kappa, bool whole) {
    BoundaryCondition what = base;
    what.kappa = kappa;
    what.whole_edge = whole;
    conditions.push_back({std::move(p), std::move(what)});
    roles.push_back(role);
  };
  // Δ_{n−1} or the leading coefficient vanishing at an end of the edge is a vertex's condition:
  // the vertex's own set carries that evidence.
  const auto interior_evidence = [&](const AlgebraicNumber&, const std::vector<int>& vanishing) {
    std::vector<int> out;
    for (int i : vanishing) {
      const Role role = roles[static_cast<std::size_t>(i)];
      if (role != kEnd0 && role != kEnd1) out.push_back(i);
    }
    return out;
  };
  DOB_ASSIGN_OR_RETURN(const bool certified, BernsteinCertifiesNoRoot(primitive, deadline));
  if (certified) {
    // Only the content and the ends' leading coefficients matter.
    add(kContent, content, std::nullopt, true);
    add(kEnd0, lead_a, 0.0, false);
    add(kEnd1, lead_b, 1.0, false);
    return SweepG0(
        conditions, [&](const Rational& g) -> StatusOr<bool> { return same_lead_sign(g); },
        [](const AlgebraicNumber&, const std::vector<int>&) -> StatusOr<PointVerdict> { return PointVerdict::kOutside; },
        deadline, &cache, interior_evidence);
  }
  add(kContent, content, std::nullopt, true);
  add(kEnd0, lead_a, 0.0, false);
  add(kEnd1, lead_b, 1.0, false);
  add(kEnd0, primitive.AtY(0), 0.0, false);
  add(kEnd1, primitive.AtY(1), 1.0, false);
  DOB_ASSIGN_OR_RETURN(const Meetings meetings,
                       MeetingsInY(primitive, "the discriminant of an edge's Hurwitz determinant", deadline));
  if (meetings.has_discriminant) add(kDiscriminant, meetings.discriminant, std::nullopt, false);
  if (meetings.has_lead) add(kLead, meetings.lead, std::nullopt, false);
  const Polynomial& s0 = meetings.s0;
  const Polynomial& s1 = meetings.s1;

  const auto gap_inside = [&](const Rational& g) -> StatusOr<bool> {
    if (!same_lead_sign(g)) return false;
    Polynomial in_kappa = primitive.AtX(g);
    if (in_kappa.degree() < 1) return !in_kappa.is_zero();
    // Bernstein coefficients on [0, 1] of one strict sign: no root there (cheap, exact);
    // otherwise count the roots exactly.
    int sign = 0;
    bool one_sign = true;
    DOB_ASSIGN_OR_RETURN(const std::vector<Rational> bernstein, BernsteinCoefficients(in_kappa.coefficients(), deadline));
    for (const Rational& b : bernstein) {
      one_sign = one_sign && b != 0 && (sign == 0 || sgn(b) == sign);
      sign = sgn(b);
    }
    if (one_sign) return true;
    return CountRealRootsIn(in_kappa, 0, 1) == 0;
  };
  const auto point_verdict = [&](const AlgebraicNumber& g, const std::vector<int>& vanishing) -> StatusOr<PointVerdict> {
    bool meeting = false, lead_zero = false;
    for (int index : vanishing) {
      switch (roles[static_cast<std::size_t>(index)]) {
        case kContent:
        case kEnd0:
        case kEnd1: return PointVerdict::kOutside;
        case kDiscriminant: meeting = true; break;
        case kLead: lead_zero = true; break;
      }
    }
    return MeetingVerdict(meetings, meeting, lead_zero, g, /*up_to_one=*/true, exact, deadline);
  };
  DOB_ASSIGN_OR_RETURN(SweepResult r,
                       SweepG0(conditions, gap_inside, point_verdict, deadline, &cache, interior_evidence));
  for (auto& iv : r.set.intervals) {
    for (Boundary* boundary : {&iv.from, iv.to ? &*iv.to : nullptr}) {
      if (boundary == nullptr) continue;
      // Locate meeting roots on the edge for the evidence (numeric, for information).
      for (auto& c : boundary->conditions) {
        if (c.source != Source::kEdge || c.kappa || c.whole_edge || s1.is_zero()) continue;
        const double g = boundary->value.ToDouble();
        const double den = ToDouble(s1.Evaluate(Rational(g)));
        if (den != 0) c.kappa = -ToDouble(s0.Evaluate(Rational(g))) / den;
      }
    }
  }
  return r;
}

}  // namespace

StatusOr<EdgeStableSetResult> EdgeStableSet(const PolynomialFamily& family, const Deadline& deadline) {
  const std::vector<AffineCoefficient> form = AffineForm(family);
  const std::vector<UncertainParameter>& parameters = family.parameters;
  const int m = static_cast<int>(parameters.size());
  const unsigned corners = 1u << m;
  EdgeStableSetResult result;
  result.vertices = static_cast<int>(corners);
  result.edges = m * static_cast<int>(corners / 2);

  RootIsolationCache cache;
  std::vector<std::vector<Polynomial>> vertex(corners);
  std::vector<Polynomial> delta(corners);  // Δ_{n−1} of each vertex, in g0
  const int n = family.degree();
  StableSetInG0 set{{{Boundary{AlgebraicNumber(Rational(0)), {}}, std::nullopt}}};
  bool first = true;
  const auto meet = [&](const StableSetInG0& s) {
    set = first ? s : Intersect(set, s);
    first = false;
  };
  for (unsigned corner = 0; corner < corners; ++corner) {
    vertex[corner] = VertexCoefficients(form, parameters, corner);
    if (n >= 2) {
      DOB_ASSIGN_OR_RETURN(delta[corner], HurwitzDeterminant(vertex[corner], n - 1, deadline));
    }
    DOB_ASSIGN_OR_RETURN(SweepResult v, VertexSet(vertex[corner], delta[corner], parameters, corner, cache, deadline));
    result.critical_points += v.critical_points;
    meet(v.set);
    DOB_RETURN_IF_ERROR(deadline.Check("the vertex analysis"));
  }
  for (int j = 0; j < m && !set.empty(); ++j) {
    for (unsigned corner = 0; corner < corners && !set.empty(); ++corner) {
      if ((corner >> j) & 1u) continue;  // each edge once: from its lower end along parameter j
      const unsigned other = corner | (1u << j);
      DOB_ASSIGN_OR_RETURN(SweepResult e, EdgeInteriorSet(vertex[corner], vertex[other], delta[corner], delta[other],
                                                          parameters, corner, j, result.exact, cache, deadline));
      result.critical_points += e.critical_points;
      meet(e.set);
      DOB_RETURN_IF_ERROR(deadline.Check("the edge analysis"));
    }
  }
  result.set = std::move(set);
  return result;
}

}  // namespace dob
