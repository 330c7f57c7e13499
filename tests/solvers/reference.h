// Independent reference values for the solver tests: closed forms from docs/ARCHITECTURE.md §7 and the
// dissertation, and plain long-double bisection on the defining polynomials written out here.
// Nothing here calls the code under test.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

namespace dob::testing {

// Root of f in [lo, hi] by bisection in long double (f(lo), f(hi) of opposite signs).
inline double Bisect(const std::function<long double(long double)>& f, long double lo, long double hi) {
  long double flo = f(lo);
  for (int i = 0; i < 200; ++i) {
    long double mid = (lo + hi) / 2;
    long double fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return static_cast<double>((lo + hi) / 2);
}

// Horner on descending coefficients.
inline long double Horner(const std::vector<long double>& descending, long double x) {
  long double v = 0;
  for (long double c : descending) v = v * x + c;
  return v;
}

// Paper interval case, inner loop: roots of 2g² − 31g + 9 (docs/ARCHITECTURE.md §7).
inline double PaperInnerLow() { return (31.0L - std::sqrt(889.0L)) / 4; }
inline double PaperInnerGLower() { return (31.0L + std::sqrt(889.0L)) / 4; }
// Paper interval case, outer loop: positive roots of 1647g³ − 35527g² − 96846g + 1620.
inline double PaperOuterRoot(long double lo, long double hi) {
  return Bisect([](long double g) { return Horner({1647, -35527, -96846, 1620}, g); }, lo, hi);
}
inline double PaperOuterLow() { return PaperOuterRoot(0.001L, 0.1L); }
inline double PaperOuterGLower() { return PaperOuterRoot(20, 30); }

// Paper affine case (β uncertain, docs/ARCHITECTURE.md §7): outer = the only positive root of
// 397842g⁴ − 47612693g³ − 2923512497g² − 10987626990g − 9301059900; inner = 2nd positive root
// of 464g³ + 31111g² − 3439710g + 1391175.
inline double PaperAffineOuterGLower() {
  return Bisect(
      [](long double g) {
        return Horner({397842, -47612693, -2923512497.0L, -10987626990.0L, -9301059900.0L}, g);
      },
      100, 200);
}
inline double PaperAffineInnerGLower() {
  return Bisect([](long double g) { return Horner({464, 31111, -3439710, 1391175}, g); }, 10, 100);
}

}  // namespace dob::testing
