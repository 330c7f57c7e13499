// The exact Edge-theorem stable set, checked against independent derivations: the defining
// polynomials of docs/ARCHITECTURE.md §7 (bisection in long double), exact Hurwitz tests of vertices and of
// sampled edge members at bandwidths just below and above each bound, and hand-made families.
#include "solvers/exact/edge_stable_set.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "core/loop.h"
#include "polynomial/hurwitz.h"
#include "polynomial/real_roots.h"
#include "solvers/analyze.h"
#include "solvers/exact/kharitonov_stable_set.h"
#include "tests/core/test_problems.h"
#include "tests/deadline_bounds.h"
#include "tests/solvers/family_builder.h"
#include "tests/solvers/test_support.h"
#include "tests/solvers/reference.h"

namespace dob {
namespace {

using testing::Exact;
using testing::Range;

// Every parameter at a bound (bit j: upper), or parameter `varying` at lo + κ(hi − lo).
std::vector<Rational> Point(const PolynomialFamily& f, unsigned corner, int varying = -1, const Rational& kappa = 0) {
  std::vector<Rational> q;
  for (std::size_t j = 0; j < f.parameters.size(); ++j) {
    const UncertainParameter& p = f.parameters[j];
    if (static_cast<int>(j) == varying) {
      q.push_back(p.lo + kappa * (p.hi - p.lo));
    } else {
      q.push_back((corner >> j) & 1u ? p.hi : p.lo);
    }
  }
  return q;
}

bool AllVerticesHurwitz(const PolynomialFamily& f, const Rational& g) {
  for (unsigned c = 0; c < (1u << f.parameters.size()); ++c) {
    if (!IsHurwitz(MemberAt(f, g, Point(f, c)))) return false;
  }
  return true;
}

// Samples every edge at κ = i/steps; true if some sampled member is not Hurwitz.
bool SomeSampledEdgeMemberUnstable(const PolynomialFamily& f, const Rational& g, int steps) {
  const int m = static_cast<int>(f.parameters.size());
  for (int j = 0; j < m; ++j) {
    for (unsigned c = 0; c < (1u << m); ++c) {
      if ((c >> j) & 1u) continue;
      for (int i = 0; i <= steps; ++i) {
        if (!IsHurwitz(MemberAt(f, g, Point(f, c, j, MakeRational(i, steps))))) return true;
      }
    }
  }
  return false;
}

Rational Near(double x, double relative) { return Rational(x * (1 + relative)); }

using testing::AnalyzeOk;

// docs/ARCHITECTURE.md §7: outer bound = the only positive root of 397842g⁴ − 47612693g³ − 2923512497g²
// − 10987626990g − 9301059900 (the paper prints 166); inner = 2nd positive root of
// 464g³ + 31111g² − 3439710g + 1391175, inner set (0, 0.18384…) ∪ (58.594…, ∞)
// (../shared/reference/paper_cases.json).
TEST(EdgeStableSetPaperTest, AffineCaseAgainstDefiningPolynomials) {
  AnalysisResult r = AnalyzeOk(testing::PaperProblem(true));
  ASSERT_TRUE(r.inner.g_lower && r.outer.g_lower && r.g_lower);
  EXPECT_EQ(r.outer.found.method, Method::kEdge);
  EXPECT_TRUE(r.outer.found.exact);
  EXPECT_FALSE(r.outer.found.conservative);
  EXPECT_EQ(std::get<EdgeDetails>(r.outer.found.details).edges, 80);
  const double outer = testing::Bisect(
      [](long double g) {
        return testing::Horner({397842, -47612693, -2923512497.0L, -10987626990.0L, -9301059900.0L}, g);
      },
      100, 200);
  const double inner = testing::Bisect(
      [](long double g) { return testing::Horner({464, 31111, -3439710, 1391175}, g); }, 10, 100);
  EXPECT_NEAR(r.outer.g_lower->value.ToDouble(), outer, 1e-9 * outer);
  EXPECT_NEAR(r.inner.g_lower->value.ToDouble(), inner, 1e-9 * inner);
  EXPECT_NEAR(r.g_lower->value.ToDouble(), outer, 1e-9 * outer);
  ASSERT_EQ(r.inner.found.set.intervals.size(), 2u);
  // The small window's end, from ../shared/reference/paper_cases.json (set by another condition).
  EXPECT_NEAR(r.inner.found.set.intervals[0].to->value.ToDouble(), 0.1838436959069414, 1e-12);
  ASSERT_EQ(r.outer.found.set.intervals.size(), 1u);
  EXPECT_EQ(r.outer.g_lower->value.defining_polynomial(),
            Polynomial({Rational(Integer("-9301059900")), Rational(Integer("-10987626990")), Rational(Integer("-2923512497")),
                        -47612693, 397842}));
}

// Independently of the solver: just below each bound some vertex or sampled edge member is
// unstable; just above, every vertex and every sampled edge member is Hurwitz.
TEST(EdgeStableSetPaperTest, BoundsSeparateStableFromUnstableMembers) {
  DobLoops loops = BuildLoopFamilies(testing::PaperProblem(true));
  AnalysisResult r = AnalyzeOk(testing::PaperProblem(true));
  for (const auto* pair : {&loops.inner, &loops.outer}) {
    const PolynomialFamily& f = pair->reduced;
    const double bound = (pair == &loops.inner ? r.inner : r.outer).g_lower->value.ToDouble();
    const Rational below = Near(bound, -1e-6), above = Near(bound, 1e-6);
    EXPECT_TRUE(!AllVerticesHurwitz(f, below) || SomeSampledEdgeMemberUnstable(f, below, 40)) << bound;
    EXPECT_TRUE(AllVerticesHurwitz(f, above)) << bound;
    EXPECT_FALSE(SomeSampledEdgeMemberUnstable(f, above, 40)) << bound;
  }
}

// Kharitonov on the interval hull of the affine family is only sufficient: no finite bound for
// the paper (docs/ARCHITECTURE.md §7; the printed 925 is not reproduced).
TEST(EdgeStableSetPaperTest, KharitonovOnTheHullIsConservative) {
  AnalysisResult hull = AnalyzeOk(testing::PaperProblem(true), Method::kKharitonov);
  EXPECT_TRUE(hull.outer.found.conservative);
  EXPECT_FALSE(hull.outer.g_lower.has_value());
  EXPECT_FALSE(hull.g_lower.has_value());
}

// ... and so its empty answer decides nothing: "not decided", pointing at the Edge theorem, whose
// answer for the same problem is 165.18 (reference.h). Never "no bandwidth works".
TEST(EdgeStableSetPaperTest, TheHullsEmptyAnswerIsUndecided) {
  AnalysisOptions options;
  options.method = Method::kKharitonov;
  options.at_g0 = {Rational(5), Rational(170)};
  StatusOr<AnalysisResult> hull = Analyze(testing::PaperProblem(true), options);
  ASSERT_TRUE(hull.ok()) << hull.status().message();
  EXPECT_FALSE(hull->decided);
  EXPECT_NE(hull->undecided_reason.find("\"edge\""), std::string::npos) << hull->undecided_reason;
  EXPECT_EQ(hull->standing(), SetStanding::kSubset);
  EXPECT_EQ(hull->Summary().rfind("not decided", 0), 0u) << hull->Summary();
  EXPECT_EQ(hull->Summary().find("no bandwidth"), std::string::npos) << hull->Summary();
  for (const LoopAnalysis* l : {&hull->inner, &hull->outer}) {
    EXPECT_FALSE(l->decided);
    EXPECT_EQ(l->standing(), SetStanding::kSubset);
  }
  // g0 = 5 is below the true bound: a vertex shows it, so it is decided (false). g0 = 170 is above
  // it: truly stable, which the hull cannot show, so it is not decided (never "false").
  EXPECT_EQ(hull->at_g0[0].robustly_stable, false);
  EXPECT_TRUE(hull->at_g0[0].outer.witness.has_value());
  EXPECT_FALSE(hull->at_g0[1].robustly_stable.has_value());
  EXPECT_FALSE(hull->at_g0[1].outer.robustly_stable.has_value());

  const AnalysisResult edge = AnalyzeOk(testing::PaperProblem(true), Method::kEdge);
  EXPECT_TRUE(edge.decided);
  EXPECT_EQ(edge.standing(), SetStanding::kExact);
  ASSERT_TRUE(edge.g_lower.has_value());
  EXPECT_NEAR(edge.g_lower->value.ToDouble(), testing::PaperAffineOuterGLower(), 1e-9);
  EXPECT_EQ(edge.Summary().rfind("g_lower = 165.18", 0), 0u) << edge.Summary();
}

// p_a = s⁴ + 18s³ + 10s² + 3s + 1 and p_b = s⁴ + s³ + 19s² + s + 10 are both Hurwitz, but their
// midpoint is not: a one-parameter family p_a + q(p_b − p_a), q ∈ [0, 1], has stable vertices and
// an unstable edge. With no g0 in it, its stable set must be empty.
TEST(EdgeStableSetTest, StableVerticesUnstableEdge) {
  const std::vector<Rational> pa = {1, 3, 10, 18, 1}, pb = {10, 1, 19, 1, 1};
  ASSERT_TRUE(IsHurwitz(pa));
  ASSERT_TRUE(IsHurwitz(pb));
  std::vector<Rational> mid;
  for (std::size_t k = 0; k < pa.size(); ++k) mid.push_back((pa[k] + pb[k]) / 2);
  ASSERT_FALSE(IsHurwitz(mid));
  PolynomialFamily f;
  f.parameters.push_back({"q", "", 0, 1});
  const int vars = f.num_variables();
  for (std::size_t k = 0; k < pa.size(); ++k) {
    f.coefficients.push_back(MultiPolynomial::Constant(vars, pa[k]) +
                             MultiPolynomial::Variable(vars, family_variable::kFirstParameter) * Rational(pb[k] - pa[k]));
  }
  ASSERT_EQ(ClassifyStructure(f), FamilyStructure::kAffine);
  StatusOr<EdgeStableSetResult> r = EdgeStableSet(f, Deadline::Never());
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->set.empty());
  // With the parameter box shrunk to the two ends, the family is stable for every g0.
  f.parameters[0].hi = Rational(1, 100);
  r = EdgeStableSet(f, Deadline::Never());
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->set.intervals.size(), 1u);
  EXPECT_FALSE(r->set.intervals[0].to.has_value());
}

// A DOb design whose bound is set inside an edge (found by a search over random designs, then
// checked here independently): just below the bound every vertex is Hurwitz — a vertex-only test
// would accept that bandwidth — yet a member inside the limiting edge is not.
TEST(EdgeStableSetTest, BoundSetInsideAnEdgeNotAtAVertex) {
  DobProblem p = testing::EdgeInteriorDesign();
  AnalysisResult r = AnalyzeOk(p);
  ASSERT_TRUE(r.g_lower.has_value());
  ASSERT_FALSE(r.g_lower->conditions.empty());
  const BoundaryCondition& c = r.g_lower->conditions.front();
  EXPECT_EQ(c.source, BoundaryCondition::Source::kEdge);
  ASSERT_TRUE(c.kappa.has_value());
  EXPECT_GT(*c.kappa, 0.01);
  EXPECT_LT(*c.kappa, 0.99);
  const PolynomialFamily& f = BuildLoopFamilies(p).inner.reduced;
  const double bound = r.g_lower->value.ToDouble();
  const Rational below = Near(bound, -1e-4);
  EXPECT_TRUE(AllVerticesHurwitz(f, below));
  EXPECT_TRUE(SomeSampledEdgeMemberUnstable(f, below, 400));
  const Rational above = Near(bound, 1e-4);
  EXPECT_TRUE(AllVerticesHurwitz(f, above));
  EXPECT_FALSE(SomeSampledEdgeMemberUnstable(f, above, 400));
}

}  // namespace
}  // namespace dob

namespace dob {
namespace {

// A second-order DOb makes the known-numerator paper plant an affine family (docs/ARCHITECTURE.md §3). Its
// bound is checked like the paper's: members sampled just below and above it. The custom filter
// denominator [2] is the binomial (s + g0)²; [1] (s² + g0·s + g0²) is another filter.
TEST(EdgeStableSetTest, HigherOrderDobFilters) {
  for (const std::vector<Rational>& denominator : {std::vector<Rational>{}, std::vector<Rational>{2}, std::vector<Rational>{1}}) {
    DobProblem p = testing::PaperProblem();
    p.dob.order = 2;
    p.dob.denominator = denominator;
    AnalysisResult r = AnalyzeOk(p);
    ASSERT_TRUE(r.g_lower.has_value());
    EXPECT_EQ(r.outer.structure, FamilyStructure::kAffine);
    DobLoops loops = BuildLoopFamilies(p);
    for (const auto* loop : {&loops.inner, &loops.outer}) {
      const LoopAnalysis& a = loop == &loops.inner ? r.inner : r.outer;
      ASSERT_TRUE(a.g_lower.has_value());
      const double bound = a.g_lower->value.ToDouble();
      if (bound == 0) continue;
      EXPECT_TRUE(!AllVerticesHurwitz(loop->reduced, Near(bound, -1e-6)) ||
                  SomeSampledEdgeMemberUnstable(loop->reduced, Near(bound, -1e-6), 40));
      EXPECT_TRUE(AllVerticesHurwitz(loop->reduced, Near(bound, 1e-6)));
      EXPECT_FALSE(SomeSampledEdgeMemberUnstable(loop->reduced, Near(bound, 1e-6), 40));
    }
  }
  DobProblem binomial = testing::PaperProblem(), custom = testing::PaperProblem();
  binomial.dob.order = custom.dob.order = 2;
  custom.dob.denominator = {2};
  EXPECT_EQ(Compare(AnalyzeOk(binomial).g_lower->value, AnalyzeOk(custom).g_lower->value), 0);
}

}  // namespace
}  // namespace dob

namespace dob {
namespace {

// Random affine families (degree 2..4, 2..3 parameters, coefficients linear in g0): wherever
// the exact edge set says "stable", every sampled member is Hurwitz; wherever a sampled member
// is unstable, the set says "unstable". Interval families: the edge set equals the Kharitonov set.
TEST(EdgeStableSetPropertyTest, AgreesWithSamplingAndWithKharitonov) {
  std::mt19937 rng(31337);
  std::uniform_int_distribution<int> small(-2, 6), deg(2, 4), params(2, 3), coin(0, 3);
  int checked = 0, unstable_seen = 0, stable_seen = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = deg(rng), m = params(rng);
    PolynomialFamily f;
    for (int j = 0; j < m; ++j) {
      Rational lo = MakeRational(small(rng), 2);
      f.parameters.push_back({"q" + std::to_string(j), "", lo, lo + MakeRational(coin(rng) + 1, 2)});
    }
    const int vars = f.num_variables();
    const bool interval = trial % 2 == 0;
    for (int k = 0; k <= n; ++k) {
      MultiPolynomial c = MultiPolynomial::Constant(vars, small(rng) + 4) +
                          MultiPolynomial::Variable(vars, family_variable::kG0) * MakeRational(small(rng) + 2, 2);
      for (int j = 0; j < m; ++j) {
        // interval: parameter j only in coefficient j (when it exists); affine: anywhere.
        bool here = interval ? (k == j) : coin(rng) != 0;
        if (here) c += MultiPolynomial::Variable(vars, family_variable::kFirstParameter + j) * MakeRational(small(rng), 3);
      }
      f.coefficients.push_back(c);
    }
    if (f.coefficients.back().is_zero()) continue;
    StatusOr<EdgeStableSetResult> edge = EdgeStableSet(f, Deadline::Never());
    ASSERT_TRUE(edge.ok()) << edge.status().message();
    if (ClassifyStructure(f) == FamilyStructure::kInterval) {
      StatusOr<KharitonovStableSetResult> k = KharitonovStableSet(f, Deadline::Never());
      ASSERT_TRUE(k.ok());
      ASSERT_EQ(k->set.intervals.size(), edge->set.intervals.size()) << "trial " << trial;
      for (std::size_t i = 0; i < k->set.intervals.size(); ++i) {
        EXPECT_EQ(Compare(k->set.intervals[i].from.value, edge->set.intervals[i].from.value), 0) << "trial " << trial;
      }
    }
    for (int i = 1; i <= 12; ++i) {
      const Rational g = MakeRational(i * i, 9);
      const bool sampled_unstable = !AllVerticesHurwitz(f, g) || SomeSampledEdgeMemberUnstable(f, g, 16);
      if (sampled_unstable) {
        EXPECT_FALSE(edge->set.Contains(g)) << "trial " << trial << " g0 " << g.get_str();
        ++unstable_seen;
      } else {
        stable_seen += edge->set.Contains(g) ? 1 : 0;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(unstable_seen, 50);
  EXPECT_GT(stable_seen, 50);
}

}  // namespace
}  // namespace dob

namespace dob {
namespace {

// Regressions found by the /v1/family tests. Ascending (q − 4/5) + (2q − 1)s + (2q − 1)s² +
// (q − 1/5)s³, q ∈ [0, 1]: both vertices are Hurwitz (q = 0: all coefficients negative; q = 1:
// all positive) but the leading coefficient passes through 0 at q = 1/5 — not robustly stable.
TEST(EdgeStableSetTest, LeadingCoefficientChangingSignInsideAnEdge) {
  PolynomialFamily f;
  f.parameters.push_back({"q", "", 0, 1});
  const int vars = f.num_variables();
  const MultiPolynomial q = MultiPolynomial::Variable(vars, family_variable::kFirstParameter);
  const auto c = [&](const Rational& v) { return MultiPolynomial::Constant(vars, v); };
  f.coefficients = {q - c(Rational(4, 5)), q * Rational(2) - c(1), q * Rational(2) - c(1), q - c(Rational(1, 5))};
  ASSERT_TRUE(IsHurwitz(MemberAt(f, 1, {Rational(0)})));
  ASSERT_TRUE(IsHurwitz(MemberAt(f, 1, {Rational(1)})));
  ASSERT_FALSE(IsHurwitz(MemberAt(f, 1, {Rational(1, 3)})));
  StatusOr<EdgeStableSetResult> r = EdgeStableSet(f, Deadline::Never());
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->set.empty());
}

// A degree-0 family q ∈ [−1, 1] contains the zero polynomial: never robustly stable.
TEST(EdgeStableSetTest, DegreeZeroFamilyThroughZero) {
  PolynomialFamily f;
  f.parameters.push_back({"q", "", -1, 1});
  f.coefficients = {MultiPolynomial::Variable(f.num_variables(), family_variable::kFirstParameter)};
  StatusOr<KharitonovStableSetResult> k = KharitonovStableSet(f, Deadline::Never());
  ASSERT_TRUE(k.ok());
  EXPECT_TRUE(k->set.empty());
  StatusOr<EdgeStableSetResult> e = EdgeStableSet(f, Deadline::Never());
  ASSERT_TRUE(e.ok());
  EXPECT_TRUE(e->set.empty());
}

// One parameter, so two vertices and a single edge, but of degree 12 with coefficients of degree
// 4 in g0: the edge's Δ_11 has κ-degree 10 and degree 44 in g0, and its elimination is seconds
// of work between two looks at the deadline in the old edge loop. A client that leaves after
// 100 ms now stops it within the slack (and a passed deadline at once).
TEST(EdgeStableSetTest, CancellationStopsTheWorkInsideAnEdge) {
  std::vector<std::string> descending;
  for (int k = 12; k >= 0; --k) {
    Integer c;
    mpz_bin_uiui(c.get_mpz_t(), 12, static_cast<unsigned long>(k));
    std::string t = c.get_str() + "*(g0+1)^" + std::to_string(std::min(12 - k, 4));
    if (k == 1 || k == 10) t += " + q";
    descending.push_back(t);
  }
  const PolynomialFamily f = testing::FamilyFrom(descending, {"q"}, {{Rational(-1, 10), Rational(1, 10)}});
  ASSERT_EQ(ClassifyStructure(f), FamilyStructure::kAffine);
  EXPECT_EQ(EdgeStableSet(f, Deadline::In(std::chrono::milliseconds(0))).status().code(),
            StatusCode::kDeadlineExceeded);
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  std::thread client([cancelled] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    cancelled->store(true);
  });
  const auto start = std::chrono::steady_clock::now();
  StatusOr<EdgeStableSetResult> r =
      EdgeStableSet(f, Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled));
  const double ms = testing::MillisecondsSince(start);
  client.join();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(r.status().message().find("client went away"), std::string::npos) << r.status().message();
  EXPECT_LT(ms, 100.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

}  // namespace
}  // namespace dob
