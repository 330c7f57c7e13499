#include "solvers/numeric/mikhailov.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/Polynomials>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <complex>
#include <cstdio>

namespace dob {
namespace {

using Coefficients = std::vector<double>;

constexpr double kCandidateImagTol = 1e-2;  // |Im z| ≤ this·|z|: a real-root guess

long double Horner(const Coefficients& a, long double x) {
  long double v = 0;
  for (auto it = a.rbegin(); it != a.rend(); ++it) v = v * x + *it;
  return v;
}

// Σ|a_k|·x^k for x ≥ 0: the scale of p's value under relative coefficient perturbations.
long double AbsHorner(const Coefficients& a, long double x) {
  long double v = 0;
  for (auto it = a.rbegin(); it != a.rend(); ++it) v = v * x + std::fabs(static_cast<long double>(*it));
  return v;
}

Coefficients Derivative(const Coefficients& a) {
  Coefficients d;
  for (std::size_t k = 1; k < a.size(); ++k) d.push_back(static_cast<double>(k) * a[k]);
  return d;
}

int Sign(long double v) { return (v > 0) - (v < 0); }

bool AllFinite(const Coefficients& a) {
  return std::all_of(a.begin(), a.end(), [](double c) { return std::isfinite(c); });
}

void DropTrailingZeros(Coefficients& a) {
  while (!a.empty() && a.back() == 0) a.pop_back();
}

// p vanishes at x up to a relative perturbation of its coefficients of at most eta.
bool NumericallyZero(const Coefficients& a, double x, double eta) {
  return std::fabs(Horner(a, x)) <= eta * AbsHorner(a, x);
}

double Eta(std::size_t degree) { return 4.0 * static_cast<double>(degree + 1) * DBL_EPSILON; }

// Fujiwara's bound: every root z of a (degree ≥ 1) has |z| ≤ the returned value.
long double FujiwaraBound(const Coefficients& a) {
  const std::size_t n = a.size() - 1;
  const long double lead = std::fabs(static_cast<long double>(a[n]));
  long double m = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    long double r = std::fabs(static_cast<long double>(a[n - k])) / lead;
    if (k == n) r /= 2;
    m = std::max(m, std::pow(r, 1.0L / static_cast<long double>(k)));
  }
  return 2 * m;
}

// p(lo) has sign sign_lo, p(hi) the opposite: shrink until no double lies strictly between.
// Geometric midpoints while the bracket spans more than a factor 4 (fast over decades).
double Bisect(const Coefficients& a, double lo, double hi, int sign_lo) {
  for (int i = 0; i < 4000; ++i) {
    const double mid = hi > 4 * lo ? std::sqrt(lo) * std::sqrt(hi) : lo + (hi - lo) / 2;
    if (!(mid > lo && mid < hi)) break;
    const long double value = Horner(a, mid);
    if (!std::isfinite(value)) break;
    const int s = Sign(value);
    if (s == 0) return mid;
    (s == sign_lo ? lo : hi) = mid;
  }
  return std::fabs(Horner(a, lo)) <= std::fabs(Horner(a, hi)) ? lo : hi;
}

// Newton's method on p' from the guess c, kept inside (left, right): the critical point where a
// touching root would sit. Returns the iterate with the smallest |p|.
double CriticalPointNear(const Coefficients& a, const Coefficients& d, const Coefficients& dd, double c,
                         double left, double right) {
  double x = c, best = c;
  long double best_value = std::fabs(Horner(a, c));
  for (int i = 0; i < 60 && !dd.empty(); ++i) {
    const long double d2 = Horner(dd, x);
    if (d2 == 0) break;
    const double next = static_cast<double>(x - Horner(d, x) / d2);
    if (!(next > left && next < right) || next == x) break;
    x = next;
    const long double value = std::fabs(Horner(a, x));
    if (value < best_value) best_value = value, best = x;
  }
  return best;
}

std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string Zeros(int count) { return std::to_string(count) + (count == 1 ? " positive zero" : " positive zeros"); }

}  // namespace

std::vector<PositiveRealRoot> PositiveRealRoots(const std::vector<double>& ascending) {
  if (!AllFinite(ascending)) return {};
  Coefficients a = ascending;
  DropTrailingZeros(a);
  // Roots at 0 are not positive; dividing them out keeps the lower bound meaningful.
  const auto first_nonzero = std::find_if(a.begin(), a.end(), [](double c) { return c != 0; });
  a.erase(a.begin(), first_nonzero);
  if (a.size() < 2) return {};
  const std::size_t n = a.size() - 1;
  if (a.back() < 0)
    for (double& c : a) c = -c;
  const double eta = Eta(n);

  // No root outside [L, B]: sample from L/2 to 2B, where p has the signs of a0 and a_n.
  Coefficients reversed(a.rbegin(), a.rend());
  const double lo = std::max(static_cast<double>(1 / FujiwaraBound(reversed) / 2), DBL_MIN);
  const double hi = std::min(static_cast<double>(2 * FujiwaraBound(a)), DBL_MAX);

  std::vector<double> candidates;
  {
    Eigen::VectorXd c(static_cast<Eigen::Index>(n + 1));
    for (std::size_t k = 0; k <= n; ++k) c(static_cast<Eigen::Index>(k)) = a[k];
    Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(c);
    for (Eigen::Index i = 0; i < solver.roots().size(); ++i) {
      const std::complex<double> z = solver.roots()(i);
      if (std::isfinite(z.real()) && std::isfinite(z.imag()) && z.real() > 0 &&
          std::fabs(z.imag()) <= kCandidateImagTol * std::abs(z))
        candidates.push_back(std::clamp(z.real(), lo, hi));
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

  std::vector<double> samples;
  const double log_lo = std::log(lo), log_span = std::log(hi) - log_lo;
  const double decades = log_span / std::log(10.0);
  const int grid = static_cast<int>(std::min(4096.0, 64.0 + 8.0 * static_cast<double>(n) + 32.0 * decades));
  for (int i = 0; i <= grid; ++i)
    samples.push_back(i == grid ? hi : std::exp(log_lo + log_span * i / grid));
  for (std::size_t i = 0; i + 1 < candidates.size(); ++i)
    samples.push_back(candidates[i] + (candidates[i + 1] - candidates[i]) / 2);
  std::sort(samples.begin(), samples.end());
  samples.erase(std::unique(samples.begin(), samples.end()), samples.end());

  // Sign changes between consecutive samples; a sample that is an exact zero is a root whose
  // kind the next non-zero sample decides.
  std::vector<PositiveRealRoot> roots;
  int last_sign = 0, sign_before_zeros = 0;
  double last_x = 0;
  std::vector<std::size_t> exact_zeros;
  for (double x : samples) {
    const long double value = Horner(a, x);
    if (!std::isfinite(value)) continue;  // overflow at extreme bounds: no information
    const int s = Sign(value);
    if (s == 0) {
      if (exact_zeros.empty()) sign_before_zeros = last_sign;
      exact_zeros.push_back(roots.size());
      roots.push_back({x, false});
      continue;
    }
    if (!exact_zeros.empty()) {
      for (std::size_t i : exact_zeros) roots[i].sign_change = sign_before_zeros != 0 && sign_before_zeros != s;
      exact_zeros.clear();
    } else if (last_sign != 0 && s != last_sign) {
      roots.push_back({Bisect(a, last_x, x, last_sign), true});
    }
    last_sign = s;
    last_x = x;
  }

  // A candidate with no root in its bracket may be a touching root (no sign change to see).
  const Coefficients d = Derivative(a), dd = Derivative(d);
  std::vector<PositiveRealRoot> touching;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const double c = candidates[i];
    const double left = i > 0 ? candidates[i - 1] + (c - candidates[i - 1]) / 2 : c / 2;
    const double right = i + 1 < candidates.size() ? c + (candidates[i + 1] - c) / 2 : 2 * c;
    const bool explained = std::any_of(roots.begin(), roots.end(),
                                       [&](const PositiveRealRoot& r) { return r.x >= left && r.x <= right; });
    if (explained) continue;
    const double x = CriticalPointNear(a, d, dd, c, left, right);
    if (NumericallyZero(a, x, eta)) touching.push_back({x, false});
  }
  roots.insert(roots.end(), touching.begin(), touching.end());
  std::sort(roots.begin(), roots.end(), [](const auto& p, const auto& q) { return p.x < q.x; });

  // Neighbours that are one root: the sign between them is evaluation noise, or they are as close
  // as rounding the coefficients splits a multiple root (relative ≈ η^(1/m)) with p within η·Σ
  // between them. Their sign changes combine. Well-separated roots that the coefficients' rounding
  // could merge (Wilkinson) stay apart: the given coefficients have them.
  const double noise = 4.0 * static_cast<double>(n + 1) * static_cast<double>(LDBL_EPSILON);
  const double cluster = std::cbrt(eta);
  auto same_root = [&](double x1, double x2) {
    const double mid = x1 + (x2 - x1) / 2;
    return NumericallyZero(a, mid, noise) || (x2 - x1 <= cluster * x2 && NumericallyZero(a, mid, eta));
  };
  std::vector<PositiveRealRoot> merged;
  for (std::size_t i = 0; i < roots.size();) {
    std::size_t j = i;
    bool change = roots[i].sign_change;
    while (j + 1 < roots.size() && same_root(roots[j].x, roots[j + 1].x)) {
      ++j;
      change = change != roots[j].sign_change;
    }
    const double x = i == j ? roots[i].x : roots[i].x + (roots[j].x - roots[i].x) / 2;
    merged.push_back({x, change});
    i = j + 1;
  }
  return merged;
}

MikhailovResult MikhailovTest(const std::vector<double>& ascending) {
  MikhailovResult r;
  if (!AllFinite(ascending)) {
    r.violation = "the coefficients are not all finite";
    return r;
  }
  Coefficients a = ascending;
  DropTrailingZeros(a);
  if (a.empty()) {
    r.violation = "p is the zero polynomial";
    return r;
  }
  const std::size_t n = a.size() - 1;
  r.degree = static_cast<int>(n);
  if (a.back() < 0)
    for (double& c : a) c = -c;
  if (n == 0) {
    r.stable = true;  // a non-zero constant has no roots
    return r;
  }

  // U(x) = Σ (−1)^k a_{2k} x^k, V(x) = Σ (−1)^k a_{2k+1} x^k, x = ω².
  Coefficients u, v;
  for (std::size_t k = 0; k <= n; ++k) {
    const double signed_coefficient = (k / 2) % 2 == 0 ? a[k] : -a[k];
    (k % 2 == 0 ? u : v).push_back(signed_coefficient);
  }
  const std::vector<PositiveRealRoot> u_roots = PositiveRealRoots(u), v_roots = PositiveRealRoots(v);
  const double eta = Eta(n);

  struct Zero {
    double x;
    bool of_u, sign_change, axis;
  };
  std::vector<Zero> zeros;
  double axis_x = -1;
  for (const PositiveRealRoot& z : u_roots) {
    r.re_zeros.push_back(std::sqrt(z.x));
    zeros.push_back({z.x, true, z.sign_change, NumericallyZero(v, z.x, eta)});
  }
  for (const PositiveRealRoot& z : v_roots) {
    r.im_zeros.push_back(std::sqrt(z.x));
    zeros.push_back({z.x, false, z.sign_change, NumericallyZero(u, z.x, eta)});
  }
  std::sort(zeros.begin(), zeros.end(), [](const Zero& p, const Zero& q) { return p.x < q.x; });
  for (const Zero& z : zeros)
    if (z.axis) {
      axis_x = z.x;
      break;
    }

  // Walk the zeros in ω: each one passed in the order U, V, U, … enters the next quadrant.
  const bool starts_counterclockwise = a[0] > 0 && a[1] > 0;
  const Zero* order_break = nullptr;
  if (starts_counterclockwise) {
    r.quadrants = 1;
    bool expect_u = true;
    for (const Zero& z : zeros) {
      if (z.of_u != expect_u || !z.sign_change || z.axis) {
        order_break = &z;
        break;
      }
      ++r.quadrants;
      expect_u = !expect_u;
    }
  }

  const int u_needed = static_cast<int>(n / 2), v_needed = static_cast<int>((n - 1) / 2);
  auto count_failure = [](const std::vector<PositiveRealRoot>& roots, int needed, const std::string& name) {
    for (const PositiveRealRoot& z : roots)
      if (!z.sign_change)
        return name + " touches zero at ω = " + Num(std::sqrt(z.x)) + " without changing sign (a double zero)";
    const int simple = static_cast<int>(roots.size());
    if (simple != needed) return name + " has " + Zeros(simple) + ", " + std::to_string(needed) + " needed";
    return std::string();
  };

  r.marginal = a[0] == 0 || axis_x >= 0;
  if (a[0] == 0) {
    r.violation = "root at s = 0 (a0 = 0)";
  } else if (a[0] < 0) {
    r.violation = "a0 and an have opposite signs (a real root in the right half plane)";
  } else if (axis_x >= 0) {
    r.violation = "root on the imaginary axis at ω = " + Num(std::sqrt(axis_x)) + " (U and V vanish together)";
  } else if (a[1] == 0) {
    r.violation = "a1 = 0: Im p(jω)/ω vanishes at ω = 0";
  } else if (a[1] < 0) {
    r.violation = "a1 and an have opposite signs (p(jω) starts clockwise)";
  } else if (std::string u_failure = count_failure(u_roots, u_needed, "Re p(jω)"); !u_failure.empty()) {
    r.violation = u_failure;
  } else if (std::string v_failure = count_failure(v_roots, v_needed, "Im p(jω)/ω"); !v_failure.empty()) {
    r.violation = v_failure;
  } else if (order_break != nullptr) {
    r.violation = "zeros do not interlace at ω = " + Num(std::sqrt(order_break->x)) + " (a zero of " +
                  (order_break->of_u ? "Im p(jω)/ω" : "Re p(jω)") + " expected, one of " +
                  (order_break->of_u ? "Re p(jω)" : "Im p(jω)/ω") + " found)";
  } else if (r.quadrants != static_cast<int>(n)) {
    // Unreachable when the counts hold; kept so that `stable` can never outrun the evidence.
    r.violation = "p(jω) passes " + std::to_string(r.quadrants) + " quadrants, " + std::to_string(n) + " needed";
  }
  r.stable = r.violation.empty();
  return r;
}

}  // namespace dob
