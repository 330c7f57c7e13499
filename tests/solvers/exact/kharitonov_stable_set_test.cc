// The exact Kharitonov stable set on families built directly: split points, isolated unstable
// bandwidths, and a property test against brute-force vertex enumeration (an independent
// method: for an interval family the Kharitonov polynomials are among the box's vertices, so
// "every vertex Hurwitz" is equivalent to robust stability).
#include "solvers/exact/kharitonov_stable_set.h"

#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "polynomial/hurwitz.h"
#include "polynomial/real_roots.h"
#include "tests/deadline_bounds.h"

namespace dob {
namespace {

namespace fv = family_variable;

// Family from coefficient polynomials c_k(g) + m_k(g)·q_k (ascending in s); q_k absent when m_k is zero.
PolynomialFamily IntervalFamily(const std::vector<Polynomial>& c, const std::vector<Polynomial>& m,
                                const std::vector<std::pair<Rational, Rational>>& boxes) {
  PolynomialFamily f;
  int next = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!m[k].is_zero()) f.parameters.push_back({"q" + std::to_string(k), "", boxes[k].first, boxes[k].second});
  }
  const int vars = f.num_variables();
  for (std::size_t k = 0; k < c.size(); ++k) {
    MultiPolynomial coefficient = MultiPolynomial::FromUnivariate(vars, fv::kG0, c[k]);
    if (!m[k].is_zero()) {
      coefficient += MultiPolynomial::FromUnivariate(vars, fv::kG0, m[k]) *
                     MultiPolynomial::Variable(vars, fv::kFirstParameter + next++);
    }
    f.coefficients.push_back(coefficient);
  }
  return f;
}

KharitonovStableSetResult Solve(const PolynomialFamily& f) {
  StatusOr<KharitonovStableSetResult> r = KharitonovStableSet(f, Deadline::Never());
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? *r : KharitonovStableSetResult{};
}

// s² + (g − 1)·q·s + 1, q ∈ [1, 2]: the multiplier changes sign at g = 1 (a split of the g axis);
// stable iff g > 1.
TEST(KharitonovStableSetTest, MultiplierSignChangeSplitsTheAxis) {
  PolynomialFamily f = IntervalFamily({Polynomial({1}), Polynomial(), Polynomial({1})},
                                      {Polynomial(), Polynomial({-1, 1}), Polynomial()}, {{0, 0}, {1, 2}, {0, 0}});
  KharitonovStableSetResult r = Solve(f);
  EXPECT_EQ(r.pieces, 2);
  ASSERT_EQ(r.set.intervals.size(), 1u);
  EXPECT_EQ(Compare(r.set.intervals[0].from.value, AlgebraicNumber(Rational(1))), 0);
  EXPECT_FALSE(r.set.intervals[0].to.has_value());
}

// s² + (g − 1)²·s + 1: Δ1 = (g − 1)² touches zero at g = 1 without changing sign. The point g = 1
// is unstable on its own: the set is (0, 1) ∪ (1, ∞) and g_lower = 1.
TEST(KharitonovStableSetTest, IsolatedUnstableBandwidthSplitsTheSet) {
  PolynomialFamily f = IntervalFamily({Polynomial({1}), Polynomial({1, -2, 1}), Polynomial({1})},
                                      {Polynomial(), Polynomial(), Polynomial()}, {{0, 0}, {0, 0}, {0, 0}});
  KharitonovStableSetResult r = Solve(f);
  ASSERT_EQ(r.set.intervals.size(), 2u);
  EXPECT_EQ(Compare(r.set.intervals[0].to->value, AlgebraicNumber(Rational(1))), 0);
  EXPECT_EQ(Compare(r.set.intervals[1].from.value, AlgebraicNumber(Rational(1))), 0);
  EXPECT_EQ(r.set.LowerBound()->value.lower(), 1);
  EXPECT_FALSE(r.set.Contains(1));
  EXPECT_TRUE(r.set.Contains(Rational(99, 100)));
}

bool AllVerticesHurwitz(const PolynomialFamily& f, const Rational& g) {
  const std::size_t m = f.parameters.size();
  for (std::size_t mask = 0; mask < (std::size_t{1} << m); ++mask) {
    std::vector<Rational> q;
    for (std::size_t j = 0; j < m; ++j) q.push_back((mask >> j) & 1 ? f.parameters[j].hi : f.parameters[j].lo);
    if (!IsHurwitz(MemberAt(f, g, q))) return false;
  }
  return true;
}

// Random interval families of degree 2..4 whose coefficients are linear in g with multipliers
// that may change sign: the exact set agrees with vertex enumeration at many rational g0.
TEST(KharitonovStableSetTest, AgreesWithVertexEnumerationOnRandomFamilies) {
  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> small(-3, 6), deg(2, 4), coin(0, 2);
  int compared = 0, stable_seen = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int n = deg(rng);
    std::vector<Polynomial> c, m;
    std::vector<std::pair<Rational, Rational>> boxes;
    for (int k = 0; k <= n; ++k) {
      c.push_back(Polynomial({Rational(small(rng) + 4), MakeRational(small(rng) + 3, 2)}));
      m.push_back(coin(rng) == 0 ? Polynomial() : Polynomial({MakeRational(small(rng), 2), MakeRational(small(rng), 3)}));
      Rational lo = MakeRational(small(rng), 4);
      boxes.push_back({lo, lo + MakeRational(coin(rng) + 1, 3)});
    }
    if (c.back().is_zero()) continue;
    PolynomialFamily f = IntervalFamily(c, m, boxes);
    KharitonovStableSetResult r = Solve(f);
    for (int i = 1; i <= 40; ++i) {
      Rational g = MakeRational(i * i, 16);  // 1/16 .. 100
      bool expected = AllVerticesHurwitz(f, g);
      EXPECT_EQ(r.set.Contains(g), expected) << "trial " << trial << " g0 = " << g.get_str();
      ++compared;
      stable_seen += expected ? 1 : 0;
    }
  }
  EXPECT_GT(compared, 4000);
  EXPECT_GT(stable_seen, 200);  // the property is exercised on both verdicts
}

// The family without its free range: c_k = C(30,k)·(g+1)^(30−k) + g²·(k mod 3), q_k on the
// 12 lowest coefficients. Its four Δ_29 are seconds each, looked at between nodes and pivot steps:
// a 100 ms deadline holds within the slack (the old check came after all four).
TEST(KharitonovStableSetTest, DeadlineHoldsInsideTheHurwitzDeterminants) {
  std::vector<Polynomial> c, m;
  std::vector<std::pair<Rational, Rational>> boxes;
  for (int k = 0; k <= 30; ++k) {
    Integer b;
    mpz_bin_uiui(b.get_mpz_t(), 30, static_cast<unsigned long>(k));
    c.push_back(Power(Polynomial({1, 1}), 30 - k) * Rational(b) + Polynomial({0, 0, k % 3}));
    m.push_back(k < 12 ? Polynomial::Constant(1) : Polynomial());
    boxes.emplace_back(Rational(-1, 10), Rational(1, 10));
  }
  const PolynomialFamily f = IntervalFamily(c, m, boxes);
  const auto start = std::chrono::steady_clock::now();
  StatusOr<KharitonovStableSetResult> r = KharitonovStableSet(f, Deadline::In(std::chrono::milliseconds(100)));
  const double ms = testing::MillisecondsSince(start);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_LT(ms, 100.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

}  // namespace
}  // namespace dob
