#include "solvers/exact/witness.h"

#include <Eigen/Eigenvalues>

#include <algorithm>

#include "solvers/exact/kharitonov.h"
#include "polynomial/hurwitz.h"
#include "polynomial/real_roots.h"

namespace dob {
namespace {

std::vector<Rational> CornerPoint(const PolynomialFamily& f, unsigned corner) {
  std::vector<Rational> q;
  for (std::size_t j = 0; j < f.parameters.size(); ++j) q.push_back((corner >> j) & 1u ? f.parameters[j].hi : f.parameters[j].lo);
  return q;
}

Witness MakeWitness(const PolynomialFamily& f, const std::vector<Rational>& point, const Rational& g0, bool marginal) {
  Witness w;
  for (std::size_t j = 0; j < f.parameters.size(); ++j) w.parameters.emplace_back(f.parameters[j].name, point[j]);
  w.polynomial = MemberAt(f, g0, point);
  w.violates = ViolatedCondition(w.polynomial);
  w.marginal = marginal;
  w.roots = NumericRoots(w.polynomial);
  return w;
}

}  // namespace

std::string ViolatedCondition(const std::vector<Rational>& a) {
  if (IsHurwitz(a)) return {};
  const int n = static_cast<int>(a.size()) - 1;
  if (a.back() == 0) return "the leading coefficient (of s^" + std::to_string(n) + ") is 0: degree drop";
  const int sign = sgn(a.back());
  for (int k = n - 1; k >= 0; --k) {
    if (sgn(a[static_cast<std::size_t>(k)]) != sign) {
      return "the coefficient of s^" + std::to_string(k) + " is " + ToString(a[static_cast<std::size_t>(k)]) +
             ", not of the leading coefficient's sign";
    }
  }
  for (int k = 1; k < n; ++k) {
    Rational d = HurwitzDeterminant(a, k) * (sign > 0 || k % 2 == 0 ? 1 : -1);
    if (d <= 0) return "Hurwitz determinant Δ" + std::to_string(k) + " = " + ToString(d) + " ≤ 0";
  }
  return "not Hurwitz";
}

std::vector<std::complex<double>> NumericRoots(const std::vector<Rational>& a) {
  const int n = static_cast<int>(a.size()) - 1;
  if (n < 1 || a.back() == 0) return {};
  // Companion matrix of the monic polynomial; doubles here are for display only.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  const double lead = ToDouble(a.back());
  for (int i = 0; i < n; ++i) companion(0, i) = -ToDouble(a[static_cast<std::size_t>(n - 1 - i)]) / lead;
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
  std::vector<std::complex<double>> roots;
  for (int i = 0; i < n; ++i) roots.push_back(solver.eigenvalues()(i));
  std::sort(roots.begin(), roots.end(), [](const auto& x, const auto& y) { return x.real() > y.real(); });
  return roots;
}

StatusOr<std::optional<Witness>> FindWitness(const PolynomialFamily& f, const Rational& g0, bool interval_structure,
                                             const Deadline& deadline) {
  constexpr const char* kStage = "the witness search";
  const int m = static_cast<int>(f.parameters.size());
  if (m > 20) return InvalidArgument("too many parameters for a witness search");
  if (interval_structure) {
    // The Kharitonov polynomials are members: realise each bound with the parameters' bounds.
    const std::vector<AffineCoefficient> form = AffineForm(f);
    for (KharitonovLabel label : kKharitonovLabels) {
      DOB_RETURN_IF_ERROR(deadline.Check(kStage));
      std::vector<Rational> point(static_cast<std::size_t>(m));
      for (std::size_t j = 0; j < point.size(); ++j) point[j] = f.parameters[j].lo;
      for (std::size_t k = 0; k < form.size(); ++k) {
        const bool upper = TakesUpperBound(label, static_cast<int>(k));
        for (const auto& t : form[k].terms) {
          const bool positive = t.multiplier.Evaluate(g0) >= 0;
          const UncertainParameter& q = f.parameters[static_cast<std::size_t>(t.parameter)];
          point[static_cast<std::size_t>(t.parameter)] = (upper == positive) ? q.hi : q.lo;
        }
      }
      if (!IsHurwitz(MemberAt(f, g0, point))) return std::optional<Witness>(MakeWitness(f, point, g0, false));
    }
  }
  for (unsigned corner = 0; corner < (1u << m); ++corner) {
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    std::vector<Rational> point = CornerPoint(f, corner);
    if (!IsHurwitz(MemberAt(f, g0, point))) return std::optional<Witness>(MakeWitness(f, point, g0, false));
  }
  // Every vertex is Hurwitz: look inside the edges for Δ_{n−1} = 0.
  const int n = f.degree();
  if (n < 2) return std::optional<Witness>();
  for (int j = 0; j < m; ++j) {
    for (unsigned corner = 0; corner < (1u << m); ++corner) {
      if ((corner >> j) & 1u) continue;
      DOB_RETURN_IF_ERROR(deadline.Check(kStage));
      std::vector<Rational> point = CornerPoint(f, corner);
      const UncertainParameter& q = f.parameters[static_cast<std::size_t>(j)];
      // Δ_{n−1} along the edge as a polynomial in κ: the coefficients are affine in κ.
      point[static_cast<std::size_t>(j)] = q.lo;
      const std::vector<Rational> at_lo = MemberAt(f, g0, point);
      point[static_cast<std::size_t>(j)] = q.hi;
      const std::vector<Rational> at_hi = MemberAt(f, g0, point);
      std::vector<Polynomial> along;
      for (std::size_t k = 0; k < at_lo.size(); ++k) along.push_back(Polynomial({at_lo[k], at_hi[k] - at_lo[k]}));
      DOB_ASSIGN_OR_RETURN(const Polynomial d, HurwitzDeterminant(along, n - 1, deadline));
      if (d.is_zero()) {
        point[static_cast<std::size_t>(j)] = (q.lo + q.hi) / 2;
        return std::optional<Witness>(MakeWitness(f, point, g0, true));
      }
      DOB_ASSIGN_OR_RETURN(const std::vector<AlgebraicNumber> all, IsolateRealRoots(d, deadline));
      const int end_sign = sgn(d.Evaluate(0));
      std::vector<const AlgebraicNumber*> roots;  // those in [0, 1], ascending
      for (const auto& r : all) {
        if (Compare(r, AlgebraicNumber(Rational(0))) >= 0 && Compare(r, AlgebraicNumber(Rational(1))) <= 0) roots.push_back(&r);
      }
      // A strictly unstable member: the simplest κ of a gap between consecutive roots (0 and 1
      // closing the ends) where Δ has the other sign than at the ends — deep inside its gap, so
      // that the instability shows in the member's numeric roots too, not only in an exact sign
      // next to a root (the roots' intervals are narrow).
      Rational from(0);
      for (std::size_t i = 0; i <= roots.size(); ++i) {
        const Rational to = i < roots.size() ? std::min(roots[i]->lower(), Rational(1)) : Rational(1);
        if (from < to) {
          const Rational kappa = SimplestBetween(from, to);
          if (sgn(d.Evaluate(kappa)) == -end_sign) {
            point[static_cast<std::size_t>(j)] = q.lo + kappa * (q.hi - q.lo);
            return std::optional<Witness>(MakeWitness(f, point, g0, false));
          }
        }
        if (i < roots.size()) from = std::max(roots[i]->upper(), Rational(0));
      }
      // Only tangential zeros: the member at such a root is marginal. Only a rational root gives
      // an exact member; an irrational one has no rational member that shows it.
      for (const AlgebraicNumber* r : roots) {
        if (!r->is_rational()) continue;
        point[static_cast<std::size_t>(j)] = q.lo + r->lower() * (q.hi - q.lo);
        return std::optional<Witness>(MakeWitness(f, point, g0, true));
      }
    }
  }
  return std::optional<Witness>();
}

}  // namespace dob
