#include "solvers/numeric/worst_case.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polynomial/hurwitz.h"
#include "solvers/numeric/optimize.h"

namespace dob {
namespace {

// One coefficient in double: Σ c·g0^e1·Π q_j^e_j.
struct DoubleTerm {
  double c;
  std::vector<int> exponents;  // of the parameters (variable 2 + j)
};

struct DoubleFamily {
  std::vector<std::vector<DoubleTerm>> coefficients;  // ascending in s
  double centre_lead_sign = 1;

  std::vector<double> Member(const std::vector<double>& q) const {
    std::vector<double> a;
    a.reserve(coefficients.size());
    for (const auto& terms : coefficients) {
      double v = 0;
      for (const auto& t : terms) {
        double x = t.c;
        for (size_t j = 0; j < t.exponents.size(); ++j) {
          for (int e = 0; e < t.exponents[j]; ++e) x *= q[j];
        }
        v += x;
      }
      a.push_back(v);
    }
    return a;
  }
};

// The rounding of exact data to double for the search: the one exactness boundary here.
DoubleFamily ToDoubleFamily(const PolynomialFamily& family, const Rational& g0) {
  DoubleFamily out;
  const double g = ToDouble(g0);
  for (const MultiPolynomial& c : family.coefficients) {
    std::vector<DoubleTerm> terms;
    for (const auto& [e, value] : c.terms()) {
      DoubleTerm t{ToDouble(value) * std::pow(g, e[family_variable::kG0]), {}};
      for (size_t j = family_variable::kFirstParameter; j < e.size(); ++j) t.exponents.push_back(e[j]);
      terms.push_back(std::move(t));
    }
    out.coefficients.push_back(std::move(terms));
  }
  return out;
}

// α(q): the largest real part of the member's roots; +1 when its leading coefficient is zero or
// of the other sign than the centre's (a degree drop or flip: not robustly stable).
double Abscissa(const DoubleFamily& f, const std::vector<double>& q) {
  const std::vector<double> a = f.Member(q);
  if (a.back() == 0 || (a.back() > 0) != (f.centre_lead_sign > 0)) return 1;
  std::vector<Rational> exact;  // NumericRoots takes exact input; the doubles convert exactly
  exact.reserve(a.size());
  for (double x : a) exact.push_back(Rational(x));
  const std::vector<std::complex<double>> roots = NumericRoots(exact);
  if (roots.empty()) return a.size() == 1 ? -1 : 1;
  return roots.front().real();
}

// A short rational in [lo, hi] near x: continued-fraction convergents until within 1e-12 of x
// (relative), clamped to the box.
Rational NearbyRational(double x, const Rational& lo, const Rational& hi) {
  Rational best(x);
  double frac = x;
  Integer h0 = 1, h1 = 0, k0 = 0, k1 = 1;  // convergents h/k
  for (int i = 0; i < 40; ++i) {
    const double fl = std::floor(frac);
    const Integer a(fl);
    const Integer h2 = a * h0 + h1, k2 = a * k0 + k1;
    h1 = h0, h0 = h2, k1 = k0, k0 = k2;
    const Rational r = MakeRational(h0, k0);
    if (std::abs(ToDouble(r) - x) <= 1e-12 * std::max(1.0, std::abs(x))) {
      best = r;
      break;
    }
    if (frac - fl < 1e-300) break;
    frac = 1 / (frac - fl);
  }
  return std::clamp(best, lo, hi);
}

}  // namespace

StatusOr<WorstCaseResult> SearchDestabilisingMember(const PolynomialFamily& family, const Rational& g0,
                                                    const WorstCaseOptions& options) {
  // One deadline for every stage (vertices, exact checks, NLopt): a large family's member costs
  // milliseconds, so 2^10 vertices alone can take seconds.
  const Deadline& deadline = options.deadline;
  const auto expired = [&] { return deadline.expired(); };
  const auto overrun = [&](const char* stage) { return deadline.Check(stage); };  // expired: never OK
  const size_t m = family.parameters.size();
  WorstCaseResult out;
  DoubleFamily f = ToDoubleFamily(family, g0);
  std::vector<double> lo, hi, mid;
  for (const auto& p : family.parameters) {
    lo.push_back(ToDouble(p.lo));
    hi.push_back(ToDouble(p.hi));
    mid.push_back(ToDouble((p.lo + p.hi) / 2));
  }
  const std::vector<double> centre = f.Member(mid);
  f.centre_lead_sign = centre.empty() || centre.back() >= 0 ? 1 : -1;

  struct Candidate {
    double alpha;
    std::vector<double> q;
  };
  std::vector<Candidate> candidates;
  auto consider = [&](const std::vector<double>& q) {
    ++out.evaluations;
    const double alpha = Abscissa(f, q);
    if (out.best_point.empty() || alpha > out.best_abscissa) {
      out.best_abscissa = alpha;
      out.best_point = q;
    }
    if (alpha >= -1e-9) candidates.push_back({alpha, q});
    return alpha;
  };
  consider(mid);
  if (m <= 10) {
    for (unsigned long mask = 0; mask < (1UL << m); ++mask) {
      if (expired()) return overrun("the worst-case search's vertices");
      std::vector<double> q(m);
      for (size_t j = 0; j < m; ++j) q[j] = (mask >> j) & 1 ? hi[j] : lo[j];
      consider(q);
    }
  }
  out.solver = m <= 10 ? "centre+vertices" : "centre";
  // Exact re-check of the candidates so far, best first: a verified witness ends the search.
  // False with `timed_out` set when the deadline passes between two checks.
  bool timed_out = false;
  auto verify = [&]() -> bool {
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.alpha > b.alpha; });
    for (const Candidate& c : candidates) {
      if (out.exact_checks >= 20) break;
      if (expired()) {
        timed_out = true;
        return false;
      }
      ++out.exact_checks;
      std::vector<Rational> q;
      for (size_t j = 0; j < m; ++j) q.push_back(NearbyRational(c.q[j], family.parameters[j].lo, family.parameters[j].hi));
      const std::vector<Rational> member = MemberAt(family, g0, q);
      const std::string violated = ViolatedCondition(member);
      if (violated.empty()) continue;
      Witness w;
      for (size_t j = 0; j < m; ++j) w.parameters.emplace_back(family.parameters[j].name, q[j]);
      w.polynomial = member;
      w.violates = violated;
      w.roots = NumericRoots(member);
      w.marginal = !w.roots.empty() && w.roots.front().real() <= 0;
      out.witness = std::move(w);
      return true;
    }
    candidates.clear();
    return false;
  };
  // What ran, in words: above 10 parameters the vertices are skipped (2^m of them).
  const std::string stages = m == 0 ? "the centre" : m <= 10 ? "the centre and the vertices" : "the centre (the 2^" +
                                          std::to_string(m) + " vertices skipped above 10 parameters)";
  if (verify()) {
    out.message = "a destabilising member among " + stages + ", verified exactly";
    return out;
  }
  if (timed_out) return overrun("the worst-case search's exact checks");
  if (m > 0) {
    BoxProblem problem;
    problem.lo = lo;
    problem.hi = hi;
    problem.start = out.best_point;
    problem.objective = [&](const std::vector<double>& q) { return -consider(q); };
    OptimizerOptions o;
    o.seed = options.seed;
    o.max_evaluations = options.max_evaluations;
    if (expired()) return overrun("the worst-case search's vertices");
    o.deadline = deadline;
    StatusOr<OptimumResult> r = MinimizeNlopt(problem, o);
    if (!r.ok()) return r.status();
    out.solver += ", " + r->solver;
    if (verify()) {
      out.message = "a destabilising member found by NLopt, verified exactly";
      return out;
    }
    if (timed_out) return overrun("the worst-case search's exact checks");
    // NLopt stops at the deadline and reports a result; a cut-short search has not earned "none found".
    if (expired()) return overrun("the worst-case search's NLopt stage");
  }
  out.message = "no destabilising member found after " + std::to_string(out.evaluations) +
                " numeric evaluations (" + stages + (m > 0 ? ", then NLopt with seed " + std::to_string(options.seed) : "") +
                "); the largest real part of a root found is " + std::to_string(out.best_abscissa) +
                " — evidence, not a proof, of robust stability";
  return out;
}

}  // namespace dob
