// Witnesses (solvers/exact/witness.h): every witness is checked here independently — it lies in the
// box, it is the family's member at those parameters, and an exact Hurwitz test rejects it.
#include "solvers/exact/witness.h"

#include <gtest/gtest.h>

#include "core/loop.h"
#include "polynomial/hurwitz.h"
#include "solvers/analyze.h"
#include "tests/core/test_problems.h"
#include "tests/solvers/test_support.h"

namespace dob {
namespace {

using testing::Range;

void ExpectGenuine(const PolynomialFamily& f, const Rational& g0, const Witness& w) {
  ASSERT_EQ(w.parameters.size(), f.parameters.size());
  std::vector<Rational> point;
  for (std::size_t j = 0; j < f.parameters.size(); ++j) {
    EXPECT_EQ(w.parameters[j].first, f.parameters[j].name);
    EXPECT_GE(w.parameters[j].second, f.parameters[j].lo);
    EXPECT_LE(w.parameters[j].second, f.parameters[j].hi);
    point.push_back(w.parameters[j].second);
  }
  EXPECT_EQ(w.polynomial, MemberAt(f, g0, point));
  EXPECT_FALSE(IsHurwitz(w.polynomial));
  EXPECT_FALSE(w.violates.empty());
  if (!w.marginal) {
    ASSERT_FALSE(w.roots.empty());
    EXPECT_GT(w.roots.front().real(), 0) << "a strictly unstable witness shows a right-half-plane root";
  }
}

TEST(WitnessTest, PaperAffineOuterLoopBelowItsBound) {
  DobLoops loops = BuildLoopFamilies(testing::PaperProblem(true));
  StatusOr<std::optional<Witness>> w = FindWitness(loops.outer.reduced, 100, false);
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->has_value());
  ExpectGenuine(loops.outer.reduced, 100, **w);
  // Above the bound (165.18…) every vertex and edge is Hurwitz: no witness.
  StatusOr<std::optional<Witness>> none = FindWitness(loops.outer.reduced, 170, false);
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
}

TEST(WitnessTest, IntervalFamilyUsesKharitonovMembers) {
  DobLoops loops = BuildLoopFamilies(testing::PaperProblem());
  StatusOr<std::optional<Witness>> w = FindWitness(loops.inner.reduced, 10, true);  // 0.296 < 10 < 15.2
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->has_value());
  ExpectGenuine(loops.inner.reduced, 10, **w);
}

// The design whose bound is set inside an edge (edge_stable_set_test.cc): just below the bound
// every vertex is Hurwitz, so the witness must come from inside an edge.
TEST(WitnessTest, InsideAnEdge) {
  DobProblem p = testing::EdgeInteriorDesign();
  AnalysisOptions options;
  StatusOr<AnalysisResult> r = Analyze(p, options);
  ASSERT_TRUE(r.ok() && r->g_lower);
  const Rational below(r->g_lower->value.ToDouble() * (1 - 1e-4));
  const PolynomialFamily& f = BuildLoopFamilies(p).inner.reduced;
  StatusOr<std::optional<Witness>> w = FindWitness(f, below, false);
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->has_value());
  ExpectGenuine(f, below, **w);
  int interior = 0;
  for (std::size_t j = 0; j < f.parameters.size(); ++j) {
    const Rational& v = (*w)->parameters[j].second;
    interior += (v > f.parameters[j].lo && v < f.parameters[j].hi) ? 1 : 0;
  }
  EXPECT_EQ(interior, 1) << "an edge member: exactly one parameter strictly inside its interval";
}

TEST(WitnessTest, AnalyzeReportsAtRequestedBandwidths) {
  AnalysisOptions options;
  options.at_g0 = {Rational(100), Rational(170)};
  StatusOr<AnalysisResult> r = Analyze(testing::PaperProblem(true), options);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->at_g0.size(), 2u);
  EXPECT_EQ(r->at_g0[0].robustly_stable, false);
  EXPECT_EQ(r->at_g0[0].inner.robustly_stable, true);  // 100 > 58.59
  EXPECT_TRUE(r->at_g0[0].outer.witness.has_value());
  EXPECT_EQ(r->at_g0[1].robustly_stable, true);
  options.at_g0 = {Rational(-1)};
  EXPECT_EQ(Analyze(testing::PaperProblem(true), options).status().field(), "at_g0[0]");
}

TEST(WitnessTest, ConditionsAndNumericRoots) {
  // (s + 1)(s + 2)(s − 3) = s³ − 7s − 6: the s² coefficient is 0.
  std::vector<Rational> p = {-6, -7, 0, 1};
  EXPECT_NE(ViolatedCondition(p).find("s^2"), std::string::npos) << ViolatedCondition(p);
  std::vector<std::complex<double>> roots = NumericRoots(p);
  ASSERT_EQ(roots.size(), 3u);
  EXPECT_NEAR(roots[0].real(), 3, 1e-12);
  EXPECT_NEAR(roots[2].real(), -2, 1e-12);
  // s⁴ + s³ + 2s² + 2s + 1: positive coefficients, but Δ2 = a3·a2 − a4·a1 = 2 − 2 = 0.
  EXPECT_NE(ViolatedCondition({1, 2, 2, 1, 1}).find("Δ2 = 0"), std::string::npos) << ViolatedCondition({1, 2, 2, 1, 1});
  EXPECT_TRUE(ViolatedCondition({2, 3, 1}).empty());  // (s + 1)(s + 2)
}

}  // namespace
}  // namespace dob
