// Exact real-root isolation (Sturm sequences and Descartes' method in integers) and algebraic
// numbers: against roots known by construction, and every long step under a deadline.
#include "polynomial/real_roots.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <thread>
#include <utility>

#include "tests/deadline_bounds.h"

namespace dob {
namespace {

// Wilkinson's polynomial ∏(x − k), k = 1..20: floating root finders lose digits on it; the
// exact isolation must find every root, and they are all rational.
TEST(RealRootsTest, Wilkinson20) {
  Polynomial w = Polynomial::Constant(1);
  for (int k = 1; k <= 20; ++k) w *= Polynomial({-k, 1});
  StatusOr<std::vector<AlgebraicNumber>> roots = IsolateRealRoots(w);
  ASSERT_TRUE(roots.ok());
  ASSERT_EQ(roots->size(), 20u);
  for (int k = 1; k <= 20; ++k) {
    EXPECT_EQ(Compare((*roots)[static_cast<std::size_t>(k - 1)], AlgebraicNumber(Rational(k))), 0) << k;
    EXPECT_EQ((*roots)[static_cast<std::size_t>(k - 1)].ToDouble(), k);
  }
  // Perturbed Wilkinson (x^19 coefficient −210 − 2^−23): famous complex pairs appear, only 10 real roots remain.
  std::vector<Rational> c = w.coefficients();
  c[19] -= Rational(1, 1 << 23);
  StatusOr<std::vector<AlgebraicNumber>> perturbed = IsolateRealRoots(Polynomial(c));
  ASSERT_TRUE(perturbed.ok());
  EXPECT_EQ(perturbed->size(), 10u);
}

// Chebyshev T_n(x) has the n roots cos((2k−1)π/(2n)), all irrational for n = 9 except 0.
TEST(RealRootsTest, Chebyshev) {
  Polynomial t0 = Polynomial::Constant(1), t1 = Polynomial::X();
  for (int n = 2; n <= 9; ++n) {
    Polynomial t2 = Polynomial::X() * t1 * Rational(2) - t0;
    t0 = t1;
    t1 = t2;
  }
  StatusOr<std::vector<AlgebraicNumber>> roots = IsolateRealRoots(t1);
  ASSERT_TRUE(roots.ok());
  ASSERT_EQ(roots->size(), 9u);
  for (int k = 1; k <= 9; ++k) {
    double expected = std::cos((2 * (10 - k) - 1) * M_PI / 18);  // ascending order
    EXPECT_NEAR((*roots)[static_cast<std::size_t>(k - 1)].ToDouble(), expected, 1e-15) << k;
  }
}

TEST(RealRootsTest, PositiveRootSetMergesAndSamples) {
  // x² − 2 and x⁴ − 4 share √2 (and −√2, not positive); x − 1 adds 1; x + 3 adds nothing.
  std::vector<Polynomial> in = {Polynomial({-2, 0, 1}), Polynomial({-4, 0, 0, 0, 1}), Polynomial({-1, 1}),
                                Polynomial({3, 1}), Polynomial(), Polynomial({5})};
  StatusOr<PositiveRootSet> set = IsolatePositiveRoots(in);
  ASSERT_TRUE(set.ok());
  ASSERT_EQ(set->roots.size(), 2u);
  EXPECT_EQ(set->vanishing[0], std::vector<int>({2}));
  EXPECT_EQ(set->vanishing[1], std::vector<int>({0, 1}));
  EXPECT_NEAR(set->roots[1].ToDouble(), std::sqrt(2.0), 1e-15);
  ASSERT_EQ(set->gap_samples.size(), 3u);
  EXPECT_GT(set->gap_samples[0], 0);
  EXPECT_LT(set->gap_samples[0], 1);
  EXPECT_GT(set->gap_samples[1], 1);
  EXPECT_LT(set->gap_samples[1] * set->gap_samples[1], 2);
  EXPECT_GT(set->gap_samples[2] * set->gap_samples[2], 2);
}

// The merged positive roots against an independent route: every input isolated on its own over
// the whole real line (the kernel's own square-free factorisation, no sign-variation shortcut),
// filtered to x > 0 by exact comparison. Inputs are random products of linear and quadratic
// factors — shared between inputs, repeated, with one sign variation or several — so that the
// single-root shortcut, the kernel path, equal roots across inputs and rational roots all occur.
TEST(RealRootsTest, PositiveRootSetAgreesWithSeparateIsolation) {
  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> small(-9, 9), count(1, 3), pick(0, 5);
  const auto factor = [&]() {
    if (pick(rng) < 3) {  // q·x − p
      int q = std::uniform_int_distribution<int>(1, 4)(rng);
      return Polynomial({small(rng), q});
    }
    return Polynomial({small(rng), small(rng), std::uniform_int_distribution<int>(1, 3)(rng)});
  };
  int shortcut_like = 0, total_roots = 0, rational_roots = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Polynomial> pool;
    for (int k = 0; k < 4; ++k) pool.push_back(factor());
    std::vector<Polynomial> in;
    const int inputs = count(rng) + 1;
    for (int i = 0; i < inputs; ++i) {
      Polynomial p = Polynomial::Constant(std::uniform_int_distribution<int>(1, 5)(rng));
      const int factors = count(rng);
      for (int k = 0; k < factors; ++k) p *= pool[static_cast<std::size_t>(pick(rng) % 4)];
      in.push_back(p);
    }
    StatusOr<PositiveRootSet> set = IsolatePositiveRoots(in);
    ASSERT_TRUE(set.ok()) << trial;
    std::vector<AlgebraicNumber> expected;
    for (const auto& p : in) {
      if (p.degree() < 1) continue;
      StatusOr<std::vector<AlgebraicNumber>> all = IsolateRealRoots(p);
      ASSERT_TRUE(all.ok());
      int positive = 0;
      for (const auto& r : *all) {
        if (Compare(r, AlgebraicNumber(Rational(0))) <= 0) continue;
        ++positive;
        bool seen = false;
        for (const auto& e : expected) seen = seen || Compare(e, r) == 0;
        if (!seen) expected.push_back(r);
      }
      int changes = 0, last = 0;
      for (const auto& c : p.coefficients()) {
        if (sgn(c) != 0 && last != 0 && sgn(c) != last) ++changes;
        if (sgn(c) != 0) last = sgn(c);
      }
      if (changes == 1 && positive == 1) ++shortcut_like;
    }
    ASSERT_EQ(set->roots.size(), expected.size()) << trial;
    ASSERT_EQ(set->vanishing.size(), set->roots.size());
    ASSERT_EQ(set->gap_samples.size(), set->roots.size() + 1);
    for (std::size_t k = 0; k < set->roots.size(); ++k) {
      const AlgebraicNumber& r = set->roots[k];
      ++total_roots;
      if (r.is_rational()) ++rational_roots;
      if (k > 0) {
        EXPECT_EQ(Compare(set->roots[k - 1], r), -1) << trial;
      }
      bool listed = false;
      for (const auto& e : expected) listed = listed || Compare(e, r) == 0;
      EXPECT_TRUE(listed) << trial;
      std::vector<int> vanishing;
      for (std::size_t i = 0; i < in.size(); ++i) {
        if (!in[i].is_zero() && SignAt(in[i], r) == 0) vanishing.push_back(static_cast<int>(i));
      }
      EXPECT_EQ(set->vanishing[k], vanishing) << trial;
      const AlgebraicNumber below(set->gap_samples[k]), above(set->gap_samples[k + 1]);
      EXPECT_EQ(Compare(below, r), -1) << trial;
      EXPECT_EQ(Compare(above, r), 1) << trial;
    }
    EXPECT_GT(set->gap_samples[0], 0);
  }
  // The mix really exercised both paths and rational roots.
  EXPECT_GT(shortcut_like, 50);
  EXPECT_GT(total_roots, 300);
  EXPECT_GT(rational_roots, 100);
}

// Square-free polynomials of degree 3–6 with several sign variations, whose positive roots are
// counted and parted by the Sturm sequence (or handed to Descartes' method when bisection cannot
// part them): against every root isolated on the whole line (IsolateRealRoots: both half-lines
// by Descartes' method), and each is a root (SignAt). The families are the hard ones for a
// bisection: two positive roots 2^-k apart (k up to 80: the 64-bisection cap is hit and
// Descartes' method takes over), a root exactly at a power of two (a bisection point), a positive pair of
// complex roots close to the axis (no positive root; the count must say 0), and random
// integer coefficients.
TEST(RealRootsTest, SeveralSignVariationsAgreeWithWholeLineIsolation) {
  std::mt19937 rng(1212);
  std::uniform_int_distribution<int> coefficient(-30, 30);
  std::vector<Polynomial> cases;
  for (int k : {2, 10, 30, 50, 63, 70, 80}) {
    const Rational close = 1 + Rational(1) / Rational(Integer(1) << k);
    // (x − 3)(x − 3·close)(x + 2): signs + − + − … two positive roots 3·2^-k apart.
    cases.push_back(Polynomial({-3, 1}) * Polynomial({-3 * close, 1}) * Polynomial({2, 1}));
    // The same pair with a complex pair beside it (degree 5).
    cases.push_back(Polynomial({-3, 1}) * Polynomial({-3 * close, 1}) * Polynomial({5, -2, 1}) * Polynomial({1, 1}));
    // x² − 2x + 1 + 2^-k has roots 1 ± i·2^(-k/2): no real root, however close to the axis.
    cases.push_back(Polynomial({1 + Rational(1) / Rational(Integer(1) << k), -2, 1}) * Polynomial({7, 1}));
    cases.push_back(Polynomial({1 + Rational(1) / Rational(Integer(1) << k), -2, 1}) * Polynomial({-1, 0, 1}) * Polynomial({4, 1}));
  }
  cases.push_back(Polynomial({-1, 1}) * Polynomial({-4, 1}) * Polynomial({1, 1}));               // roots at 1 and 4
  cases.push_back(Polynomial({-8, 1}) * Polynomial({-1, 4}) * Polynomial({-5, 1}) * Polynomial({3, 1}));  // 1/4, 5, 8
  cases.push_back(Polynomial({-2, 0, 1}) * Polynomial({-3, 0, 1}) * Polynomial({1, 1}));         // √2, √3
  cases.push_back(Polynomial({-1, 0, 0, 0, 0, 1000000}) * Polynomial({-1000, 1}));                 // 10^-1.2 and 1000
  for (int trial = 0; trial < 400; ++trial) {
    const int degree = std::uniform_int_distribution<int>(3, 6)(rng);
    std::vector<Rational> c;
    for (int i = 0; i <= degree; ++i) c.emplace_back(coefficient(rng));
    if (c.front() == 0) c.front() = 1;
    if (c.back() == 0) c.back() = 1;
    cases.emplace_back(std::move(c));
  }
  int with_roots = 0, several = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Polynomial& p = cases[i];
    StatusOr<PositiveRootSet> set = IsolatePositiveRoots({p});
    ASSERT_TRUE(set.ok()) << i;
    StatusOr<std::vector<AlgebraicNumber>> all = IsolateRealRoots(p);
    ASSERT_TRUE(all.ok()) << i;
    std::vector<AlgebraicNumber> expected;
    for (const auto& r : *all) {
      if (Compare(r, AlgebraicNumber(Rational(0))) > 0) expected.push_back(r);
    }
    ASSERT_EQ(set->roots.size(), expected.size()) << "case " << i << ": " << p.ToString();
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_EQ(Compare(set->roots[k], expected[k]), 0) << "case " << i << " root " << k;
      EXPECT_EQ(SignAt(p, set->roots[k]), 0) << "case " << i << " root " << k;
    }
    with_roots += expected.empty() ? 0 : 1;
    several += expected.size() >= 2 ? 1 : 0;
  }
  EXPECT_GT(with_roots, 200);
  EXPECT_GT(several, 60);
}

// CountRealRootsIn (distinct roots in a closed interval, by the integer Sturm sequence of the
// square-free part): by hand — roots at both ends, a repeated root, a complex pair — and
// against CGAL's whole-line isolation on random polynomials and intervals.
TEST(RealRootsTest, CountRealRootsInAgreesWithIsolation) {
  const Polynomial p = Polynomial({-1, 1}) * Polynomial({-1, 1}) * Polynomial({-2, 1}) * Polynomial({1, 0, 1});
  EXPECT_EQ(CountRealRootsIn(p, 1, 2), 2);
  EXPECT_EQ(CountRealRootsIn(p, 0, 1), 1);
  EXPECT_EQ(CountRealRootsIn(p, MakeRational(3, 2), 3), 1);
  EXPECT_EQ(CountRealRootsIn(p, 3, 4), 0);
  EXPECT_EQ(CountRealRootsIn(p, 1, 1), 1);
  EXPECT_EQ(CountRealRootsIn(Polynomial({5}), 0, 1), 0);
  std::mt19937 rng(4242);
  std::uniform_int_distribution<int> coefficient(-12, 12), end(-8, 8);
  for (int trial = 0; trial < 300; ++trial) {
    Polynomial q = Polynomial::Constant(1);
    const int factors = 1 + trial % 4;
    for (int k = 0; k < factors; ++k) {
      q *= trial % 3 == 0 ? Polynomial({coefficient(rng), 1 + trial % 2})
                          : Polynomial({coefficient(rng), coefficient(rng), 1 + trial % 3});
    }
    if (q.is_zero() || q.degree() < 1) continue;
    Rational a = MakeRational(end(rng), 2), b = MakeRational(end(rng), 2);
    if (b < a) std::swap(a, b);
    StatusOr<std::vector<AlgebraicNumber>> roots = IsolateRealRoots(q);
    ASSERT_TRUE(roots.ok());
    int expected = 0;
    for (const auto& r : *roots) {
      if (Compare(r, AlgebraicNumber(a)) >= 0 && Compare(r, AlgebraicNumber(b)) <= 0) ++expected;
    }
    EXPECT_EQ(CountRealRootsIn(q, a, b), expected) << "trial " << trial << ": " << q.ToString() << " on [" << a << ", " << b << "]";
  }
}

// Products of factors whose roots are known by construction — q·x − p with q up to 8 (so that
// dyadic roots such as 3/4 fall exactly on bisection points of Descartes' method), x² − c with c
// not a square (±√c) and x² + c (none) — of degree 7 to 24: the positive roots are exactly those
// of the factors (rational ones come back rational), IsolateRealRoots adds the negative ones and
// 0 (x as a factor), and a repeated factor changes nothing.
TEST(RealRootsTest, DescartesFindsRootsKnownByConstruction) {
  std::mt19937 rng(777);
  std::uniform_int_distribution<int> numerator(-12, 12), denominator(1, 8), square(2, 30), count(3, 8);
  int checked = 0;
  for (int trial = 0; trial < 120; ++trial) {
    Polynomial p = Polynomial::Constant(1);
    std::vector<AlgebraicNumber> roots;  // every real root, each once
    const auto known = [&roots](const AlgebraicNumber& x) {
      for (const auto& r : roots) {
        if (Compare(r, x) == 0) return true;
      }
      return false;
    };
    const int factors = count(rng);
    for (int k = 0; k < factors; ++k) {
      const int kind = static_cast<int>(rng() % 3);
      if (kind == 0) {
        const Rational r = MakeRational(numerator(rng), denominator(rng));
        p *= Polynomial({-r.get_num(), r.get_den()});
        if (!known(AlgebraicNumber(r))) roots.emplace_back(r);
      } else {
        int c = square(rng);
        if (static_cast<int>(std::sqrt(c)) * static_cast<int>(std::sqrt(c)) == c) ++c;
        p *= Polynomial({kind == 1 ? -c : c, 0, 1});
        if (kind == 2) continue;
        for (int sign : {-1, 1}) {  // ±√c, isolated by hand in (1, c) or (−c, −1)
          const AlgebraicNumber x(Polynomial({-c, 0, 1}), sign > 0 ? Rational(1) : Rational(-c), sign > 0 ? Rational(c) : Rational(-1));
          if (!known(x)) roots.push_back(x);
        }
      }
    }
    if (trial % 5 == 0) p *= Polynomial({Rational(0), Rational(1)});  // x: a root at 0
    if (trial % 5 == 0 && !known(AlgebraicNumber(Rational(0)))) roots.emplace_back(Rational(0));
    if (trial % 7 == 0) p *= p;                                        // every root twice
    if (p.degree() < 7) p *= Polynomial({5, 0, 0, 0, 0, 0, 1});        // x⁶ + 5: no real root
    std::sort(roots.begin(), roots.end(), [](const AlgebraicNumber& a, const AlgebraicNumber& b) { return Compare(a, b) < 0; });
    StatusOr<std::vector<AlgebraicNumber>> all = IsolateRealRoots(p);
    ASSERT_TRUE(all.ok()) << all.status().message();
    ASSERT_EQ(all->size(), roots.size()) << trial << ": " << p.ToString();
    std::vector<AlgebraicNumber> positive;
    for (std::size_t k = 0; k < roots.size(); ++k) {
      EXPECT_EQ(Compare((*all)[k], roots[k]), 0) << trial << " root " << k;
      EXPECT_EQ((*all)[k].is_rational(), roots[k].is_rational()) << trial << " root " << k;
      if (Compare(roots[k], AlgebraicNumber(Rational(0))) > 0) positive.push_back(roots[k]);
      ++checked;
    }
    StatusOr<PositiveRootSet> set = IsolatePositiveRoots({p});
    ASSERT_TRUE(set.ok());
    ASSERT_EQ(set->roots.size(), positive.size()) << trial << ": " << p.ToString();
    for (std::size_t k = 0; k < positive.size(); ++k) EXPECT_EQ(Compare(set->roots[k], positive[k]), 0) << trial;
  }
  EXPECT_GT(checked, 400);
}

// Equal numbers from different defining polynomials compare equal (√2 of x² − 2, of
// (x² − 2)(x − 3) and of (x² − 2)(x² − 3), with overlapping intervals); distinct ones whose
// intervals overlap are parted (√2 against √(2 + 10⁻²⁰)); rationals against √2 by one sign.
TEST(RealRootsTest, CompareDecidesEqualityAcrossPolynomials) {
  const Polynomial x2m2({-2, 0, 1});
  const AlgebraicNumber a(x2m2, 1, 2);
  const AlgebraicNumber b(x2m2 * Polynomial({-3, 1}), 1, 2);
  const AlgebraicNumber c(x2m2 * Polynomial({-3, 0, 1}), MakeRational(7, 5), MakeRational(3, 2));
  EXPECT_EQ(Compare(a, b), 0);
  EXPECT_EQ(Compare(b, c), 0);
  const Rational tiny = Rational(1) / Rational(Integer("100000000000000000000"));
  const AlgebraicNumber near(Polynomial({-2 - tiny, 0, 1}), 1, 2);  // √(2 + 10⁻²⁰) > √2
  EXPECT_EQ(Compare(a, near), -1);
  EXPECT_EQ(Compare(near, b), 1);
  const AlgebraicNumber sqrt3(Polynomial({-3, 0, 1}), 1, 2);
  EXPECT_EQ(Compare(c, sqrt3), -1);
  EXPECT_EQ(Compare(a, AlgebraicNumber(MakeRational(99, 70))), -1);   // 99/70 = 1.41428… > √2
  EXPECT_EQ(Compare(AlgebraicNumber(MakeRational(140, 99)), a), -1);  // 140/99 = 1.41414… < √2
  EXPECT_EQ(Compare(a, AlgebraicNumber(MakeRational(3, 2))), -1);
  StatusOr<int> cancelled = Compare(a, near, Deadline::In(std::chrono::milliseconds(0)));
  EXPECT_EQ(cancelled.status().code(), StatusCode::kDeadlineExceeded);  // would need refinement
}

// The sign of a polynomial at √2: 0 when it has √2 as a root, else that of its value —
// x − 1.414 (+), x³ − 3 (2√2 − 3 < 0), x² − 2 − 10⁻³⁰ (−10⁻³⁰).
TEST(RealRootsTest, SignAtAnIrrationalNumber) {
  const AlgebraicNumber root2(Polynomial({-2, 0, 1}), 1, 2);
  EXPECT_EQ(SignAt(Polynomial({-2, 0, 1}) * Polynomial({5, 1}), root2), 0);
  EXPECT_EQ(SignAt(Polynomial({MakeRational(-1414, 1000), 1}), root2), 1);
  EXPECT_EQ(SignAt(Polynomial({-3, 0, 0, 1}), root2), -1);
  EXPECT_EQ(SignAt(Polynomial({-3, 0, 0, 1}) * Rational(-1), root2), 1);
  const Rational tiny = Rational(1) / Rational(Integer("1000000000000000000000000000000"));
  EXPECT_EQ(SignAt(Polynomial({-2 - tiny, 0, 1}), root2), -1);
  EXPECT_EQ(SignAt(Polynomial::Constant(-4), root2), -1);
}

// x²⁰⁰ − 2(1000x − 1)² has two positive roots about 10⁻³⁰⁰ apart, so Descartes' method bisects
// hundreds of times with numbers of hundreds of thousands of bits: minutes. A 50 ms deadline, or
// a client that leaves after 50 ms, stops it within the slack.
TEST(RealRootsTest, IsolationStopsAtTheDeadline) {
  const Polynomial hard = Polynomial::Monomial(1, 200) - Polynomial({-1, 1000}) * Polynomial({-1, 1000}) * Rational(2);
  auto start = std::chrono::steady_clock::now();
  StatusOr<PositiveRootSet> r = IsolatePositiveRoots({hard}, nullptr, Deadline::In(std::chrono::milliseconds(50)));
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_LT(testing::MillisecondsSince(start), 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));

  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  std::thread client([cancelled] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancelled->store(true);
  });
  start = std::chrono::steady_clock::now();
  StatusOr<std::vector<AlgebraicNumber>> all =
      IsolateRealRoots(hard, Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled));
  const double ms = testing::MillisecondsSince(start);
  client.join();
  EXPECT_EQ(all.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(all.status().message().find("client went away"), std::string::npos) << all.status().message();
  EXPECT_LT(ms, 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

// A refinement stopped by the deadline leaves a valid, narrower isolating interval.
TEST(AlgebraicNumberTest, RefinementUnderADeadline) {
  AlgebraicNumber x(Polynomial({-2, 0, 1}), 1, 2);
  EXPECT_EQ(x.RefineToWidth(Rational(1, 1000000), Deadline::In(std::chrono::milliseconds(0))).code(),
            StatusCode::kDeadlineExceeded);
  EXPECT_EQ(Compare(x, AlgebraicNumber(Polynomial({-2, 0, 1}), 1, 2)), 0);
  EXPECT_TRUE(x.RefineToWidth(Rational(1, 1000000), Deadline::In(std::chrono::hours(1))).ok());
  EXPECT_LE(x.upper() - x.lower(), Rational(1, 1000000));
  EXPECT_LT(x.lower() * x.lower(), 2);
  EXPECT_GT(x.upper() * x.upper(), 2);
}

// Roots with small denominators come back rational (exact forms), whichever path found them:
// 3x − 1 inside a cubic with one positive root, and 2/5 as a double root with x² + 1.
TEST(RealRootsTest, RationalRootsAreRecognised) {
  const Polynomial cubic = Polynomial({-1, 3}) * Polynomial({2, 1}) * Polynomial({3, 1});  // one sign variation
  const Polynomial square = Polynomial({-2, 5}) * Polynomial({-2, 5}) * Polynomial({1, 0, 1});
  StatusOr<PositiveRootSet> set = IsolatePositiveRoots({cubic, square});
  ASSERT_TRUE(set.ok());
  ASSERT_EQ(set->roots.size(), 2u);
  EXPECT_TRUE(set->roots[0].is_rational());
  EXPECT_EQ(set->roots[0].lower(), MakeRational(1, 3));
  EXPECT_TRUE(set->roots[1].is_rational());
  EXPECT_EQ(set->roots[1].lower(), MakeRational(2, 5));
}

// From integer coefficients: content and sign are normalised (−4 + 2x² becomes x² − 2), and a
// root at an endpoint gives the rational number.
TEST(AlgebraicNumberTest, FromIntegerPolynomial) {
  const AlgebraicNumber sqrt2 = AlgebraicNumber::FromIntegerPolynomial({4, 0, -2}, 1, 2);
  EXPECT_FALSE(sqrt2.is_rational());
  EXPECT_EQ(sqrt2.defining_polynomial(), Polynomial({-2, 0, 1}));
  EXPECT_EQ(sqrt2.ToDecimal(12), "1.414213562373");
  const AlgebraicNumber two = AlgebraicNumber::FromIntegerPolynomial({-4, 0, 1}, 2, 3);
  EXPECT_TRUE(two.is_rational());
  EXPECT_EQ(two.lower(), 2);
  const AlgebraicNumber also_two = AlgebraicNumber::FromIntegerPolynomial({-4, 0, 1}, 1, 2);
  EXPECT_TRUE(also_two.is_rational());
  EXPECT_EQ(also_two.upper(), 2);
}

// RecogniseRational: −1/3 and 2/7 as roots of products with x² − 2 become rationals once the
// interval is narrow; √2 stays irrational; a candidate outside a wide interval changes nothing.
TEST(AlgebraicNumberTest, RecogniseRational) {
  const Polynomial p = Polynomial({1, 3}) * Polynomial({-2, 7}) * Polynomial({-2, 0, 1});  // roots −1/3, 2/7, ±√2
  const std::vector<Integer> a = PrimitiveIntegerCoefficients(p);
  AlgebraicNumber third = AlgebraicNumber::FromIntegerPolynomial(a, MakeRational(-7, 20), MakeRational(-3, 10));
  third.RecogniseRational();
  ASSERT_TRUE(third.is_rational());
  EXPECT_EQ(third.lower(), MakeRational(-1, 3));
  AlgebraicNumber two_sevenths = AlgebraicNumber::FromIntegerPolynomial(a, MakeRational(1, 4), MakeRational(3, 10));
  two_sevenths.RecogniseRational();
  ASSERT_TRUE(two_sevenths.is_rational());
  EXPECT_EQ(two_sevenths.lower(), MakeRational(2, 7));
  AlgebraicNumber sqrt2 = AlgebraicNumber::FromIntegerPolynomial(a, MakeRational(141, 100), MakeRational(142, 100));
  sqrt2.RecogniseRational();
  EXPECT_FALSE(sqrt2.is_rational());
  // (0, 1) holds only 2/7, but the rounded middle (a_n·1/2 over a_n) is 1/2, not a root: unchanged.
  AlgebraicNumber wide = AlgebraicNumber::FromIntegerPolynomial(a, 0, 1);
  wide.RecogniseRational();
  EXPECT_FALSE(wide.is_rational());
  wide.RefineToWidth(MakeRational(1, 1000));
  wide.RecogniseRational();
  ASSERT_TRUE(wide.is_rational());
  EXPECT_EQ(wide.lower(), MakeRational(2, 7));
}

// Refinement of negative and positive irrational roots to 2^-120: the width is reached and the
// interval still brackets the root (certified Newton on dyadic points either side of zero).
TEST(AlgebraicNumberTest, RefinesBothSignsToNarrowWidths) {
  const Rational width = MakeRational(1, Integer(1) << 120);
  for (int sign : {-1, 1}) {
    AlgebraicNumber r = sign < 0 ? AlgebraicNumber::FromIntegerPolynomial({-3, 0, 1}, -2, -1)
                                 : AlgebraicNumber::FromIntegerPolynomial({-3, 0, 1}, 1, 2);
    r.RefineToWidth(width);
    ASSERT_FALSE(r.is_rational());
    EXPECT_LE(r.upper() - r.lower(), width) << sign;
    // x² − 3 changes sign across the interval: the lower end is below √3 in magnitude or above it.
    const Rational lo2 = r.lower() * r.lower() - 3, hi2 = r.upper() * r.upper() - 3;
    EXPECT_LT(sgn(lo2) * sgn(hi2), 0) << sign;
    EXPECT_EQ(r.ToDecimal(20), sign < 0 ? "-1.73205080756887729353" : "1.73205080756887729353");
  }
}

TEST(AlgebraicNumberTest, CompareSignAndDecimals) {
  StatusOr<std::vector<AlgebraicNumber>> r = IsolateRealRoots(Polynomial({-2, 0, 1}));
  ASSERT_TRUE(r.ok());
  const AlgebraicNumber& sqrt2 = (*r)[1];
  EXPECT_FALSE(sqrt2.is_rational());
  EXPECT_EQ(Compare(sqrt2, AlgebraicNumber(MakeRational(1414, 1000))), 1);
  EXPECT_EQ(Compare(sqrt2, AlgebraicNumber(MakeRational(1415, 1000))), -1);
  EXPECT_EQ(Compare((*r)[0], sqrt2), -1);
  EXPECT_EQ(SignAt(Polynomial({-2, 0, 1}), sqrt2), 0);
  EXPECT_EQ(SignAt(Polynomial({-1, 1}), sqrt2), 1);
  EXPECT_EQ(SignAt(Polynomial({1, -1}), sqrt2), -1);              // 1 − x < 0 at √2: the sign is kept
  EXPECT_EQ(SignAt(Polynomial({0, 0, Rational(-1, 2)}), sqrt2), -1);
  EXPECT_EQ(sqrt2.ToDecimal(30), "1.414213562373095048801688724210");
  auto [lo, hi] = sqrt2.DecimalInterval(10);
  EXPECT_EQ(lo, "1.4142135623");
  EXPECT_EQ(hi, "1.4142135624");
  EXPECT_EQ(sqrt2.ToDouble(), std::sqrt(2.0));
  AlgebraicNumber third(Rational(1, 3));
  EXPECT_TRUE(third.is_rational());
  EXPECT_EQ(third.defining_polynomial(), Polynomial({-1, 3}));
}

}  // namespace
}  // namespace dob
