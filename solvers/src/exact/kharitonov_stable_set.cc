#include "solvers/exact/kharitonov_stable_set.h"

#include <algorithm>
#include <optional>

#include "polynomial/hurwitz.h"
#include "polynomial/real_roots.h"
#include "detail/g0_sweep.h"

namespace dob {
namespace {


bool AllKharitonovHurwitz(const std::vector<AffineCoefficient>& form, const std::vector<UncertainParameter>& parameters,
                          const Rational& g0) {
  CoefficientBounds b = IntervalHullAt(form, parameters, g0);
  // Kharitonov's theorem needs an invariant degree: the leading coefficient's range must not
  // contain 0 (for degree 0 the four "polynomials" are non-zero constants and would pass).
  if (sgn(b.lo.back()) * sgn(b.hi.back()) <= 0) return false;
  for (KharitonovLabel label : kKharitonovLabels) {
    if (!IsHurwitz(KharitonovPolynomial(b.lo, b.hi, label))) return false;
  }
  return true;
}

// The interval hull of one piece of the g0 axis (where no multiplier changes sign) as integer
// polynomials in g0, all scaled by one positive integer: the gap test then evaluates them
// homogeneously at g0 = p/q (value·q^D, D the largest degree, the same positive scale for every
// coefficient, so the roots in s are unchanged) and runs the integer Routh test — no rational
// arithmetic at all.
class IntegerHull {
 public:
  explicit IntegerHull(const CoefficientBoundsInG0& bounds, const Deadline& deadline) : deadline_(deadline) {
    Integer lcm = 1;
    for (const auto* side : {&bounds.lo, &bounds.hi}) {
      for (const auto& c : *side) {
        degree_ = std::max(degree_, c.degree());
        for (const auto& x : c.coefficients()) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), x.get_den_mpz_t());
      }
    }
    const auto scale = [&](const std::vector<Polynomial>& side) {
      std::vector<std::vector<Integer>> out(side.size());
      for (std::size_t j = 0; j < side.size(); ++j) {
        const std::vector<Rational>& c = side[j].coefficients();
        std::vector<Integer>& ints = out[j];
        ints.resize(static_cast<std::size_t>(degree_) + 1);  // one length for all: D = degree_
        for (std::size_t i = 0; i < c.size(); ++i) ScaleToInteger(ints[i], c[i], lcm);
      }
      return out;
    };
    lo_ = scale(bounds.lo);
    hi_ = scale(bounds.hi);
  }

  // N!·Δ_k of Kharitonov polynomial `label` (integer coefficient polynomials in g0, the hull's
  // scale): every bound is evaluated at the interpolation nodes once, for all four labels.
  // DeadlineExceeded only.
  StatusOr<std::vector<Integer>> ScaledHurwitzDeterminant(KharitonovLabel label, int k) {
    if (values_k_ != k) {
      DOB_ASSIGN_OR_RETURN(lo_values_, ValuesAtNodes(lo_, k, degree_, deadline_));
      DOB_ASSIGN_OR_RETURN(hi_values_, ValuesAtNodes(hi_, k, degree_, deadline_));
      values_k_ = k;
    }
    std::vector<const std::vector<Integer>*> values;
    values.reserve(lo_.size());
    for (std::size_t j = 0; j < lo_.size(); ++j) {
      values.push_back(&KharitonovCoefficient(lo_values_, hi_values_, label, j));
    }
    return ScaledHurwitzDeterminantFromValues(values, k, degree_, deadline_);
  }

  // Not thread-safe (scratch below): one analysis, one thread.
  bool AllKharitonovHurwitz(const Rational& g0) {
    PowerProducts(g0);
    At(lo_, lo_at_);
    At(hi_, hi_at_);
    if (sgn(lo_at_.back()) * sgn(hi_at_.back()) <= 0) return false;  // see the rational version below
    pointers_.resize(lo_at_.size());  // the Kharitonov polynomial, by pointer
    for (KharitonovLabel label : kKharitonovLabels) {
      for (std::size_t j = 0; j < lo_at_.size(); ++j) {
        pointers_[j] = KharitonovCoefficient(lo_at_, hi_at_, label, j).get_mpz_t();
      }
      if (!IsHurwitz(pointers_.data(), static_cast<int>(lo_at_.size()) - 1)) return false;
    }
    return true;
  }

 private:
  // powers_[i] = p^i·q^(D−i) for g0 = p/q, i = 0..D: shared by every coefficient of both sides.
  void PowerProducts(const Rational& g0) {
    const Integer& p = g0.get_num();
    const Integer& q = g0.get_den();
    const auto d = static_cast<std::size_t>(degree_);
    powers_.resize(d + 1);
    powers_[d] = 1;
    for (std::size_t i = d; i-- > 0;) mpz_mul(powers_[i].get_mpz_t(), powers_[i + 1].get_mpz_t(), q.get_mpz_t());  // q^(D−i)
    p_power_ = 1;
    for (std::size_t i = 1; i <= d; ++i) {
      mpz_mul(p_power_.get_mpz_t(), p_power_.get_mpz_t(), p.get_mpz_t());
      mpz_mul(powers_[i].get_mpz_t(), powers_[i].get_mpz_t(), p_power_.get_mpz_t());
    }
  }

  // out[j] = Σ c_i·p^i·q^(D−i) for each coefficient j: its value at p/q times q^D.
  void At(const std::vector<std::vector<Integer>>& side, std::vector<Integer>& out) const {
    out.resize(side.size());
    for (std::size_t j = 0; j < side.size(); ++j) {
      const std::vector<Integer>& c = side[j];
      out[j] = 0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (c[i] != 0) mpz_addmul(out[j].get_mpz_t(), c[i].get_mpz_t(), powers_[i].get_mpz_t());  // in place
      }
    }
  }

  const Deadline& deadline_;
  int degree_ = 0;
  std::vector<std::vector<Integer>> lo_, hi_;
  // Scratch of the gap test, kept so that its numbers reuse their limbs from sample to sample.
  std::vector<Integer> powers_, lo_at_, hi_at_;
  Integer p_power_;
  std::vector<mpz_srcptr> pointers_;
  int values_k_ = 0;  // the k the node values below are for (0: none yet)
  std::vector<std::vector<Integer>> lo_values_, hi_values_;
};

}  // namespace

StatusOr<KharitonovStableSetResult> KharitonovStableSet(const PolynomialFamily& family, const Deadline& deadline) {
  const int n = family.degree();
  const std::vector<AffineCoefficient> form = AffineForm(family);

  // Pieces: split the g0 axis where a multiplier of a parameter changes sign.
  std::vector<Polynomial> multipliers;
  for (const auto& c : form) {
    for (const auto& t : c.terms) {
      if (t.multiplier.degree() >= 1) multipliers.push_back(t.multiplier);
    }
  }
  DOB_ASSIGN_OR_RETURN(PositiveRootSet splits, IsolatePositiveRoots(multipliers, nullptr, deadline));
  DOB_RETURN_IF_ERROR(deadline.Check("the split of the g0 axis"));

  // Conditions: the multipliers (their roots split the axis), then each piece's conditions.
  std::vector<SweepCondition> conditions;
  std::vector<int> piece_of;  // −1 for a multiplier
  std::optional<IntegerHull> single_piece;  // the usual case: the fast gap test
  for (const auto& m : multipliers) {
    conditions.push_back({m, BoundaryCondition{}});
    piece_of.push_back(-1);
  }
  for (std::size_t piece = 0; piece < splits.gap_samples.size(); ++piece) {
    DOB_RETURN_IF_ERROR(deadline.Check("the interval hull"));
    CoefficientBoundsInG0 bounds = IntervalHullBounds(form, family.parameters, splits.gap_samples[piece]);
    if (splits.gap_samples.size() == 1) single_piece.emplace(bounds, deadline);
    for (KharitonovLabel label : kKharitonovLabels) {
      // Coefficient j of this Kharitonov polynomial (a bound, not a copy of all of them).
      const auto coefficient = [&](int j) -> const Polynomial& {
        return KharitonovCoefficient(bounds.lo, bounds.hi, label, static_cast<std::size_t>(j));
      };
      const auto add = [&](BoundaryCondition::Kind kind, int order, Polynomial p) {
        // A condition that vanishes identically decides its whole piece; the samples see it.
        if (p.is_zero()) return;
        BoundaryCondition what;
        what.polynomial = label;
        what.kind = kind;
        what.order = order;
        conditions.push_back({std::move(p), std::move(what)});
        piece_of.push_back(static_cast<int>(piece));
      };
      add(BoundaryCondition::Kind::kConstantTerm, 0, coefficient(0));
      if (n >= 1) add(BoundaryCondition::Kind::kLeadingCoefficient, n, coefficient(n));
      if (n >= 2) {
        // One piece (the usual case): a positive multiple of Δ_{n−1} from the hull's integer
        // form — its roots are all the sweep needs — without rational arithmetic.
        Polynomial delta;
        if (single_piece) {
          DOB_ASSIGN_OR_RETURN(const std::vector<Integer> scaled, single_piece->ScaledHurwitzDeterminant(label, n - 1));
          delta = FromIntegerCoefficients(scaled);
        } else {
          DOB_ASSIGN_OR_RETURN(delta, HurwitzDeterminant(KharitonovPolynomial(bounds.lo, bounds.hi, label), n - 1, deadline));
        }
        add(BoundaryCondition::Kind::kHurwitzDeterminant, n - 1, std::move(delta));
      }
    }
    DOB_RETURN_IF_ERROR(deadline.Check("the Hurwitz determinants"));
  }

  // Only the conditions of the piece a critical point lies in hold there; at a split point the
  // bounds are continuous, and both neighbouring pieces' conditions describe it.
  const auto relevant = [&](const AlgebraicNumber& g, const std::vector<int>& vanishing) {
    int piece = 0;
    while (piece < static_cast<int>(splits.roots.size()) && Compare(splits.roots[static_cast<std::size_t>(piece)], g) < 0) {
      ++piece;
    }
    const bool is_split = std::any_of(vanishing.begin(), vanishing.end(), [&](int i) { return piece_of[static_cast<std::size_t>(i)] < 0; });
    std::vector<int> out;
    for (int i : vanishing) {
      const int p = piece_of[static_cast<std::size_t>(i)];
      if (p != piece && !(is_split && p == piece + 1)) continue;
      const BoundaryCondition& c = conditions[static_cast<std::size_t>(i)].what;
      if (std::none_of(out.begin(), out.end(), [&](int o) {
            const BoundaryCondition& h = conditions[static_cast<std::size_t>(o)].what;
            return h.polynomial == c.polynomial && h.kind == c.kind;
          })) {
        out.push_back(i);
      }
    }
    return out;
  };
  DOB_ASSIGN_OR_RETURN(
      SweepResult sweep,
      SweepG0(
          conditions,
          [&](const Rational& g) -> StatusOr<bool> {
            return single_piece ? single_piece->AllKharitonovHurwitz(g) : AllKharitonovHurwitz(form, family.parameters, g);
          },
          // A vanishing condition of the point's own piece makes it unstable (docs/ARCHITECTURE.md §3).
          [&](const AlgebraicNumber& g, const std::vector<int>& vanishing) -> StatusOr<PointVerdict> {
            return relevant(g, vanishing).empty() ? PointVerdict::kLikeNeighbours : PointVerdict::kOutside;
          },
          deadline, nullptr, relevant));
  KharitonovStableSetResult result;
  result.set = std::move(sweep.set);
  result.pieces = static_cast<int>(splits.gap_samples.size());
  result.critical_points = sweep.critical_points;
  return result;
}

}  // namespace dob
