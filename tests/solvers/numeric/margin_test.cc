// Tests of solvers/numeric/margin.h. Expected values: closed forms (quadratics, the degree-drop cap
// 41/39 and 46/39 of docs/ARCHITECTURE.md §3), the paper's bounds (reference.h), and the exact path — the
// margin of a family is where the exact stable set in a free scale factor g ends
// (AnalyzeFamily on c + g·h·t, t ∈ [−1, 1]), an independent algorithm (Sturm sequences and
// resultants over Q, no floating point, no zero exclusion).
#include "solvers/numeric/margin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/loop.h"
#include "solvers/analyze.h"
#include "polynomial/expression.h"
#include "tests/solvers/family_builder.h"
#include "solvers/family_analysis.h"
#include "solvers/numeric/mikhailov.h"
#include "tests/core/test_problems.h"
#include "tests/solvers/reference.h"

namespace dob {
namespace {

using testing::FamilyFrom;

PreparedMargin PrepareOk(const PolynomialFamily& f) {
  StatusOr<PreparedMargin> p = PrepareMargin(f);
  EXPECT_TRUE(p.ok()) << p.status().message();
  return p.ok() ? *p : PreparedMargin{};
}

// s² + a1 s + a0, a1 ∈ 1 ± h1, a0 ∈ 2 ± h0: Hurwitz iff a1 > 0 and a0 > 0, so scaling by r stays
// stable iff r·h1 < 1 and r·h0 < 2: ρ = min(1/h1, 2/h0); a1 → 0 is a crossing (at ω = √a0),
// a0 → 0 one at ω = 0.
TEST(RobustnessMarginTest, QuadraticClosedForm) {
  {
    PreparedMargin m = PrepareOk(FamilyFrom({"1", "a1", "a0"}, {"a1", "a0"}, {{MakeRational(1, 2), MakeRational(3, 2)}, {1, 3}}));
    EXPECT_TRUE(m.interval);
    Margin r = RobustnessMargin(m, 1);
    ASSERT_TRUE(r.value.has_value());
    EXPECT_NEAR(*r.value, 2, 1e-12);  // h1 = 1/2 → 1/h1 = 2; h0 = 1 → 2/h0 = 2: tie
  }
  {
    PreparedMargin m = PrepareOk(FamilyFrom({"1", "a1", "a0"}, {"a1", "a0"}, {{MakeRational(1, 2), MakeRational(3, 2)}, {MakeRational(3, 2), MakeRational(5, 2)}}));
    Margin r = RobustnessMargin(m, 1);
    ASSERT_TRUE(r.value.has_value());
    EXPECT_NEAR(*r.value, 2, 1e-12);  // 1/h1 = 2 < 2/h0 = 4
    EXPECT_EQ(r.cause, MarginCause::kCrossing);
    EXPECT_GT(r.frequency, 0);
  }
  {
    PreparedMargin m = PrepareOk(FamilyFrom({"1", "a1", "a0"}, {"a1", "a0"}, {{MakeRational(1, 4), MakeRational(7, 4)}, {1, 3}}));
    Margin r = RobustnessMargin(m, 1);
    ASSERT_TRUE(r.value.has_value());
    EXPECT_NEAR(*r.value, MakeRational(4, 3).get_d(), 1e-12);  // 1/h1 = 4/3 < 2/h0 = 2
  }
  {
    PreparedMargin m = PrepareOk(FamilyFrom({"1", "1", "a0"}, {"a0"}, {{1, 3}}));
    Margin r = RobustnessMargin(m, 1);
    ASSERT_TRUE(r.value.has_value());
    EXPECT_NEAR(*r.value, 2, 1e-12);
    EXPECT_EQ(r.cause, MarginCause::kZeroFrequency);
    EXPECT_EQ(r.frequency, 0);
  }
}

TEST(RobustnessMarginTest, DegreeDropUnboundedAndUnstableCentre) {
  // (1 + q)s + 1, q ∈ [−1/2, 1/2]: the degree drops at q = −1: ρ = 2 at ω = ∞.
  Margin drop = RobustnessMargin(PrepareOk(FamilyFrom({"1 + q", "1"}, {"q"}, {{MakeRational(-1, 2), MakeRational(1, 2)}})), 1);
  ASSERT_TRUE(drop.value.has_value());
  EXPECT_NEAR(*drop.value, 2, 1e-12);
  EXPECT_EQ(drop.cause, MarginCause::kDegreeDrop);
  EXPECT_TRUE(std::isinf(drop.frequency));
  // s² + 3s + 2 + g0·q at g0 = 0: the parameter has no effect there → unbounded.
  Margin none = RobustnessMargin(PrepareOk(FamilyFrom({"1", "3", "2 + g0*q"}, {"q"}, {{0, 1}})), 0);
  EXPECT_FALSE(none.value.has_value());
  EXPECT_EQ(none.cause, MarginCause::kUnbounded);
  // s² − s + q: the centre is not Hurwitz: ρ = 0.
  Margin bad = RobustnessMargin(PrepareOk(FamilyFrom({"1", "-1", "q"}, {"q"}, {{1, 2}})), 1);
  ASSERT_TRUE(bad.value.has_value());
  EXPECT_EQ(*bad.value, 0);
  EXPECT_EQ(bad.cause, MarginCause::kNominalUnstable);
}

TEST(RobustnessMarginTest, MultilinearIsUnsupported) {
  StatusOr<PreparedMargin> p = PrepareMargin(FamilyFrom({"1", "2 + a*b", "1"}, {"a", "b"}, {{0, 1}, {0, 1}}));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kUnsupported);
  EXPECT_NE(p.status().message().find("multilinear"), std::string::npos);
}

// The exact margin: the end of the exact stable set of c + g·(half-width)·t_j, t_j ∈ [−1, 1].
std::optional<double> ExactMargin(const std::vector<std::string>& scaled_descending, int parameters) {
  FamilyProblem p;
  std::vector<std::string> names = {"s", "g"};
  for (int j = 0; j < parameters; ++j) {
    p.parameters.push_back({"t" + std::to_string(j), "parameters.t" + std::to_string(j), -1, 1});
    names.push_back("t" + std::to_string(j));
  }
  p.free = FreeParameter{"g", Rational(0), std::nullopt};
  for (auto it = scaled_descending.rbegin(); it != scaled_descending.rend(); ++it) {
    StatusOr<MultiPolynomial> c = ParseExpression(*it, names);
    EXPECT_TRUE(c.ok()) << *it;
    p.coefficients.push_back(*c);
  }
  StatusOr<FamilyResult> r = AnalyzeFamily(p, FamilyOptions{});
  EXPECT_TRUE(r.ok()) << r.status().message();
  if (!r.ok() || r->stable_set.empty()) return 0.0;
  if (!r->stable_set[0].to) return std::nullopt;
  return r->stable_set[0].to->value.ToDouble();
}

// Barmish's sixth-order interval family (family_analysis_test.cc): every interval's half-width
// is 0.05; the exact margin ends at a root of a cubic, ≈ 1.0951959265.
TEST(RobustnessMarginTest, BarmishSixthOrderAgainstTheExactPath) {
  const PolynomialFamily f = FamilyFrom({"1", "c5", "c4", "c3", "c2", "c1", "c0"}, {"c5", "c4", "c3", "c2", "c1", "c0"},
                                        {{MakeRational(79, 20), MakeRational(81, 20)},
                                         {MakeRational(79, 20), MakeRational(81, 20)},
                                         {MakeRational(119, 20), MakeRational(121, 20)},
                                         {MakeRational(59, 20), MakeRational(61, 20)},
                                         {MakeRational(39, 20), MakeRational(41, 20)},
                                         {MakeRational(9, 20), MakeRational(11, 20)}});
  Margin r = RobustnessMargin(PrepareOk(f), 0);
  const std::optional<double> exact = ExactMargin(
      {"1", "4 + g*t5/20", "4 + g*t4/20", "6 + g*t3/20", "3 + g*t2/20", "2 + g*t1/20", "1/2 + g*t0/20"}, 6);
  ASSERT_TRUE(r.value && exact);
  EXPECT_NEAR(*r.value, *exact, 1e-9 * *exact);
  EXPECT_EQ(r.cause, MarginCause::kCrossing);
  // The Tsypkin–Polyak point at ω* sits on the square's boundary: max(|x|, |y|) = ρ.
  const auto z = TsypkinPolyakPoint(PrepareOk(f), 0, r.frequency);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(std::max(std::abs(z->first), std::abs(z->second)), *r.value, 1e-7);
}

// Random affine cubics and quartics in three parameters: numeric ρ against the exact path.
TEST(RobustnessMarginTest, RandomAffineFamiliesAgainstTheExactPath) {
  std::mt19937 rng(4242);
  std::uniform_int_distribution<int> coef(1, 6), gen(-2, 2);
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 3 + trial % 2;
    // Centre (s + 1)(s + 2)(s + 3)(s + 4)-like positive coefficients and random generators.
    std::vector<int> centre = n == 3 ? std::vector<int>{1, 6, 11, 6} : std::vector<int>{1, 10, 35, 50, 24};
    std::vector<std::string> plain, scaled;
    for (int k = 0; k <= n; ++k) {
      std::string p = std::to_string(centre[k]), s = p;
      for (int j = 0; j < 3; ++j) {
        const int a = gen(rng);
        if (a == 0) continue;
        const std::string t = "t" + std::to_string(j);
        p += " + " + std::to_string(a) + "*" + t;
        s += " + g*" + std::to_string(a) + "*" + t;
      }
      plain.push_back(p);
      scaled.push_back(s);
    }
    const PolynomialFamily f = FamilyFrom(plain, {"t0", "t1", "t2"}, {{-1, 1}, {-1, 1}, {-1, 1}});
    StatusOr<PreparedMargin> prepared = PrepareMargin(f);
    ASSERT_TRUE(prepared.ok());
    const Margin r = RobustnessMargin(*prepared, 0);
    const std::optional<double> exact = ExactMargin(scaled, 3);
    ASSERT_EQ(r.value.has_value(), exact.has_value()) << trial;
    if (!exact) continue;
    EXPECT_NEAR(*r.value, *exact, 1e-8 * std::max(1.0, *exact)) << "trial " << trial << ": " << plain[1];
    ++compared;
  }
  EXPECT_GE(compared, 8);
}

// The paper's loops (docs/ARCHITECTURE.md §3): ρ crosses 1 at g_lower and saturates at the degree-drop cap
// — α₂ ∈ [1/5, 8] leads the inner loop (41/10 ± 39/10: 41/39) and α₂ + 1/2 the outer (46/39).
TEST(RobustnessMarginTest, PaperMarginCrossesOneAtTheBoundAndSaturates) {
  const DobLoops loops = BuildLoopFamilies(testing::PaperProblem());
  const PreparedMargin inner = PrepareOk(loops.inner.reduced), outer = PrepareOk(loops.outer.reduced);
  const double gi = testing::PaperInnerGLower(), go = testing::PaperOuterGLower();
  EXPECT_LT(*RobustnessMargin(inner, gi * (1 - 1e-6)).value, 1);
  EXPECT_GT(*RobustnessMargin(inner, gi * (1 + 1e-6)).value, 1);
  EXPECT_LT(*RobustnessMargin(outer, go * (1 - 1e-6)).value, 1);
  EXPECT_GT(*RobustnessMargin(outer, go * (1 + 1e-6)).value, 1);
  for (double g0 : {100.0, 1e3, 1e5}) {
    const Margin mi = RobustnessMargin(inner, g0), mo = RobustnessMargin(outer, g0);
    EXPECT_NEAR(*mi.value, 41.0 / 39, 1e-12) << g0;
    EXPECT_EQ(mi.cause, MarginCause::kDegreeDrop);
    EXPECT_NEAR(*mo.value, 46.0 / 39, 1e-12) << g0;
    EXPECT_EQ(mo.cause, MarginCause::kDegreeDrop);
  }
}

// The margin's own (Routh) test of the midpoint member agrees with the Mikhailov criterion
// (mikhailov.h, an independent method): ρ = 0 exactly when MikhailovTest rejects the member.
TEST(RobustnessMarginTest, MidpointVerdictAgreesWithMikhailov) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> coef(-2, 9);
  int unstable = 0, stable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::string> descending = {"1"};
    for (int k = 0; k < 4; ++k) descending.push_back(std::to_string(coef(rng)) + " + q/10");
    const PreparedMargin m = PrepareOk(FamilyFrom(descending, {"q"}, {{-1, 1}}));
    const bool mikhailov = MikhailovTest(CentreMember(m, 0)).stable;
    const Margin r = RobustnessMargin(m, 0);
    EXPECT_EQ(r.cause == MarginCause::kNominalUnstable, !mikhailov) << descending[1] << " " << descending[2];
    (mikhailov ? stable : unstable)++;
  }
  EXPECT_GT(stable, 20);
  EXPECT_GT(unstable, 20);
}

// Numeric g_lower by root finding on ρ(g0) − 1, against the exact values to 1e-8 relative.
TEST(NumericGLowerTest, PaperIntervalCase) {
  const DobLoops loops = BuildLoopFamilies(testing::PaperProblem());
  const NumericBound inner = NumericGLower(PrepareOk(loops.inner.reduced));
  const NumericBound outer = NumericGLower(PrepareOk(loops.outer.reduced));
  ASSERT_TRUE(inner.g_lower && outer.g_lower);
  EXPECT_NEAR(*inner.g_lower, testing::PaperInnerGLower(), 1e-8 * testing::PaperInnerGLower());
  EXPECT_NEAR(*outer.g_lower, testing::PaperOuterGLower(), 1e-8 * testing::PaperOuterGLower());
  EXPECT_LT(inner.tolerance, 1e-8 * *inner.g_lower);
  EXPECT_EQ(inner.at_g_lower.cause, MarginCause::kCrossing);
  // The whole sets: (0, low) ∪ (g_lower, ∞) for both loops.
  ASSERT_EQ(inner.stable_set.size(), 2u);
  EXPECT_EQ(inner.stable_set[0].from, 0);
  EXPECT_NEAR(*inner.stable_set[0].to, testing::PaperInnerLow(), 1e-8 * testing::PaperInnerLow());
  ASSERT_EQ(outer.stable_set.size(), 2u);
  EXPECT_NEAR(*outer.stable_set[0].to, testing::PaperOuterLow(), 1e-8 * testing::PaperOuterLow());
  EXPECT_FALSE(outer.stable_set[1].to.has_value());
}

TEST(NumericGLowerTest, PaperAffineCase) {
  const DobLoops loops = BuildLoopFamilies(testing::PaperProblem(true));
  const NumericBound inner = NumericGLower(PrepareOk(loops.inner.reduced));
  const NumericBound outer = NumericGLower(PrepareOk(loops.outer.reduced));
  ASSERT_TRUE(inner.g_lower && outer.g_lower);
  EXPECT_NEAR(*inner.g_lower, testing::PaperAffineInnerGLower(), 1e-8 * testing::PaperAffineInnerGLower());
  EXPECT_NEAR(*outer.g_lower, testing::PaperAffineOuterGLower(), 1e-8 * testing::PaperAffineOuterGLower());
}

// Random DOb designs (the paper's structure with random nominal models, boxes, PID gains, and
// an uncertain numerator in every other case): the numeric bound and every end of the numeric
// set agree with the exact path's (Analyze, Kharitonov or Edge theorem) to 1e-8 relative.
TEST(NumericGLowerTest, RandomDesignsAgreeWithTheExactPath) {
  std::mt19937 rng(777);
  std::uniform_int_distribution<int> small(1, 9), gain(1, 40), spread(5, 40);
  int compared = 0;
  for (int trial = 0; trial < 16; ++trial) {
    DobProblem p;
    const Rational b0 = small(rng), a0 = small(rng) + 10, a1 = small(rng) + 2;
    auto box = [&](const Rational& c) {
      const Rational w = c * spread(rng) / 100;
      return testing::Range(c - w, c + w);
    };
    p.nominal.numerator = Polynomial({b0, 1});
    p.nominal.denominator = Polynomial({a0, a1, 1});
    p.plant.denominator.ascending = {box(a0), box(a1), box(1)};
    p.plant.numerator.ascending = trial % 2 == 0 ? std::vector<CoefficientRange>{testing::Exact(b0), testing::Exact(1)}
                                                 : std::vector<CoefficientRange>{box(b0), testing::Exact(1)};
    p.controller = Controller::Pid(gain(rng), gain(rng), MakeRational(small(rng), 10));
    StatusOr<AnalysisResult> exact = Analyze(p, AnalysisOptions{});
    ASSERT_TRUE(exact.ok()) << exact.status().message();
    AnalysisOptions numeric_options;
    numeric_options.method = Method::kNumeric;
    StatusOr<AnalysisResult> numeric = Analyze(p, numeric_options);
    ASSERT_TRUE(numeric.ok()) << numeric.status().message();
    for (Loop l : {Loop::kInner, Loop::kOuter}) {
      const LoopAnalysis& e = exact->loop(l);
      const LoopAnalysis& n = numeric->loop(l);
      ASSERT_NE(n.found.numeric(), nullptr);
      const NumericBound& nb = n.found.numeric()->bound;
      ASSERT_EQ(e.g_lower.has_value(), nb.g_lower.has_value()) << "trial " << trial;
      if (!e.g_lower) continue;
      const double g = e.g_lower->value.ToDouble();
      EXPECT_NEAR(*nb.g_lower, g, 1e-8 * std::max(g, 1e-6)) << "trial " << trial << " " << LoopName(l);
      // The whole sets, end by end (ends below the scan's start excepted).
      std::vector<double> exact_ends, numeric_ends;
      for (const auto& iv : e.found.set.intervals) {
        exact_ends.push_back(iv.from.value.ToDouble());
        if (iv.to) exact_ends.push_back(iv.to->value.ToDouble());
      }
      for (const auto& iv : nb.stable_set) {
        numeric_ends.push_back(iv.from);
        if (iv.to) numeric_ends.push_back(*iv.to);
      }
      ASSERT_EQ(exact_ends.size(), numeric_ends.size()) << "trial " << trial;
      for (size_t i = 0; i < exact_ends.size(); ++i) {
        EXPECT_NEAR(numeric_ends[i], exact_ends[i], 1e-8 * std::max(exact_ends[i], 1e-6)) << "trial " << trial;
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 16);
}

// s·(s + 1) + g0·(s + q), q ∈ [−1, 1]: a0 = g0·q changes sign for every g0: never robustly
// stable, no bound.
TEST(NumericGLowerTest, NoBound) {
  const NumericBound b = NumericGLower(PrepareOk(FamilyFrom({"1", "1 + g0", "g0*q"}, {"q"}, {{-1, 1}})));
  EXPECT_FALSE(b.g_lower.has_value());
  EXPECT_TRUE(b.stable_set.empty());
}

}  // namespace
}  // namespace dob
