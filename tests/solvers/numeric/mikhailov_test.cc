// The Mikhailov criterion and the positive-real-root finder (solvers/numeric/mikhailov.h). Every expected
// value comes from a polynomial built from chosen roots or from a hand computation written next to
// it (U = Re p(jω), V = Im p(jω)/ω); zeros the test cannot state in closed form are checked by
// evaluating p(jω) independently here, in long double complex arithmetic.
#include "solvers/numeric/mikhailov.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

namespace dob {
namespace {

using Poly = std::vector<double>;

Poly Multiply(const Poly& p, const Poly& q) {
  Poly r(p.size() + q.size() - 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  return r;
}

// ∏ factors, each ascending.
Poly Product(const std::vector<Poly>& factors) {
  Poly r{1.0};
  for (const Poly& f : factors) r = Multiply(r, f);
  return r;
}

Poly Linear(double root) { return {-root, 1.0}; }                                   // x − root
Poly StableReal(double r) { return {r, 1.0}; }                                      // s + r
Poly Damped(double zeta, double w) { return {w * w, 2 * zeta * w, 1.0}; }           // s² + 2ζωs + ω²

std::complex<long double> AtJOmega(const Poly& p, double omega) {
  std::complex<long double> v = 0, s(0, omega);
  for (auto it = p.rbegin(); it != p.rend(); ++it) v = v * s + static_cast<long double>(*it);
  return v;
}

// |Re p(jω)| relative to the size of its terms: ≈ 0 at a genuine zero of U.
long double RelativeRe(const Poly& p, double w) {
  long double scale = 0;
  for (std::size_t k = 0; k < p.size(); k += 2) scale += std::fabs(p[k]) * std::pow(static_cast<long double>(w), k);
  return std::fabs(AtJOmega(p, w).real()) / scale;
}
long double RelativeIm(const Poly& p, double w) {
  long double scale = 0;
  for (std::size_t k = 1; k < p.size(); k += 2) scale += std::fabs(p[k]) * std::pow(static_cast<long double>(w), k);
  return std::fabs(AtJOmega(p, w).imag()) / scale;
}

void ExpectInterlaced(const MikhailovResult& r) {
  ASSERT_EQ(r.re_zeros.size(), r.im_zeros.size() + (r.degree % 2 == 0 ? 1 : 0));  // ⌊n/2⌋ vs ⌊(n−1)/2⌋
  for (std::size_t i = 0; i < r.re_zeros.size(); ++i) {
    if (i < r.im_zeros.size()) {
      EXPECT_LT(r.re_zeros[i], r.im_zeros[i]);
    }
    if (i > 0) {
      EXPECT_LT(r.im_zeros[i - 1], r.re_zeros[i]);
    }
  }
}

// ---------------------------------------------------------------- PositiveRealRoots

TEST(PositiveRealRootsTest, SimpleRootsOfACubic) {
  // (x−1)(x−2)(x−3) = x³ − 6x² + 11x − 6
  const std::vector<PositiveRealRoot> r = PositiveRealRoots({-6, 11, -6, 1});
  ASSERT_EQ(r.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r[i].x, i + 1, 1e-14);
    EXPECT_TRUE(r[i].sign_change);
  }
}

TEST(PositiveRealRootsTest, IgnoresNegativeComplexAndZeroRoots) {
  // x²·(x+1)(x²+1)(x−4): only 4 is a positive real root.
  const Poly p = Product({{0, 0, 1}, {1, 1}, {1, 0, 1}, Linear(4)});
  const std::vector<PositiveRealRoot> r = PositiveRealRoots(p);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].x, 4, 1e-14);
  EXPECT_TRUE(r[0].sign_change);
}

TEST(PositiveRealRootsTest, DoubleRootIsReportedAsTouching) {
  // (x−2)²(x−5) = x³ − 9x² + 24x − 20: 2 touches zero, 5 is simple.
  const std::vector<PositiveRealRoot> r = PositiveRealRoots({-20, 24, -9, 1});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].x, 2, 1e-12);
  EXPECT_FALSE(r[0].sign_change);
  EXPECT_NEAR(r[1].x, 5, 1e-13);
  EXPECT_TRUE(r[1].sign_change);
}

TEST(PositiveRealRootsTest, DoubleRootWithRoundedCoefficients) {
  // (x−0.3)²(x+1): 0.3 is not a double, so the coefficients carry rounding; still one touching root.
  const Poly p = Product({Linear(0.3), Linear(0.3), {1, 1}});
  const std::vector<PositiveRealRoot> r = PositiveRealRoots(p);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].x, 0.3, 1e-7);
  EXPECT_FALSE(r[0].sign_change);
}

TEST(PositiveRealRootsTest, TripleRootIsReportedOnceWithASignChange) {
  // (x−2)³ = x³ − 6x² + 12x − 8
  const std::vector<PositiveRealRoot> r = PositiveRealRoots({-8, 12, -6, 1});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].x, 2, 1e-4);
  EXPECT_TRUE(r[0].sign_change);
}

TEST(PositiveRealRootsTest, RootsSpanningSixDecades) {
  const std::vector<double> roots = {1e-3, 1e-2, 1e-1, 1, 10, 100, 1000};
  Poly p{1.0};
  for (double x : roots) p = Multiply(p, Linear(x));
  const std::vector<PositiveRealRoot> r = PositiveRealRoots(p);
  ASSERT_EQ(r.size(), roots.size());
  for (std::size_t i = 0; i < roots.size(); ++i) {
    EXPECT_NEAR(r[i].x / roots[i], 1, 1e-11) << roots[i];
    EXPECT_TRUE(r[i].sign_change);
  }
}

TEST(PositiveRealRootsTest, IntegersOneToFifteen) {
  // ∏(x − k), k = 1..15: coefficients below 2^53, so exact in double; the middle roots are ill
  // conditioned (Wilkinson), which the sign-change confirmation must survive.
  Poly p{1.0};
  for (int k = 1; k <= 15; ++k) p = Multiply(p, Linear(k));
  const std::vector<PositiveRealRoot> r = PositiveRealRoots(p);
  ASSERT_EQ(r.size(), 15u);
  for (int k = 1; k <= 15; ++k) {
    EXPECT_NEAR(r[k - 1].x, k, 1e-6 * k);
    EXPECT_TRUE(r[k - 1].sign_change);
  }
}

TEST(PositiveRealRootsTest, WilkinsonTwentyWhereTheEigenvaluesMissRoots) {
  // ∏(x − k), k = 1..20, multiplied out in double: the coefficients above 2^53 are rounded, which
  // moves the roots (Wilkinson). Eigen's companion eigenvalues come out as complex pairs near 13.4
  // and 15.6 (|Im| ≈ 0.57), so the grid's sign changes must find those roots. Reference: the roots
  // of these exact double coefficients computed independently in 60-digit arithmetic (mpmath
  // polyroots); all 20 are real.
  const double reference[20] = {1.00000000000001, 1.9999999999984, 2.999999999983,   4.00000000287126,
                                4.99999993512657, 6.00000071885897, 6.99999510381706, 8.00002269510197,
                                8.99992418568222, 10.0001891866798, 10.9996398123286, 12.0005305484129,
                                12.9993928505427, 14.0005392179361, 14.9996315397796, 16.0001899454704,
                                16.9999284160171, 18.0000186006059, 18.9999970185878, 20.0000002221995};
  Poly p{1.0};
  for (int k = 1; k <= 20; ++k) p = Multiply(p, Linear(k));
  const std::vector<PositiveRealRoot> r = PositiveRealRoots(p);
  ASSERT_EQ(r.size(), 20u);
  for (int k = 0; k < 20; ++k) {
    // Long-double Horner resolves these ill-conditioned roots to about 1e-6.
    EXPECT_NEAR(r[k].x, reference[k], 1e-5) << k + 1;
    EXPECT_TRUE(r[k].sign_change);
  }
}

TEST(PositiveRealRootsTest, CloseButSeparableRoots) {
  // (x − 1)(x − 1.000001): relative separation 1e-6, far above the coefficients' rounding.
  const Poly p = Multiply(Linear(1), Linear(1.000001));
  const std::vector<PositiveRealRoot> r = PositiveRealRoots(p);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].x, 1, 1e-9);
  EXPECT_NEAR(r[1].x, 1.000001, 1e-9);
  EXPECT_TRUE(r[0].sign_change);
  EXPECT_TRUE(r[1].sign_change);
}

TEST(PositiveRealRootsTest, LowDegreesAndSign) {
  ASSERT_EQ(PositiveRealRoots({-3, 2}).size(), 1u);  // 2x − 3
  EXPECT_DOUBLE_EQ(PositiveRealRoots({-3, 2})[0].x, 1.5);
  EXPECT_TRUE(PositiveRealRoots({3, 2}).empty());    // root −1.5
  // −(x−1)(x−2) = −x² + 3x − 2, and a trailing zero that is dropped
  const std::vector<PositiveRealRoot> r = PositiveRealRoots({-2, 3, -1, 0});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].x, 1, 1e-15);
  EXPECT_NEAR(r[1].x, 2, 1e-15);
  EXPECT_TRUE(PositiveRealRoots({4, 0, 1}).empty());  // x² + 4
}

TEST(PositiveRealRootsTest, DegenerateInputsGiveNoRoots) {
  EXPECT_TRUE(PositiveRealRoots({}).empty());
  EXPECT_TRUE(PositiveRealRoots({0, 0}).empty());
  EXPECT_TRUE(PositiveRealRoots({5}).empty());
  EXPECT_TRUE(PositiveRealRoots({0, 0, 3}).empty());  // 3x²: root 0 only
  EXPECT_TRUE(PositiveRealRoots({-1, std::nan(""), 1}).empty());
  EXPECT_TRUE(PositiveRealRoots({-1, INFINITY}).empty());
}

// ---------------------------------------------------------------- MikhailovTest

TEST(MikhailovTest, HandComputedCubic) {
  // (s+1)(s+2)(s+3) = s³ + 6s² + 11s + 6: U = 6 − 6ω² (zero 1), V = 11 − ω² (zero √11).
  const MikhailovResult r = MikhailovTest({6, 11, 6, 1});
  EXPECT_TRUE(r.stable) << r.violation;
  EXPECT_FALSE(r.exact);
  EXPECT_FALSE(r.marginal);
  EXPECT_TRUE(r.violation.empty());
  EXPECT_EQ(r.degree, 3);
  EXPECT_EQ(r.quadrants, 3);
  ASSERT_EQ(r.re_zeros.size(), 1u);
  ASSERT_EQ(r.im_zeros.size(), 1u);
  EXPECT_NEAR(r.re_zeros[0], 1, 1e-15);
  EXPECT_NEAR(r.im_zeros[0], std::sqrt(11.0), 1e-14);
}

TEST(MikhailovTest, NegativeLeadingCoefficientIsNormalised) {
  const MikhailovResult r = MikhailovTest({-6, -11, -6, -1});
  EXPECT_TRUE(r.stable) << r.violation;
  EXPECT_EQ(r.quadrants, 3);
  ASSERT_EQ(r.im_zeros.size(), 1u);
  EXPECT_NEAR(r.im_zeros[0], std::sqrt(11.0), 1e-14);
}

TEST(MikhailovTest, ProductsOfRealAndComplexStableFactors) {
  const std::vector<std::vector<Poly>> cases = {
      {StableReal(0.5), Damped(0.3, 2), Damped(0.7, 5), StableReal(7)},                 // n = 6
      {Damped(0.05, 1), Damped(0.05, 1.2), StableReal(3)},                              // n = 5, light damping
      {StableReal(0.01), StableReal(1), StableReal(100), Damped(0.5, 10)},              // n = 5, wide spread
      {Damped(0.9, 0.1), Damped(0.2, 3), Damped(0.6, 30), Damped(0.4, 300)},            // n = 8
  };
  for (const std::vector<Poly>& factors : cases) {
    const Poly p = Product(factors);
    const int n = static_cast<int>(p.size()) - 1;
    const MikhailovResult r = MikhailovTest(p);
    EXPECT_TRUE(r.stable) << "degree " << n << ": " << r.violation;
    EXPECT_EQ(r.quadrants, n);
    EXPECT_EQ(static_cast<int>(r.re_zeros.size()), n / 2);
    EXPECT_EQ(static_cast<int>(r.im_zeros.size()), (n - 1) / 2);
    ExpectInterlaced(r);
    for (double w : r.re_zeros) EXPECT_LT(RelativeRe(p, w), 1e-12) << w;
    for (double w : r.im_zeros) EXPECT_LT(RelativeIm(p, w), 1e-12) << w;
  }
}

TEST(MikhailovTest, SecondOrder) {
  // s² + 2ζω0 s + ω0²: U = ω0² − ω², zero ω0; V = 2ζω0, no zero.
  const MikhailovResult r = MikhailovTest(Damped(0.2, 3));
  EXPECT_TRUE(r.stable) << r.violation;
  EXPECT_EQ(r.quadrants, 2);
  ASSERT_EQ(r.re_zeros.size(), 1u);
  EXPECT_NEAR(r.re_zeros[0], 3, 1e-15);
  EXPECT_TRUE(r.im_zeros.empty());

  const MikhailovResult a1 = MikhailovTest({1, -1, 1});  // s² − s + 1: roots in the right half plane
  EXPECT_FALSE(a1.stable);
  EXPECT_NE(a1.violation.find("a1"), std::string::npos) << a1.violation;
  EXPECT_EQ(a1.quadrants, 0);

  const MikhailovResult a0 = MikhailovTest({-1, 1, 1});  // s² + s − 1: a real root (√5−1)/2 > 0
  EXPECT_FALSE(a0.stable);
  EXPECT_NE(a0.violation.find("a0 and an have opposite signs"), std::string::npos) << a0.violation;
  EXPECT_EQ(a0.quadrants, 0);
}

TEST(MikhailovTest, FirstOrderAndConstant) {
  const MikhailovResult r = MikhailovTest({3, 1});  // s + 3
  EXPECT_TRUE(r.stable) << r.violation;
  EXPECT_EQ(r.quadrants, 1);
  EXPECT_TRUE(r.re_zeros.empty());
  EXPECT_TRUE(r.im_zeros.empty());
  EXPECT_TRUE(MikhailovTest({-2, -1}).stable);  // −(s + 2)

  const MikhailovResult u = MikhailovTest({3, -1});  // 3 − s: root 3
  EXPECT_FALSE(u.stable);
  EXPECT_EQ(u.quadrants, 0);
  EXPECT_NE(u.violation.find("opposite signs"), std::string::npos) << u.violation;

  const MikhailovResult c = MikhailovTest({5, 0, 0});  // the constant 5 after the zeros are dropped
  EXPECT_TRUE(c.stable);
  EXPECT_EQ(c.degree, 0);
  EXPECT_EQ(c.quadrants, 0);

  EXPECT_FALSE(MikhailovTest({0, 0}).stable);
  EXPECT_FALSE(MikhailovTest({}).stable);
  const MikhailovResult nan = MikhailovTest({1, std::nan(""), 1});
  EXPECT_FALSE(nan.stable);
  EXPECT_FALSE(nan.violation.empty());
}

TEST(MikhailovTest, ComplexPairMovedToTheRightHalfPlane) {
  // (s+1)(s+3)(s² − 0.2s + 4) = s⁴ + 3.8s³ + 6.2s² + 15.4s + 12: every coefficient positive, yet
  // U = 12 − 6.2ω² + ω⁴ has no real zero (6.2² < 48), and V = 15.4 − 3.8ω² vanishes first, at
  // ω² = 15.4/3.8; so p(jω) leaves quadrant I the wrong way: 1 quadrant.
  const Poly p = Product({StableReal(1), StableReal(3), {4, -0.2, 1}});
  const MikhailovResult r = MikhailovTest(p);
  EXPECT_FALSE(r.stable);
  EXPECT_FALSE(r.marginal);
  EXPECT_TRUE(r.re_zeros.empty());
  ASSERT_EQ(r.im_zeros.size(), 1u);
  EXPECT_NEAR(r.im_zeros[0], std::sqrt(15.4 / 3.8), 1e-14);
  EXPECT_EQ(r.violation, "Re p(jω) has 0 positive zeros, 2 needed");
  EXPECT_EQ(r.quadrants, 1);
}

TEST(MikhailovTest, RealRootMovedToTheRightHalfPlane) {
  // (s+1)(s+2)(s−3) = s³ − 7s − 6: a0 = −6 against a3 = 1.
  const MikhailovResult r = MikhailovTest(Product({StableReal(1), StableReal(2), Linear(3)}));
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.violation, "a0 and an have opposite signs (a real root in the right half plane)");
  EXPECT_EQ(r.quadrants, 0);
}

TEST(MikhailovTest, QuadrantCountWhereTheOrderBreaks) {
  // p = s⁴ + s³ + 3s² + 4s + 2: U = 2 − 3ω² + ω⁴ = (ω² − 1)(ω² − 2), zeros 1 and √2;
  // V = 4 − ω², zero 2. Order U(1), U(√2): the second U zero comes before the V zero, so the curve
  // passes quadrants I and II and then turns back: 2 quadrants. (Routh: 1·3 − 1·4 < 0, unstable.)
  const MikhailovResult r = MikhailovTest({2, 4, 3, 1, 1});
  EXPECT_FALSE(r.stable);
  EXPECT_FALSE(r.marginal);
  EXPECT_EQ(r.quadrants, 2);
  ASSERT_EQ(r.re_zeros.size(), 2u);
  EXPECT_NEAR(r.re_zeros[0], 1, 1e-15);
  EXPECT_NEAR(r.re_zeros[1], std::sqrt(2.0), 1e-15);
  ASSERT_EQ(r.im_zeros.size(), 1u);
  EXPECT_NEAR(r.im_zeros[0], 2, 1e-15);
  EXPECT_EQ(r.violation.rfind("zeros do not interlace at ω = 1.41421", 0), 0u) << r.violation;
}

TEST(MikhailovTest, PairOnTheImaginaryAxisIsMarginal) {
  // (s² + 1)(s + 1) = s³ + s² + s + 1: U = 1 − ω², V = 1 − ω², both vanish at ω = 1.
  const MikhailovResult r = MikhailovTest({1, 1, 1, 1});
  EXPECT_FALSE(r.stable);
  EXPECT_TRUE(r.marginal);
  EXPECT_EQ(r.violation, "root on the imaginary axis at ω = 1 (U and V vanish together)");
  ASSERT_EQ(r.re_zeros.size(), 1u);
  ASSERT_EQ(r.im_zeros.size(), 1u);
  EXPECT_NEAR(r.re_zeros[0], 1, 1e-15);
  EXPECT_NEAR(r.im_zeros[0], 1, 1e-15);
  EXPECT_EQ(r.quadrants, 1);

  // (s² + 4)(s + 1)(s + 2), and with rounded coefficients: (s² + 0.09)(s + 0.7)
  const MikhailovResult two = MikhailovTest(Product({{4, 0, 1}, StableReal(1), StableReal(2)}));
  EXPECT_TRUE(two.marginal);
  EXPECT_NE(two.violation.find("imaginary axis at ω = 2 "), std::string::npos) << two.violation;
  const MikhailovResult rounded = MikhailovTest(Product({{0.09, 0, 1}, StableReal(0.7)}));
  EXPECT_TRUE(rounded.marginal);
  EXPECT_NE(rounded.violation.find("imaginary axis at ω = 0.3 "), std::string::npos) << rounded.violation;

  // s² + 1: V ≡ 0.
  const MikhailovResult pure = MikhailovTest({1, 0, 1});
  EXPECT_FALSE(pure.stable);
  EXPECT_TRUE(pure.marginal);

  // s(s + 1): the root 0 is on the axis too.
  const MikhailovResult origin = MikhailovTest({0, 1, 1});
  EXPECT_FALSE(origin.stable);
  EXPECT_TRUE(origin.marginal);
  EXPECT_EQ(origin.violation, "root at s = 0 (a0 = 0)");

  // Near the axis but off it: (s² + 1e-6 s + 1)(s + 1) is stable, (s² − 1e-6 s + 1)(s + 1) is not.
  const MikhailovResult near = MikhailovTest(Product({{1, 1e-6, 1}, StableReal(1)}));
  EXPECT_TRUE(near.stable) << near.violation;
  EXPECT_FALSE(near.marginal);
  const MikhailovResult over = MikhailovTest(Product({{1, -1e-6, 1}, StableReal(1)}));
  EXPECT_FALSE(over.stable);
  EXPECT_FALSE(over.marginal);
}

TEST(MikhailovTest, DegreeTenWithRootsMinusOneToMinusTen) {
  // ∏(s + k), k = 1..10: coefficients are integers below 2^53, exact in double.
  Poly p{1.0};
  for (int k = 1; k <= 10; ++k) p = Multiply(p, StableReal(k));
  const MikhailovResult r = MikhailovTest(p);
  EXPECT_TRUE(r.stable) << r.violation;
  EXPECT_EQ(r.quadrants, 10);
  EXPECT_EQ(r.re_zeros.size(), 5u);
  EXPECT_EQ(r.im_zeros.size(), 4u);
  ExpectInterlaced(r);
  for (double w : r.re_zeros) EXPECT_LT(RelativeRe(p, w), 1e-12) << w;
  for (double w : r.im_zeros) EXPECT_LT(RelativeIm(p, w), 1e-12) << w;

  // Moving the root −10 to +10 flips a0's sign.
  Poly q{1.0};
  for (int k = 1; k <= 9; ++k) q = Multiply(q, StableReal(k));
  EXPECT_EQ(MikhailovTest(Multiply(q, Linear(10))).violation,
            "a0 and an have opposite signs (a real root in the right half plane)");
}

TEST(MikhailovTest, MissingLeadingTermOfU) {
  // s³ + 0·s² + s + 1 (a2 = 0): U = 1 has no zero, 1 needed.
  const MikhailovResult r = MikhailovTest({1, 1, 0, 1});
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.violation, "Re p(jω) has 0 positive zeros, 1 needed");
}

}  // namespace
}  // namespace dob
