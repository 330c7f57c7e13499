#include "solvers/numeric/margin.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>


namespace dob {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> ToDoubles(const Polynomial& p) {
  std::vector<double> out;
  out.reserve(p.coefficients().size());
  for (const Rational& c : p.coefficients()) out.push_back(ToDouble(c));
  return out;
}

double Horner(const std::vector<double>& ascending, double x) {
  double v = 0;
  for (auto it = ascending.rbegin(); it != ascending.rend(); ++it) v = v * x + *it;
  return v;
}

// The family's coefficients at one g0: a[k] (midpoint member) and b[j][k] (generators).
struct MemberData {
  std::vector<double> a;
  std::vector<std::vector<double>> b;
};

MemberData At(const PreparedMargin& f, double g0) {
  MemberData m;
  m.a.reserve(f.centre.size());
  for (const auto& c : f.centre) m.a.push_back(Horner(c, g0));
  m.b.resize(f.generators.size());
  for (size_t j = 0; j < f.generators.size(); ++j) {
    for (const auto& c : f.generators[j]) m.b[j].push_back(Horner(c, g0));
  }
  return m;
}

// (jω)^k for k = 0..n, scaled by ω^−n when ω > 1 so that degree-40 values stay finite (the
// radius is a ratio of such values, so a common scale cancels); j^k cycles 1, j, −1, −j.
struct Powers {
  std::vector<double> re, im;  // re[k] + j·im[k]
};

void PowersAt(double omega, int n, Powers& out) {
  out.re.resize(n + 1);
  out.im.resize(n + 1);
  const bool big = omega > 1;
  double p = 1;
  if (big) {
    for (int k = 0; k < n; ++k) p /= omega;
  }
  for (int k = 0; k <= n; ++k) {
    const double sign = (k / 2) % 2 == 0 ? p : -p;
    out.re[k] = k % 2 == 0 ? sign : 0;
    out.im[k] = k % 2 == 0 ? 0 : sign;
    p *= omega;
  }
}

std::complex<double> ValueAt(const std::vector<double>& v, const Powers& pw) {
  double re = 0, im = 0;
  for (size_t k = 0; k < v.size(); ++k) {
    re += v[k] * pw.re[k];
    im += v[k] * pw.im[k];
  }
  return {re, im};
}

double RadiusFrom(const MemberData& m, int n, bool interval, double omega) {
  thread_local Powers pw;
  thread_local std::vector<std::complex<double>> z;
  PowersAt(omega, n, pw);
  const std::complex<double> c = ValueAt(m.a, pw);
  if (interval) {
    // Each generator lies in one coefficient, so it is real or imaginary at jω and the value set
    // is the Kharitonov rectangle: Tsypkin–Polyak's max(|U|/S, |V|/T) directly, O(m).
    double s_re = 0, s_im = 0;
    for (const auto& b : m.b) {
      const std::complex<double> zj = ValueAt(b, pw);
      s_re += std::abs(zj.real());
      s_im += std::abs(zj.imag());
    }
    const double x = s_re > 0 ? std::abs(c.real()) / s_re : (c.real() != 0 ? kInf : 0.0);
    const double y = s_im > 0 ? std::abs(c.imag()) / s_im : (c.imag() != 0 ? kInf : 0.0);
    return std::max(x, y);
  }
  z.clear();
  for (const auto& b : m.b) z.push_back(ValueAt(b, pw));
  // Candidate directions: the normal of each generator, and c itself (which covers a value set
  // that is a segment). Each gives a valid radius; the normals include the maximiser.
  auto ratio = [&](std::complex<double> d) {
    const double num = std::abs(d.real() * c.real() + d.imag() * c.imag());
    double den = 0;
    for (const auto& zj : z) den += std::abs(d.real() * zj.real() + d.imag() * zj.imag());
    if (den > 0) return num / den;
    return num > 0 ? kInf : 0.0;
  };
  double best = ratio(c);
  for (const auto& zi : z) {
    if (zi == std::complex<double>(0, 0)) continue;
    best = std::max(best, ratio({-zi.imag(), zi.real()}));
  }
  return best;
}

// The midpoint member's stability, by the Routh array in long double: O(n²), so the margin stays
// cheap inside the g0 root finder (MikhailovTest decides the same question, at O(n³) with its
// root finding, and is what the plots draw). A zero or sign-changed first-column entry: unstable.
bool CentreHurwitz(const std::vector<double>& ascending) {
  const int n = static_cast<int>(ascending.size()) - 1;
  if (n < 0 || ascending[n] == 0) return false;
  std::vector<long double> r0, r1;
  for (int k = n; k >= 0; k -= 2) r0.push_back(ascending[k]);
  for (int k = n - 1; k >= 0; k -= 2) r1.push_back(ascending[k]);
  const bool positive = ascending[n] > 0;
  for (int step = 0; step < n; ++step) {
    if (r1.empty() || r1[0] == 0 || (r1[0] > 0) != positive) return false;
    std::vector<long double> next;
    for (size_t i = 0; i + 1 < r0.size(); ++i) {
      const long double below = i + 1 < r1.size() ? r1[i + 1] : 0.0L;
      next.push_back((r1[0] * r0[i + 1] - r0[0] * below) / r1[0]);
    }
    r0 = std::move(r1);
    r1 = std::move(next);
  }
  return true;
}

double SumAbs(const MemberData& m, int k) {
  double s = 0;
  for (const auto& b : m.b) s += std::abs(b[k]);
  return s;
}

std::pair<double, double> RangeFrom(const std::vector<double>& a) {
  const auto [lo, hi] = RootMagnitudeBounds(a);
  return {lo * 1e-3, hi * 1e3};
}

// Brent's minimisation (parabolic steps, golden-section fallback) of r*(ω) in log ω on
// [lo, hi]: r* is piecewise smooth, so most minima converge superlinearly; at a kink (two
// generators' normals trading places) the golden steps still converge, linearly.
std::pair<double, double> Refine(const MemberData& m, int n, bool interval, double lo, double hi) {
  constexpr double kGolden = 0.3819660112501051;
  auto f = [&](double t) { return RadiusFrom(m, n, interval, std::exp(t)); };
  double a = std::log(lo), b = std::log(hi);
  double x = a + kGolden * (b - a), w = x, v = x;
  double fx = f(x), fw = fx, fv = fx;
  double d = 0, e = 0;
  for (int it = 0; it < 100; ++it) {
    const double mid = (a + b) / 2;
    const double tol = 1e-13 * std::abs(x) + 1e-13, tol2 = 2 * tol;
    if (std::abs(x - mid) <= tol2 - (b - a) / 2) break;
    bool golden = true;
    if (std::abs(e) > tol) {
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2 * (q - r);
      if (q > 0) p = -p;
      q = std::abs(q);
      const double e_old = e;
      e = d;
      if (std::abs(p) < std::abs(q * e_old / 2) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = mid > x ? tol : -tol;
        golden = false;
      }
    }
    if (golden) {
      e = (x >= mid ? a : b) - x;
      d = kGolden * e;
    }
    const double u = std::abs(d) >= tol ? x + d : x + (d > 0 ? tol : -tol);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return {std::exp(x), fx};
}

}  // namespace

std::pair<double, double> RootMagnitudeBounds(const std::vector<double>& a, double zero_fallback) {
  const int n = static_cast<int>(a.size()) - 1;
  double upper = 0, lower = 0;
  for (int k = 0; k < n; ++k) upper = std::max(upper, std::abs(a[k] / a[n]));
  for (int k = 1; k <= n; ++k) lower = std::max(lower, std::abs(a[k]));
  const double hi = 1 + upper;
  const double lo = a[0] != 0 ? std::abs(a[0]) / (std::abs(a[0]) + lower) : zero_fallback * hi;
  return {lo, hi};
}

const char* MarginCauseName(MarginCause cause) {
  switch (cause) {
    case MarginCause::kCrossing: return "crossing";
    case MarginCause::kZeroFrequency: return "zero_frequency";
    case MarginCause::kDegreeDrop: return "degree_drop";
    case MarginCause::kNominalUnstable: return "nominal_unstable";
    case MarginCause::kUnbounded: return "unbounded";
  }
  return "unknown";
}

StatusOr<PreparedMargin> PrepareMargin(const PolynomialFamily& family) {
  const FamilyStructure structure = ClassifyStructure(family);
  if (structure != FamilyStructure::kInterval && structure != FamilyStructure::kAffine) {
    return Unsupported(std::string("robustness margins need an interval or affine family; this one is ") +
                       FamilyStructureName(structure) + " (its value set is not a zonotope)");
  }
  PreparedMargin out;
  out.degree = family.degree();
  out.interval = structure == FamilyStructure::kInterval;
  const std::vector<AffineCoefficient> form = AffineForm(family);
  const size_t m = family.parameters.size();
  out.generators.assign(m, std::vector<std::vector<double>>(form.size()));
  for (size_t k = 0; k < form.size(); ++k) {
    Polynomial centre = form[k].constant;
    for (const auto& term : form[k].terms) {
      const UncertainParameter& q = family.parameters[term.parameter];
      Polynomial mid = term.multiplier;
      mid *= (q.lo + q.hi) / 2;
      centre += mid;
      Polynomial half = term.multiplier;
      half *= (q.hi - q.lo) / 2;
      out.generators[term.parameter][k] = ToDoubles(half);
    }
    out.centre.push_back(ToDoubles(centre));
  }
  return out;
}

std::vector<double> CentreMember(const PreparedMargin& family, double g0) { return At(family, g0).a; }

double ZeroExclusionRadius(const PreparedMargin& family, double g0, double omega) {
  return RadiusFrom(At(family, g0), family.degree, family.interval, omega);
}

std::optional<std::pair<double, double>> TsypkinPolyakPoint(const PreparedMargin& family, double g0, double omega) {
  if (!family.interval) return std::nullopt;
  const MemberData m = At(family, g0);
  // U(ω) = Σ_even (−1)^(k/2) a_k ω^k, V(ω) = Σ_odd (−1)^((k−1)/2) a_k ω^(k−1); S and T the same
  // sums of the coefficients' half-widths without the alternating signs (eq. 3.29–3.30).
  double u = 0, v = 0, s = 0, t = 0, p = 1;
  for (int k = 0; k <= family.degree; ++k) {
    const double sign = (k / 2) % 2 == 0 ? 1 : -1;
    const double eta = SumAbs(m, k);
    if (k % 2 == 0) {
      u += sign * m.a[k] * p;
      s += eta * p;
    } else {
      v += sign * m.a[k] * p;
      t += eta * p;
      p *= omega * omega;
    }
  }
  if (s <= 0 || t <= 0) return std::nullopt;
  return std::make_pair(u / s, v / t);
}

std::pair<double, double> MarginFrequencyRange(const PreparedMargin& family, double g0) {
  return RangeFrom(At(family, g0).a);
}

Margin RobustnessMargin(const PreparedMargin& family, double g0, const MarginOptions& options) {
  const MemberData m = At(family, g0);
  const int n = family.degree;
  Margin out;
  if (!CentreHurwitz(m.a)) {
    out.value = 0;
    out.cause = MarginCause::kNominalUnstable;
    return out;
  }
  double best = kInf;
  auto consider = [&](double r, MarginCause cause, double omega) {
    if (r < best) {
      best = r;
      out.cause = cause;
      out.frequency = omega;
    }
  };
  const double deg_den = SumAbs(m, n), zero_den = SumAbs(m, 0);
  if (deg_den > 0) consider(std::abs(m.a[n]) / deg_den, MarginCause::kDegreeDrop, kInf);
  if (zero_den > 0) consider(std::abs(m.a[0]) / zero_den, MarginCause::kZeroFrequency, 0);

  const auto [lo, hi] = RangeFrom(m.a);
  const int points = std::max(8, options.grid_points);
  std::vector<double> omega(points), r(points);
  const double ratio = std::pow(hi / lo, 1.0 / (points - 1));
  double w = lo;
  for (int i = 0; i < points; ++i, w *= ratio) {
    omega[i] = w;
    r[i] = RadiusFrom(m, n, family.interval, w);
  }
  std::vector<int> minima;
  for (int i = 0; i < points; ++i) {
    const bool left = i == 0 || r[i] <= r[i - 1];
    const bool right = i == points - 1 || r[i] <= r[i + 1];
    if (left && right && std::isfinite(r[i])) minima.push_back(i);
  }
  std::sort(minima.begin(), minima.end(), [&](int x, int y) { return r[x] < r[y]; });
  if (static_cast<int>(minima.size()) > options.refine_candidates) minima.resize(options.refine_candidates);
  for (int i : minima) {
    const auto [w_star, r_star] = Refine(m, n, family.interval, omega[std::max(0, i - 1)], omega[std::min(points - 1, i + 1)]);
    consider(std::min(r_star, r[i]), MarginCause::kCrossing, r_star <= r[i] ? w_star : omega[i]);
  }
  if (std::isfinite(best)) {
    out.value = best;
  } else {
    out.cause = MarginCause::kUnbounded;
  }
  return out;
}

namespace {

// f(t) = ρ(e^t) − 1, clamped so that an unbounded margin is a large finite value.
struct MarginFunction {
  const PreparedMargin& family;
  const MarginOptions& options;
  int* evaluations;
  double operator()(double t) const {
    ++*evaluations;
    const Margin m = RobustnessMargin(family, std::exp(t), options);
    return (m.value ? std::min(*m.value, 1e6) : 1e6) - 1;
  }
};

// Brent's root finder on [a, b] with f(a), f(b) of opposite signs; returns the final bracket.
std::pair<double, double> BrentBracket(const MarginFunction& f, double a, double b, double fa, double fb,
                                       double tolerance) {
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < 100; ++it) {
    if ((fb > 0) == (fc > 0)) {
      c = a, fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b, b = c, c = a;
      fa = fb, fb = fc, fc = fa;
    }
    const double tol = 2 * std::numeric_limits<double>::epsilon() * std::abs(b) + tolerance / 2;
    const double mid = (c - b) / 2;
    if (fb == 0) return {b, b};  // an exact zero: the bracket collapses onto it
    if (std::abs(mid) <= tol) break;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {
        p = 2 * mid * s;
        q = 1 - s;
      } else {
        q = fa / fc;
        r = fb / fc;
        p = s * (2 * mid * q * (q - r) - (b - a) * (r - 1));
        q = (q - 1) * (r - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      if (2 * p < std::min(3 * mid * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = mid;
        e = d;
      }
    } else {
      d = mid;
      e = d;
    }
    a = b, fa = fb;
    b += std::abs(d) > tol ? d : (mid > 0 ? tol : -tol);
    fb = f(b);
  }
  return {std::min(b, c), std::max(b, c)};
}

}  // namespace

NumericBound NumericGLower(const PreparedMargin& family, const NumericBoundOptions& options) {
  NumericBound out;
  const MarginFunction f{family, options.margin, &out.margin_evaluations};
  const int points = std::max(4, options.scan_points);
  const double t0 = std::log(options.g0_min), t1 = std::log(options.g0_max);
  std::vector<double> t(points), v(points);
  for (int i = 0; i < points; ++i) {
    t[i] = t0 + (t1 - t0) * i / (points - 1);
    v[i] = f(t[i]);
  }
  // Each sign change of ρ − 1 is an end of the stable set, located by Brent in log g0.
  auto locate = [&](int i, double* half_width) {
    const auto [a, b] = BrentBracket(f, t[i], t[i + 1], v[i], v[i + 1], options.relative_tolerance);
    // Never below the margin's own rounding level (an exact zero of ρ − 1 in double collapses
    // the bracket; the root is still only as good as ρ).
    *half_width = std::max((std::exp(b) - std::exp(a)) / 2, 1e-12 * std::exp(b));
    return std::make_pair(std::exp(a), std::exp(b));
  };
  // (A flag and a double rather than std::optional: GCC 12 warns falsely on the latter here.)
  bool open = v[0] > 0;
  double open_from = std::exp(t[0]);
  double last_half_width = 0;
  std::pair<double, double> last_bracket{0, 0};
  for (int i = 0; i + 1 < points; ++i) {
    if ((v[i] > 0) == (v[i + 1] > 0)) continue;
    double hw = 0;
    const auto bracket = locate(i, &hw);
    const double end = (bracket.first + bracket.second) / 2;
    if (v[i + 1] > 0) {
      open = true;
      open_from = end;
      last_half_width = hw;
      last_bracket = bracket;
    } else if (open) {
      out.stable_set.push_back({open_from, end});
      open = false;
    }
  }
  if (open) {
    out.stable_set.push_back({open_from, std::nullopt});
    // Positive at the scan's start: reported from 0 (the exact path's convention for sets that
    // reach down to g0 → 0; below g0_min nothing was evaluated).
    const bool from_scan_start = out.stable_set.size() == 1 && v[0] > 0;
    out.g_lower = from_scan_start ? 0 : open_from;
    out.tolerance = from_scan_start ? options.g0_min : last_half_width;
    if (!from_scan_start) {
      out.at_g_lower = RobustnessMargin(family, last_bracket.second, options.margin);
      for (int i = points - 1; i >= 0; --i) {
        if (v[i] <= 0) {
          out.unstable_below = std::exp(t[i]);
          break;
        }
      }
    }
  }
  if (v[0] > 0 && !out.stable_set.empty()) out.stable_set.front().from = 0;
  return out;
}

}  // namespace dob
