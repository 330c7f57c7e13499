#include "solvers/exact/stable_set.h"

#include <algorithm>
#include <cstdio>

#include "polynomial/real_roots.h"

namespace dob {

std::string BoundaryCondition::Describe() const {
  std::string where = loop ? std::string(LoopName(*loop)) + " loop, " : std::string();
  const auto corner = [this] {
    std::string text;
    for (const auto& [name, value] : fixed) text += (text.empty() ? "" : ", ") + name + " = " + ToString(value);
    return text;
  };
  switch (source) {
    case Source::kKharitonov: where += std::string("Kharitonov polynomial ") + KharitonovLabelName(polynomial) + ": "; break;
    case Source::kVertex: where += "vertex (" + corner() + "): "; break;
    case Source::kGainBound: where += (constraint ? *constraint : std::string("a gain bound")) + ": "; break;
    case Source::kEdge:
      where += "edge with " + varying + " varying (" + corner() + ")";
      if (whole_edge) {
        where += ": Hurwitz determinant Δ" + std::to_string(order) + " = 0 along the whole edge";
        return where;
      }
      if (kappa) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, " at κ ≈ %.6g", *kappa);
        where += buffer;
      }
      where += ": ";
      break;
  }
  switch (kind) {
    case Kind::kConstantTerm: return where + "constant coefficient a0 = 0 (root at s = 0)";
    case Kind::kLeadingCoefficient:
      return where + "leading coefficient a" + std::to_string(order) + " = 0 (degree drop)";
    case Kind::kHurwitzDeterminant: {
      std::string text = where + "Hurwitz determinant Δ" + std::to_string(order) + " = 0 (roots on the imaginary axis";
      if (omega) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, " at ω ≈ ±%.6g rad/s", *omega);
        text += buffer;
      }
      return text + ")";
    }
    case Kind::kGainAtZero: return where + "the gain reaches 1 at ω = 0";
    case Kind::kGainAtInfinity: return where + "the gain reaches 1 as ω → ∞";
    case Kind::kGainPeak: {
      std::string text = where + "the gain's peak reaches 1";
      if (omega) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, " at ω ≈ %.6g rad/s", *omega);
        text += buffer;
      }
      return text;
    }
    case Kind::kGainEverywhere: return where + "the gain is 1 at every frequency";
  }
  return where;
}

const Boundary* StableSetInG0::LowerBound() const {
  if (intervals.empty() || intervals.back().to.has_value()) return nullptr;
  return &intervals.back().from;
}

bool StableSetInG0::Contains(const Rational& g0) const {
  const AlgebraicNumber x(g0);
  for (const auto& i : intervals) {
    if (Compare(i.from.value, x) < 0 && (!i.to || Compare(x, i.to->value) < 0)) return true;
  }
  return false;
}

namespace {

// The later of two lower ends / the earlier of two upper ends, merging evidence on ties.
Boundary Later(const Boundary& a, const Boundary& b) {
  int c = Compare(a.value, b.value);
  if (c > 0) return a;
  if (c < 0) return b;
  Boundary m = a;
  m.conditions.insert(m.conditions.end(), b.conditions.begin(), b.conditions.end());
  return m;
}

std::optional<Boundary> Earlier(const std::optional<Boundary>& a, const std::optional<Boundary>& b) {
  if (!a) return b;
  if (!b) return a;
  int c = Compare(a->value, b->value);
  if (c < 0) return a;
  if (c > 0) return b;
  Boundary m = *a;
  m.conditions.insert(m.conditions.end(), b->conditions.begin(), b->conditions.end());
  return m;
}

}  // namespace

StableSetInG0 Intersect(const StableSetInG0& a, const StableSetInG0& b) {
  StableSetInG0 out;
  std::size_t i = 0, j = 0;
  while (i < a.intervals.size() && j < b.intervals.size()) {
    const G0Interval& x = a.intervals[i];
    const G0Interval& y = b.intervals[j];
    Boundary from = Later(x.from, y.from);
    std::optional<Boundary> to = Earlier(x.to, y.to);
    if (!to || Compare(from.value, to->value) < 0) out.intervals.push_back({from, to});
    // Advance the interval that ends first (an unbounded one never ends).
    bool x_first = x.to && (!y.to || Compare(x.to->value, y.to->value) <= 0);
    if (x_first) {
      ++i;
    } else {
      ++j;
    }
  }
  return out;
}

std::optional<std::vector<Rational>> BoundaryMember(const PolynomialFamily& family, const BoundaryCondition& c,
                                                    const Rational& g0) {
  if (c.source == BoundaryCondition::Source::kGainBound) return std::nullopt;  // a bound on a gain, not a member
  if (c.source == BoundaryCondition::Source::kKharitonov) {
    const CoefficientBounds b = IntervalHullAt(AffineForm(family), family.parameters, g0);
    return KharitonovPolynomial(b.lo, b.hi, c.polynomial);
  }
  std::vector<Rational> point;
  for (const auto& p : family.parameters) {
    const auto held = std::find_if(c.fixed.begin(), c.fixed.end(), [&](const auto& e) { return e.first == p.name; });
    if (held != c.fixed.end()) {
      point.push_back(held->second);
    } else if (p.name == c.varying && c.kappa) {
      point.push_back(p.lo + Rational(*c.kappa) * (p.hi - p.lo));
    } else {
      return std::nullopt;
    }
  }
  return MemberAt(family, g0, point);
}

}  // namespace dob
