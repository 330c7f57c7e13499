// Hurwitz determinants against closed forms, and the exact Hurwitz test on known root sets;
// the determinants in g0 under a deadline.
#include "polynomial/hurwitz.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "tests/deadline_bounds.h"

namespace dob {
namespace {

// p(s) from its roots (real ones), ascending.
std::vector<Rational> FromRoots(std::vector<Rational> roots) {
  Polynomial p = Polynomial::Constant(1);
  for (const auto& r : roots) p *= Polynomial({-r, 1});
  return p.coefficients();
}

TEST(HurwitzDeterminantTest, ClosedFormsDegree3And4) {
  // n = 3: Δ1 = a2, Δ2 = a2 a1 − a3 a0, Δ3 = a0 Δ2.
  std::vector<Rational> a = {Rational(7), Rational(5, 2), Rational(-3), Rational(11, 3)};
  EXPECT_EQ(HurwitzDeterminant(a, 1), a[2]);
  EXPECT_EQ(HurwitzDeterminant(a, 2), a[2] * a[1] - a[3] * a[0]);
  EXPECT_EQ(HurwitzDeterminant(a, 3), a[0] * (a[2] * a[1] - a[3] * a[0]));
  // n = 4: Δ3 = a3 a2 a1 − a3² a0 − a4 a1².
  std::vector<Rational> b = {Rational(2), Rational(9), Rational(-4, 5), Rational(3), Rational(1, 7)};
  EXPECT_EQ(HurwitzDeterminant(b, 3), b[3] * b[2] * b[1] - b[3] * b[3] * b[0] - b[4] * b[1] * b[1]);
  EXPECT_EQ(HurwitzDeterminant(b, 4), b[0] * HurwitzDeterminant(b, 3));
}

TEST(HurwitzDeterminantTest, MatrixLayout) {
  // n = 3: [[a2, a0, 0], [a3, a1, 0], [0, a2, a0]]
  auto h = HurwitzMatrix({1, 2, 3, 4});
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0][0], 3);
  EXPECT_EQ(h[0][1], 1);
  EXPECT_EQ(h[0][2], 0);
  EXPECT_EQ(h[1][0], 4);
  EXPECT_EQ(h[1][1], 2);
  EXPECT_EQ(h[2][1], 3);
  EXPECT_EQ(h[2][2], 1);
}

// Orlando: Δ_{n−1} = (−1)^{n(n−1)/2} a_n^{n−1} ∏_{i<j}(r_i + r_j), checked on real roots.
TEST(HurwitzDeterminantTest, OrlandoFormula) {
  std::vector<Rational> roots = {-1, -2, Rational(-1, 3), 4, Rational(-5, 2)};
  std::vector<Rational> a = FromRoots(roots);
  Rational product = 1;
  for (std::size_t i = 0; i < roots.size(); ++i)
    for (std::size_t j = i + 1; j < roots.size(); ++j) product *= roots[i] + roots[j];
  const int n = 5;
  Rational sign = (n * (n - 1) / 2) % 2 == 0 ? 1 : -1;
  EXPECT_EQ(HurwitzDeterminant(a, n - 1), sign * product);
}

// Δ_k with coefficients in Q[g] agrees with Δ_k of the evaluated polynomial at every g.
TEST(HurwitzDeterminantTest, PolynomialCoefficientsByInterpolation) {
  // the paper's inner loop Kharitonov polynomial (+-): a0 = 20g, a1 = 12 + 8g, a2 = 3 + g, a3 = 8
  std::vector<Polynomial> a = {Polynomial({0, 20}), Polynomial({12, 8}), Polynomial({3, 1}), Polynomial({8})};
  Polynomial d2 = HurwitzDeterminant(a, 2).value();
  EXPECT_EQ(d2, Polynomial({36, -124, 8}));  // (3+g)(12+8g) − 160g = 4(2g² − 31g + 9)
  for (int g = -3; g <= 7; ++g) {
    std::vector<Rational> at;
    for (const auto& c : a) at.push_back(c.Evaluate(g));
    EXPECT_EQ(d2.Evaluate(g), HurwitzDeterminant(at, 2));
    EXPECT_EQ(HurwitzDeterminant(a, 3).value().Evaluate(g), HurwitzDeterminant(at, 3));
  }
}

// Rational coefficients of several degrees in g: the interpolant equals the pointwise Δ_k at
// non-integer g too (the interpolation nodes are integers), for every k.
TEST(HurwitzDeterminantTest, RationalCoefficientsOfHigherDegree) {
  std::vector<Polynomial> a = {Polynomial({Rational(3, 7), 0, Rational(-5, 2)}), Polynomial({1, Rational(2, 3)}),
                               Polynomial({Rational(-1, 9), 4, 0, Rational(1, 5)}), Polynomial({2}),
                               Polynomial({0, Rational(7, 4), Rational(1, 3)}), Polynomial({Rational(11, 13), -1}),
                               Polynomial({5, 0, Rational(-2, 11)})};
  for (int k = 1; k <= 6; ++k) {
    const Polynomial d = HurwitzDeterminant(a, k).value();
    for (const Rational& g : {Rational(1, 3), Rational(-5, 2), Rational(7, 11), Rational(0), Rational(19, 4)}) {
      std::vector<Rational> at;
      for (const auto& c : a) at.push_back(c.Evaluate(g));
      EXPECT_EQ(d.Evaluate(g), HurwitzDeterminant(at, k)) << "k = " << k << ", g = " << g;
    }
  }
}

// The integer form is N!·Δ_k (N = k·d): the paper's inner Kharitonov polynomial again, d = 1,
// k = 2: 2!·4(2g² − 31g + 9).
TEST(HurwitzDeterminantTest, ScaledIntegerForm) {
  const std::vector<std::vector<Integer>> a = {{0, 20}, {12, 8}, {3, 1}, {8, 0}};
  EXPECT_EQ(ScaledHurwitzDeterminant(a, 2).value(), (std::vector<Integer>{72, -248, 16}));
  const std::vector<Polynomial> rational = {Polynomial({0, 20}), Polynomial({12, 8}), Polynomial({3, 1}), Polynomial({8})};
  const std::vector<Integer> d3 = ScaledHurwitzDeterminant(a, 3).value();  // 3! · Δ3
  const Polynomial expected = HurwitzDeterminant(rational, 3).value() * Rational(6);
  ASSERT_EQ(static_cast<int>(d3.size()) - 1, expected.degree());
  for (int i = 0; i <= expected.degree(); ++i) EXPECT_EQ(Rational(d3[static_cast<std::size_t>(i)]), expected.coefficient(i));
}

// The Bareiss determinant against Vandermonde's closed form ∏_{i<j} (x_j − x_i), and 0×0 = 1.
TEST(HurwitzDeterminantTest, IntegerDeterminantOfVandermonde) {
  const std::vector<long> x = {-3, 1, 2, 7, 11, 40};
  std::vector<std::vector<Integer>> m(x.size(), std::vector<Integer>(x.size()));
  Integer expected = 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    Integer power = 1;
    for (std::size_t j = 0; j < x.size(); ++j) {
      m[i][j] = power;
      power *= x[i];
    }
    for (std::size_t k = i + 1; k < x.size(); ++k) expected *= x[k] - x[i];
  }
  EXPECT_EQ(IntegerDeterminant(m).value(), expected);
  EXPECT_EQ(IntegerDeterminant({}).value(), 1);
  m[2] = m[4];  // two equal rows
  EXPECT_EQ(IntegerDeterminant(m).value(), 0);
}

// Δ_29 of the degree-30 family C(30,k)·(g+1)^(30−k) + g²·(k mod 3) (the issue's, without its
// parameters) is 871 minors of 29×29 with thousand-digit entries: seconds. A 50 ms deadline, or
// a client leaving after 50 ms, stops it within the slack.
TEST(HurwitzDeterminantTest, DeterminantsInG0KeepTheDeadline) {
  std::vector<std::vector<Integer>> a(31);
  for (int k = 0; k <= 30; ++k) {
    Integer c;
    mpz_bin_uiui(c.get_mpz_t(), 30, static_cast<unsigned long>(k));
    a[static_cast<std::size_t>(k)].assign(31, Integer(0));
    for (int i = 0; i <= 30 - k; ++i) {
      Integer b;
      mpz_bin_uiui(b.get_mpz_t(), static_cast<unsigned long>(30 - k), static_cast<unsigned long>(i));
      a[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = c * b;
    }
    a[static_cast<std::size_t>(k)][2] += k % 3;
  }
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(ScaledHurwitzDeterminant(a, 29, Deadline::In(std::chrono::milliseconds(50))).status().code(),
            StatusCode::kDeadlineExceeded);
  EXPECT_LT(testing::MillisecondsSince(start), 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));
  std::vector<Polynomial> rational;
  for (const auto& c : a) rational.push_back(FromIntegerCoefficients(c));
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  std::thread client([cancelled] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancelled->store(true);
  });
  start = std::chrono::steady_clock::now();
  StatusOr<Polynomial> d = HurwitzDeterminant(rational, 29, Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled));
  const double ms = testing::MillisecondsSince(start);
  client.join();
  EXPECT_EQ(d.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(d.status().message().find("client went away"), std::string::npos) << d.status().message();
  EXPECT_LT(ms, 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

// ValuesAtNodes against exact evaluation: small coefficients (128-bit Horner), coefficients
// near 2^62 of degree 20 (Horner overflows 128 bits at the larger nodes: GMP) and beyond 2^64.
TEST(HurwitzDeterminantTest, ValuesAtNodesAreTheValues) {
  const Integer big("4611686018427387903");  // 2^62 − 1
  const std::vector<std::vector<Integer>> polynomials = {
      {5, -3, 7},
      {},
      {Integer(-2)},
      std::vector<Integer>(21, big),
      {Integer("-36893488147419103232"), 1, Integer("36893488147419103233")},
  };
  const int k = 3, d = 20;
  const std::vector<std::vector<Integer>> values = ValuesAtNodes(polynomials, k, d).value();
  ASSERT_EQ(values.size(), polynomials.size());
  for (std::size_t j = 0; j < polynomials.size(); ++j) {
    ASSERT_EQ(values[j].size(), static_cast<std::size_t>(k * d) + 1);
    for (int x = 0; x <= k * d; ++x) {
      const Rational expected = polynomials[j].empty() ? Rational(0) : FromIntegerCoefficients(polynomials[j]).Evaluate(x);
      EXPECT_EQ(Rational(values[j][static_cast<std::size_t>(x)]), expected) << j << " at " << x;
    }
  }
}

// Δ_{n−1} in closed form for n = 3, 4, 5 (and by elimination for n = 6) against the pointwise
// Bareiss determinant, on random integer coefficient polynomials in g, at non-node points.
TEST(HurwitzDeterminantTest, ScaledClosedFormsAgreeWithElimination) {
  unsigned state = 4242;
  const auto next = [&state](int bound) {
    state = state * 1103515245u + 12345u;
    return static_cast<int>((state >> 8) % static_cast<unsigned>(2 * bound + 1)) - bound;
  };
  // Coefficient sizes: small (the 128-bit path throughout), about 2^20 and 2^40 (products that
  // overflow 128 bits part-way for n = 4, 5: the GMP path takes over), and beyond 2^64 (GMP
  // from the start).
  const auto coefficient = [&next](int size) {
    Integer c(next(30));
    if (size >= 1) c = c * Integer(1L << 20) + next(1000);
    if (size >= 2) c = c * Integer(1L << 20) + next(1000);
    if (size >= 3) c = c * Integer("18446744073709551616") + next(1000);
    return c;
  };
  for (int n = 3; n <= 6; ++n) {
    for (int trial = 0; trial < 80; ++trial) {
      const int d = 1 + trial % 2;
      const int size = trial < 40 ? 0 : (trial / 10) % 4;
      std::vector<std::vector<Integer>> a(static_cast<std::size_t>(n) + 1);
      for (auto& c : a) {
        for (int i = 0; i <= d; ++i) c.push_back(coefficient(size));
      }
      const int k = n - 1;
      const std::vector<Integer> u = ScaledHurwitzDeterminant(a, k).value();
      Integer factorial;
      mpz_fac_ui(factorial.get_mpz_t(), static_cast<unsigned long>(k * d));
      for (const Rational& g : {Rational(1, 3), Rational(-7, 2), Rational(5), Rational(11, 4)}) {
        std::vector<Rational> at;
        for (const auto& c : a) at.push_back(FromIntegerCoefficients(c).Evaluate(g));
        Rational value = 0;
        for (std::size_t i = u.size(); i-- > 0;) value = value * g + Rational(u[i]);
        EXPECT_EQ(value, HurwitzDeterminant(at, k) * Rational(factorial)) << "n = " << n << ", trial " << trial;
      }
    }
  }
}

TEST(IsHurwitzTest, KnownRootSets) {
  EXPECT_TRUE(IsHurwitz(FromRoots({-1, -1, -1, -1, -1})));          // (s+1)^5
  EXPECT_TRUE(IsHurwitz(FromRoots({-1, -2, -3})));
  EXPECT_FALSE(IsHurwitz(FromRoots({-1, -2, Rational(1, 100)})));    // one root in the RHP
  EXPECT_FALSE(IsHurwitz(FromRoots({-1, 0})));                        // root at 0
  EXPECT_FALSE(IsHurwitz(std::vector<Rational>{1, 1, 1, 1}));         // (s+1)(s²+1): roots ±j
  EXPECT_FALSE(IsHurwitz(std::vector<Rational>{1, -1, 1}));           // s² − s + 1
  EXPECT_TRUE(IsHurwitz(std::vector<Rational>{1, 1, 1}));             // s² + s + 1
  EXPECT_TRUE(IsHurwitz(std::vector<Rational>{-2, -3, -1}));          // −(s+1)(s+2): sign is irrelevant
  EXPECT_FALSE(IsHurwitz(std::vector<Rational>{2, 3, 0}));            // nominal degree 2 dropped
  EXPECT_TRUE(IsHurwitz(std::vector<Rational>{5}));                   // a non-zero constant has no roots
  // s^4 + s^3 + 3s^2 + 2s + 1 is Hurwitz? Δ3 = a3 a2 a1 − a3² a0 − a4 a1² = 6 − 1 − 4 = 1 > 0, Δ2 = 3−2 = 1 > 0.
  EXPECT_TRUE(IsHurwitz(std::vector<Rational>{1, 2, 3, 1, 1}));
  // s^4 + s^3 + 2s^2 + 2s + 1: Δ3 = 4 − 1 − 4 = −1 < 0 although all coefficients are positive.
  EXPECT_FALSE(IsHurwitz(std::vector<Rational>{1, 2, 2, 1, 1}));
}

// The (fraction-free) Routh test against the Hurwitz criterion itself — a_n > 0 and every
// Δ_k > 0, k = 1..n, each minor by Bareiss elimination — on random positive-coefficient
// polynomials of degree 1..14 with rational coefficients near the stability boundary (both
// answers are common), and on products of stable quadratics (Hurwitz by construction).
TEST(IsHurwitzTest, AgreesWithTheHurwitzDeterminants) {
  unsigned long long state = 0x9E3779B97F4A7C15ULL;
  const auto next = [&state](int bound) {  // SplitMix64, in [1, bound]
    state += 0x9E3779B97F4A7C15ULL;
    unsigned long long z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<int>((z ^ (z >> 31)) % static_cast<unsigned long long>(bound)) + 1;
  };
  int stable = 0, unstable = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 1 + trial % 14;
    std::vector<Rational> a;
    for (int i = 0; i <= n; ++i) a.push_back(Rational(next(40), next(7)));
    bool criterion = true;
    for (int k = 1; k <= n && criterion; ++k) criterion = HurwitzDeterminant(a, k) > 0;
    EXPECT_EQ(IsHurwitz(a), criterion) << "trial " << trial;
    std::vector<Rational> negated;
    for (const auto& c : a) negated.push_back(-c);
    EXPECT_EQ(IsHurwitz(negated), criterion) << "trial " << trial;
    // The by-pointer form on the same polynomial in integers, both signs, and scaled by 2^40
    // (minors beyond 128 bits: GMP after the machine-word attempt) and 2^70 (beyond a long).
    for (const unsigned long shift : {0UL, 40UL, 70UL}) {
      std::vector<Integer> ints = PrimitiveIntegerCoefficients(Polynomial(a));
      for (auto& c : ints) mpz_mul_2exp(c.get_mpz_t(), c.get_mpz_t(), shift);
      for (int flip = 0; flip < 2; ++flip) {
        std::vector<mpz_srcptr> pointers;
        for (auto& c : ints) pointers.push_back(c.get_mpz_t());
        EXPECT_EQ(IsHurwitz(pointers.data(), n), criterion) << "trial " << trial << " flip " << flip << " shift " << shift;
        for (auto& c : ints) c = -c;
      }
    }
    (criterion ? stable : unstable) += 1;
  }
  EXPECT_GT(stable, 300);
  EXPECT_GT(unstable, 300);
  for (int trial = 0; trial < 200; ++trial) {
    Polynomial p = Polynomial::Constant(Rational(next(9), next(9)));
    for (int q = 0; q < 1 + trial % 7; ++q) p *= Polynomial({Rational(next(50), next(5)), Rational(next(30), next(6)), 1});
    EXPECT_TRUE(IsHurwitz(p.coefficients())) << "trial " << trial;
  }
}

}  // namespace
}  // namespace dob
