// Tests of solvers/family_analysis.h. Every expected answer is derived by hand, never copied
// from the program: degree 1 and 2 are Hurwitz iff all coefficients have one strict sign; a
// cubic a3s³ + a2s² + a1s + a0 with a3 > 0 iff a2, a1, a0 > 0 and a2·a1 > a3·a0 (Routh); on a
// box, a2·a1 − a3·a0 is least at (a2⁻, a1⁻, a3⁺, a0⁺) (monotone in each coefficient when all
// are positive). Witnesses are checked to be members of the box and not Hurwitz, by these
// closed forms and by the exact Routh test.
#include "solvers/family_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "polynomial/expression.h"
#include "polynomial/hurwitz.h"
#include "polynomial/real_roots.h"
#include "tests/core/family_problems.h"

namespace dob {
namespace {

using testing::Box;
using testing::Problem;

using Range = std::pair<std::optional<Rational>, std::optional<Rational>>;
const Range kWholeLine{std::nullopt, std::nullopt};

FamilyResult AnalyzeOk(const FamilyProblem& p) {
  StatusOr<FamilyResult> r = AnalyzeFamily(p, FamilyOptions{});
  EXPECT_TRUE(r.ok()) << r.status().message() << " at " << r.status().field();
  return r.ok() ? *r : FamilyResult{};
}

Status AnalyzeError(const FamilyProblem& p, const FamilyOptions& options = {}) {
  StatusOr<FamilyResult> r = AnalyzeFamily(p, options);
  EXPECT_FALSE(r.ok());
  return r.status();
}

bool IsRationalValue(const std::optional<Boundary>& b, const Rational& v) {
  return b && b->value.is_rational() && b->value.lower() == v;
}

// The value of parameter `name` in a witness.
Rational WitnessValue(const Witness& w, const std::string& name) {
  for (const auto& [n, v] : w.parameters) {
    if (n == name) return v;
  }
  ADD_FAILURE() << "the witness has no value for " << name;
  return 0;
}

// --- no free parameter: one verdict for the box ---

// s² + q s + 1 with q ∈ [1, 2]: every coefficient positive, so every member is Hurwitz.
TEST(AnalyzeFamilyTest, QuadraticWithPositiveRangeIsStable) {
  FamilyResult r = AnalyzeOk(Problem({"1", "q", "1"}, {{"q", 1, 2}}));
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_TRUE(*r.robustly_stable);
  EXPECT_EQ(r.structure, FamilyStructure::kInterval);
  EXPECT_EQ(r.method, Method::kKharitonov);
  EXPECT_TRUE(r.exact);
  EXPECT_TRUE(r.reason.empty());
  EXPECT_FALSE(r.witness.has_value());
  EXPECT_TRUE(r.stable_set.empty());
}

// q ∈ [−1, 1]: the member q ≤ 0 has a non-positive s coefficient; the witness must be one.
TEST(AnalyzeFamilyTest, QuadraticWithSignChangeIsUnstableWithAVerifiedWitness) {
  FamilyResult r = AnalyzeOk(Problem({"1", "q", "1"}, {{"q", -1, 1}}));
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_FALSE(*r.robustly_stable);
  EXPECT_TRUE(r.exact);
  EXPECT_FALSE(r.reason.empty());
  ASSERT_TRUE(r.witness.has_value());
  const Rational q = WitnessValue(*r.witness, "q");
  EXPECT_GE(q, -1);
  EXPECT_LE(q, 0);  // by hand: s² + q s + 1 is Hurwitz iff q > 0
  EXPECT_EQ(r.witness->polynomial, (std::vector<Rational>{1, q, 1}));
  EXPECT_FALSE(IsHurwitz(r.witness->polynomial));
  EXPECT_FALSE(r.witness->violates.empty());
}

// Kharitonov by hand: a3 ∈ [1, 2], a2 ∈ [4, 5], a1 ∈ [3, 4], a0 ∈ [1, a0max]. The least
// a2·a1 − a3·a0 is 4·3 − 2·a0max: 2 > 0 for a0max = 5 (stable), −2 < 0 for a0max = 7.
TEST(AnalyzeFamilyTest, IntervalCubicDecidedByTheWorstCornerByHand) {
  const std::vector<Box> boxes = {{"a3", 1, 2}, {"a2", 4, 5}, {"a1", 3, 4}, {"a0", 1, 5}};
  FamilyResult stable = AnalyzeOk(Problem({"a3", "a2", "a1", "a0"}, boxes));
  ASSERT_TRUE(stable.robustly_stable.has_value());
  EXPECT_TRUE(*stable.robustly_stable);
  EXPECT_EQ(stable.method, Method::kKharitonov);

  std::vector<Box> wider = boxes;
  wider[3].hi = 7;
  FamilyResult unstable = AnalyzeOk(Problem({"a3", "a2", "a1", "a0"}, wider));
  ASSERT_TRUE(unstable.robustly_stable.has_value());
  EXPECT_FALSE(*unstable.robustly_stable);
  ASSERT_TRUE(unstable.witness.has_value());
  const Witness& w = *unstable.witness;
  const Rational a3 = WitnessValue(w, "a3"), a2 = WitnessValue(w, "a2"), a1 = WitnessValue(w, "a1"),
                 a0 = WitnessValue(w, "a0");
  EXPECT_TRUE(a3 >= 1 && a3 <= 2 && a2 >= 4 && a2 <= 5 && a1 >= 3 && a1 <= 4 && a0 >= 1 && a0 <= 7);
  EXPECT_EQ(w.polynomial, (std::vector<Rational>{a0, a1, a2, a3}));
  EXPECT_LE(a2 * a1 - a3 * a0, 0);  // all coefficients positive: Routh fails here
  EXPECT_FALSE(IsHurwitz(w.polynomial));
}

// A leading coefficient in [0, 2] lets a member drop degree: not robustly stable, by that reason.
TEST(AnalyzeFamilyTest, DegreeDropIsAVerdictWithItsReason) {
  FamilyProblem p = Problem({"c", "1", "1"}, {{"c", 0, 2}});
  FamilyResult r = AnalyzeOk(p);
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_FALSE(*r.robustly_stable);
  EXPECT_EQ(r.reason, "degree drop: the leading coefficient's range [0, 2] contains 0");
  ASSERT_TRUE(r.witness.has_value());
  EXPECT_EQ(r.witness->polynomial.back(), 0);
}

// A family whose two vertices are Hurwitz (−(s³/5 + s² + s + 4/5) at q = 0 and
// 4s³/5 + s² + s + 1/5 at q = 1: Δ2 = 1 − 4/25 > 0 for both) and whose Δ2 = 3(q − 1/2)² + 9/100
// never vanishes on the edge, yet the leading coefficient q − 1/5 passes 0 and the member at
// q = 1/3 has mixed signs. Neither vertices nor the edge's Δ2 show it; degree invariance does.
TEST(AnalyzeFamilyTest, LeadingCoefficientChangingSignAlongAnEdgeIsCaught) {
  FamilyProblem p = Problem({"q - 1/5", "2*q - 1", "2*q - 1", "q - 4/5"}, {{"q", 0, 1}});
  const std::vector<Rational> at0 = {MakeRational(-4, 5), -1, -1, MakeRational(-1, 5)};
  const std::vector<Rational> at1 = {MakeRational(1, 5), 1, 1, MakeRational(4, 5)};
  const std::vector<Rational> at_third = {MakeRational(-7, 15), MakeRational(-1, 3), MakeRational(-1, 3), MakeRational(2, 15)};
  EXPECT_TRUE(IsHurwitz(at0));
  EXPECT_TRUE(IsHurwitz(at1));
  EXPECT_FALSE(IsHurwitz(at_third));
  FamilyResult r = AnalyzeOk(p);
  EXPECT_EQ(r.structure, FamilyStructure::kAffine);
  EXPECT_EQ(r.method, Method::kEdge);
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_FALSE(*r.robustly_stable);
  EXPECT_EQ(r.reason, "degree drop: the leading coefficient's range [-1/5, 4/5] contains 0");
  ASSERT_TRUE(r.witness.has_value());
  EXPECT_EQ(WitnessValue(*r.witness, "q"), MakeRational(1, 5));  // where q − 1/5 = 0
  EXPECT_EQ(r.witness->polynomial.back(), 0);

  // Degree 1: q·s + q with q ∈ [−1, 1]; both vertices ±(s + 1) are Hurwitz, the centre is 0.
  FamilyResult line = AnalyzeOk(Problem({"q", "q"}, {{"q", -1, 1}}));
  ASSERT_TRUE(line.robustly_stable.has_value());
  EXPECT_FALSE(*line.robustly_stable);
}

// An affine family (q1 in two coefficients) is decided by the Edge theorem: s² + (q1 + q2)s +
// (q1 − q2 + 2) with q1 ∈ [1, 2], q2 ∈ [0, 1]: least coefficients 1 and 2, stable.
TEST(AnalyzeFamilyTest, AffineFamilyUsesTheEdgeTheorem) {
  FamilyResult r = AnalyzeOk(Problem({"1", "q1 + q2", "q1 - q2 + 2"}, {{"q1", 1, 2}, {"q2", 0, 1}}));
  EXPECT_EQ(r.structure, FamilyStructure::kAffine);
  EXPECT_EQ(r.method, Method::kEdge);
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_TRUE(*r.robustly_stable);
  EXPECT_TRUE(r.exact);
}

// A parameter with min == max is a constant; a parameter that occurs nowhere is dropped.
TEST(AnalyzeFamilyTest, ConstantsAreSubstitutedAndUnusedParametersDropped) {
  FamilyResult r = AnalyzeOk(Problem({"1", "q", "1"}, {{"q", 1, 1}, {"unused", 0, 1}}));
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_TRUE(*r.robustly_stable);
  EXPECT_TRUE(r.family.parameters.empty());
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("unused"), std::string::npos);
}

// --- multilinear: no verdict, and vertices would give the wrong one ---

// s³ + (2 + u)s² + (2 + u)s + (4 + 7u/2) with u = q1·q2, q1, q2 ∈ [−1, 1]. Every vertex has
// u = ±1: u = 1 gives s³ + 3s² + 3s + 15/2 (Δ2 = 9 − 15/2 = 3/2 > 0), u = −1 gives
// s³ + s² + s + 1/2 (Δ2 = 1 − 1/2 = 1/2 > 0): all four vertices are Hurwitz. The centre u = 0
// is s³ + 2s² + 2s + 4 = (s + 2)(s² + 2), roots ±j√2: not Hurwitz. A vertex test would answer
// "stable"; the worst-case search finds an unstable member and it is verified exactly. By
// hand: a2·a1 − a3·a0 = (2 + u)² − (4 + 7u/2) = u(u + 1/2), ≤ 0 exactly for u ∈ [−1/2, 0].
TEST(AnalyzeFamilyTest, MultilinearFamilyIsDecidedByASearchedMemberNotByVertices) {
  FamilyProblem p = Problem({"1", "2 + q1*q2", "2 + q1*q2", "4 + 7/2*q1*q2"}, {{"q1", -1, 1}, {"q2", -1, 1}});
  for (int a : {-1, 1}) {
    for (int b : {-1, 1}) {
      const Rational u = a * b;
      const std::vector<Rational> vertex = {4 + MakeRational(7, 2) * u, 2 + u, 2 + u, 1};
      EXPECT_TRUE(IsHurwitz(vertex)) << "vertex " << a << ", " << b;
    }
  }
  EXPECT_FALSE(IsHurwitz(std::vector<Rational>{4, 2, 2, 1}));
  FamilyResult r = AnalyzeOk(p);
  EXPECT_EQ(r.structure, FamilyStructure::kMultilinear);
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_FALSE(*r.robustly_stable);
  EXPECT_EQ(r.method, Method::kNumeric);
  EXPECT_TRUE(r.exact);  // the member is verified exactly
  EXPECT_EQ(r.reason.rfind("a destabilising member found by the numeric worst-case search and verified exactly: ", 0), 0u)
      << r.reason;
  ASSERT_TRUE(r.witness.has_value());
  const Rational u = WitnessValue(*r.witness, "q1") * WitnessValue(*r.witness, "q2");
  EXPECT_GE(u, MakeRational(-1, 2));
  EXPECT_LE(u, 0);
  EXPECT_EQ(r.witness->polynomial, (std::vector<Rational>{4 + MakeRational(7, 2) * u, 2 + u, 2 + u, 1}));
  EXPECT_FALSE(IsHurwitz(r.witness->polynomial));
  ASSERT_TRUE(r.search.has_value());
  EXPECT_TRUE(r.search->found);
  // The same with a free parameter over the whole line: the first sample, g = −10, makes the s
  // coefficient 2 + u − 10 < 0 for every member, so the search decides there; no stable set.
  FamilyProblem with_free = Problem({"1", "2 + q1*q2", "2 + q1*q2 + g", "4 + 7/2*q1*q2"},
                                    {{"q1", -1, 1}, {"q2", -1, 1}}, kWholeLine);
  FamilyResult f = AnalyzeOk(with_free);
  ASSERT_TRUE(f.robustly_stable.has_value());
  EXPECT_FALSE(*f.robustly_stable);
  EXPECT_TRUE(f.stable_set.empty());
  EXPECT_FALSE(f.has_stable_set());
  ASSERT_TRUE(f.witness.has_value());
  ASSERT_TRUE(f.witness_free_value.has_value());
  EXPECT_EQ(*f.witness_free_value, -10);
  EXPECT_LT(f.witness->polynomial[1], 0);
}

// s² + (1 + q²)s + 1, q ∈ [−1, 1]: every coefficient ≥ 1, robustly stable by hand; the search
// finds nothing and the answer stays undecided, with its effort.
TEST(AnalyzeFamilyTest, PolynomialDependenceIsUndecided) {
  FamilyResult r = AnalyzeOk(Problem({"1", "1 + q^2", "1"}, {{"q", -1, 1}}));
  EXPECT_EQ(r.structure, FamilyStructure::kPolynomial);
  EXPECT_FALSE(r.robustly_stable.has_value());
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.method, Method::kNumeric);
  EXPECT_NE(r.reason.find("neither Kharitonov nor the Edge theorem is exact"), std::string::npos);
  EXPECT_EQ(r.reason.rfind("no counterexample found", 0), 0u) << r.reason;
  ASSERT_TRUE(r.search.has_value());
  EXPECT_FALSE(r.search->found);
  EXPECT_GT(r.search->evaluations, 0);
}

// --- the worst-case search (multilinear and polynomial dependence, method "numeric") ---

// B. R. Barmish's multilinear example (as in worst_case_test.cc):
// s³ + (1+q1+q2)s² + (1+q1+q2)s + (1/2 + ε + 3q1 + 3q2 + 2q1q2), q ∈ [0, 1]². By hand the
// cubic's Routh condition a2·a1 − a3·a0 = 1/2 − ε − q1 − q2 + q1² + q2²: 1/2 − ε at every
// vertex, at least 1/4 − ε on every edge, −ε at the centre (its minimum, where q² − q is least).
std::vector<std::string> BarmishMultilinear(const std::string& epsilon) {
  return {"1", "1 + q1 + q2", "1 + q1 + q2", "1/2 + " + epsilon + " + 3*q1 + 3*q2 + 2*q1*q2"};
}
const std::vector<Box> kUnitSquare = {{"q1", 0, 1}, {"q2", 0, 1}};

Rational BarmishRouth(const Rational& epsilon, const Rational& q1, const Rational& q2) {
  return MakeRational(1, 2) - epsilon - q1 - q2 + q1 * q1 + q2 * q2;
}

FamilyResult AnalyzeWith(const FamilyProblem& p, Method method, bool margin = false) {
  FamilyOptions options;
  options.method = method;
  options.margin = margin;
  StatusOr<FamilyResult> r = AnalyzeFamily(p, options);
  EXPECT_TRUE(r.ok()) << r.status().message() << " at " << r.status().field();
  return r.ok() ? *r : FamilyResult{};
}

// ε = 1/10: vertices and edges Hurwitz, the centre not; "numeric" and "auto" both find a
// member, and it fails Routh by the closed form.
TEST(FamilySearchTest, MultilinearWitnessIsFoundAndVerified) {
  const FamilyProblem p = Problem(BarmishMultilinear("1/10"), kUnitSquare);
  for (Method method : {Method::kNumeric, Method::kAuto}) {
    FamilyResult r = AnalyzeWith(p, method);
    EXPECT_EQ(r.structure, FamilyStructure::kMultilinear);
    EXPECT_EQ(r.method, Method::kNumeric);
    ASSERT_TRUE(r.robustly_stable.has_value());
    EXPECT_FALSE(*r.robustly_stable);
    EXPECT_TRUE(r.exact);
    ASSERT_TRUE(r.witness.has_value());
    const Rational q1 = WitnessValue(*r.witness, "q1"), q2 = WitnessValue(*r.witness, "q2");
    EXPECT_TRUE(q1 >= 0 && q1 <= 1 && q2 >= 0 && q2 <= 1);
    EXPECT_LE(BarmishRouth(MakeRational(1, 10), q1, q2), 0);
    EXPECT_EQ(r.witness->polynomial,
              (std::vector<Rational>{MakeRational(3, 5) + 3 * q1 + 3 * q2 + 2 * q1 * q2, 1 + q1 + q2, 1 + q1 + q2, 1}));
    EXPECT_FALSE(r.witness->violates.empty());
    EXPECT_NE(r.reason.find("verified exactly"), std::string::npos);
    ASSERT_TRUE(r.search.has_value());
    EXPECT_TRUE(r.search->found);
    EXPECT_GE(r.search->best_abscissa, 0);
    EXPECT_TRUE(r.search->free_values.empty());
    EXPECT_FALSE(r.witness_free_value.has_value());
  }
}

// ε = −1/10: a2·a1 − a3·a0 ≥ 1/10 on the whole box, every member Hurwitz (coefficients
// positive): robustly stable — yet a search can only say "no counterexample found".
TEST(FamilySearchTest, StableMultilinearFamilyIsNullWithTheEffort) {
  const FamilyProblem p = Problem(BarmishMultilinear("(-1/10)"), kUnitSquare);
  FamilyResult r = AnalyzeWith(p, Method::kNumeric);
  EXPECT_FALSE(r.robustly_stable.has_value());
  EXPECT_FALSE(r.exact);
  EXPECT_FALSE(r.witness.has_value());
  EXPECT_EQ(r.reason.rfind("no counterexample found", 0), 0u) << r.reason;
  EXPECT_NE(r.reason.find("not a proof"), std::string::npos);
  EXPECT_NE(r.reason.find("multilinear dependence"), std::string::npos);
  ASSERT_TRUE(r.search.has_value());
  const FamilySearch& s = *r.search;
  EXPECT_FALSE(s.found);
  EXPECT_GT(s.evaluations, 100);
  EXPECT_LT(s.best_abscissa, 0);
  EXPECT_EQ(s.best_point.size(), 2u);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_FALSE(s.solver.empty());
  // Reproducible, and "auto" answers the same.
  FamilyResult again = AnalyzeWith(p, Method::kAuto);
  ASSERT_TRUE(again.search.has_value());
  EXPECT_EQ(again.search->evaluations, s.evaluations);
  EXPECT_EQ(again.search->best_point, s.best_point);
  EXPECT_EQ(again.reason, r.reason);
}

// s² + (q² − q + 1/8)s + 1, q ∈ [0, 1]: the s coefficient is 1/8 at both ends and −1/8 at
// q = 1/2 (by hand); the member the search returns has it ≤ 0.
TEST(FamilySearchTest, PolynomialDependenceInsideTheBox) {
  FamilyResult r = AnalyzeWith(Problem({"1", "q^2 - q + 1/8", "1"}, {{"q", 0, 1}}), Method::kNumeric);
  EXPECT_EQ(r.structure, FamilyStructure::kPolynomial);
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_FALSE(*r.robustly_stable);
  ASSERT_TRUE(r.witness.has_value());
  const Rational q = WitnessValue(*r.witness, "q");
  EXPECT_TRUE(q >= 0 && q <= 1);
  EXPECT_LE(q * q - q + MakeRational(1, 8), 0);
  EXPECT_EQ(r.witness->polynomial, (std::vector<Rational>{1, q * q - q + MakeRational(1, 8), 1}));
}

// A search the deadline cuts short is DeadlineExceeded, never "no counterexample found": the
// stable family (ε = −1/10) with a budget no 50 ms could spend.
TEST(FamilySearchTest, DeadlineIsAStatusNotAnAnswer) {
  FamilyOptions options;
  // 1 ms: the search is cut short whatever the machine's speed (50 ms became enough to finish
  // it once the Hurwitz tests ran in machine words).
  options.deadline = Deadline::In(std::chrono::milliseconds(1));
  options.search.max_evaluations = 100000000;
  Status s = AnalyzeError(Problem(BarmishMultilinear("(-1/10)"), kUnitSquare), options);
  EXPECT_EQ(s.code(), StatusCode::kDeadlineExceeded) << s.message();
  options.search.max_evaluations = -1;
  EXPECT_EQ(AnalyzeError(Problem(BarmishMultilinear("(-1/10)"), kUnitSquare), options).code(),
            StatusCode::kInvalidArgument);
}

TEST(FamilySearchTest, FreeValuesSampleTheRange) {
  using V = std::vector<Rational>;
  EXPECT_EQ(SearchFreeValues(Rational(0), Rational(1)),
            (V{0, MakeRational(1, 4), MakeRational(1, 2), MakeRational(3, 4), 1}));
  EXPECT_EQ(SearchFreeValues(Rational(2), Rational(2)), (V{2}));
  EXPECT_EQ(SearchFreeValues(Rational(1), std::nullopt), (V{1, 2, 11, 101}));
  EXPECT_EQ(SearchFreeValues(std::nullopt, Rational(1)), (V{-99, -9, 0, 1}));
  EXPECT_EQ(SearchFreeValues(std::nullopt, std::nullopt), (V{-10, -1, 0, 1, 10}));
}

// Barmish's family with ε = g: a2·a1 − a3·a0 is least at the centre, −g, and a0 least at
// q = 0, 1/2 + g (by hand; a2, a1 ≥ 1), so every member is Hurwitz exactly for −1/2 < g < 0.
// On [−1/10, 1/10] the samples are −1/10, −1/20, 0, 1/20, 1/10: the first two are robustly
// stable, at g = 0 the centre (1/2, 1/2) is marginal (Δ2 = 0) and a member is verified there.
// On [−2/5, −1/10] every sample is stable: no verdict.
TEST(FamilySearchTest, FreeParameterIsSearchedAtItsSamples) {
  const std::vector<std::string> descending = BarmishMultilinear("g");
  FamilyResult r = AnalyzeWith(Problem(descending, kUnitSquare, Range{MakeRational(-1, 10), MakeRational(1, 10)}),
                               Method::kNumeric);
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_FALSE(*r.robustly_stable);
  EXPECT_TRUE(r.exact);
  EXPECT_FALSE(r.has_stable_set());
  ASSERT_TRUE(r.witness.has_value() && r.witness_free_value.has_value());
  EXPECT_EQ(*r.witness_free_value, 0);
  const Rational q1 = WitnessValue(*r.witness, "q1"), q2 = WitnessValue(*r.witness, "q2");
  EXPECT_LE(BarmishRouth(0, q1, q2), 0);
  ASSERT_TRUE(r.search.has_value());
  EXPECT_EQ(r.search->free_values, (std::vector<Rational>{MakeRational(-1, 10), MakeRational(-1, 20), 0}));
  ASSERT_TRUE(r.search->found_at.has_value());
  EXPECT_EQ(*r.search->found_at, 0);
  EXPECT_NE(r.reason.find("g = 0"), std::string::npos) << r.reason;

  FamilyResult stable = AnalyzeWith(Problem(descending, kUnitSquare, Range{MakeRational(-2, 5), MakeRational(-1, 10)}),
                                    Method::kAuto);
  EXPECT_FALSE(stable.robustly_stable.has_value());
  EXPECT_FALSE(stable.witness.has_value());
  EXPECT_EQ(stable.reason.rfind("no counterexample found", 0), 0u) << stable.reason;
  ASSERT_TRUE(stable.search.has_value());
  EXPECT_EQ(stable.search->free_values.size(), 5u);
  EXPECT_FALSE(stable.search->found_at.has_value());
  ASSERT_TRUE(stable.search->best_free_value.has_value());
  EXPECT_LT(stable.search->best_abscissa, 0);
  EXPECT_TRUE(std::any_of(stable.notes.begin(), stable.notes.end(),
                          [](const std::string& n) { return n.find("no stable set in g") == 0; }));
}

// "numeric" on an interval family: the exact verdict stands, the search is a cross-check.
// s² + q s + 1 is Hurwitz iff q > 0 (by hand).
TEST(FamilySearchTest, NumericOnAnIntervalFamilyIsACrossCheck) {
  FamilyResult stable = AnalyzeWith(Problem({"1", "q", "1"}, {{"q", 1, 2}}), Method::kNumeric);
  ASSERT_TRUE(stable.robustly_stable.has_value());
  EXPECT_TRUE(*stable.robustly_stable);
  EXPECT_EQ(stable.method, Method::kKharitonov);
  EXPECT_TRUE(stable.exact);
  ASSERT_TRUE(stable.search.has_value());
  EXPECT_FALSE(stable.search->found);
  const auto has = [](const FamilyResult& r, const std::string& text) {
    return std::any_of(r.notes.begin(), r.notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(has(stable, "cross-check"));
  EXPECT_FALSE(has(stable, "inconsistency"));

  FamilyResult unstable = AnalyzeWith(Problem({"1", "q", "1"}, {{"q", -1, 1}}), Method::kNumeric);
  ASSERT_TRUE(unstable.robustly_stable.has_value());
  EXPECT_FALSE(*unstable.robustly_stable);
  ASSERT_TRUE(unstable.witness.has_value());
  EXPECT_LE(WitnessValue(*unstable.witness, "q"), 0);
  ASSERT_TRUE(unstable.search.has_value());
  EXPECT_TRUE(unstable.search->found);  // the vertex q = −1
  EXPECT_FALSE(has(unstable, "inconsistency"));

  // With a free parameter: s² + g s + 1 on [−1, 1] is stable exactly for g > 0; the first
  // sample g = −1 fails, outside the exact set, so no inconsistency either.
  FamilyResult free = AnalyzeWith(Problem({"1", "g", "1"}, {}, Range{-1, 1}), Method::kNumeric);
  ASSERT_EQ(free.stable_set.size(), 1u);
  EXPECT_TRUE(free.has_stable_set());
  ASSERT_TRUE(free.search.has_value());
  ASSERT_TRUE(free.search->found_at.has_value());
  EXPECT_EQ(*free.search->found_at, -1);
  EXPECT_FALSE(has(free, "inconsistency"));

  // "auto" on the same interval family runs no search.
  EXPECT_FALSE(AnalyzeWith(Problem({"1", "q", "1"}, {{"q", 1, 2}}), Method::kAuto).search.has_value());
}

// --- robustness margins (FamilyOptions::margin; numeric, solvers/numeric/margin.h) ---

// s² + a1 s + a0 is Hurwitz iff a1 > 0 and a0 > 0. With a1 ∈ [1/2, 3/2], a0 ∈ [3/2, 5/2]
// (centre 1, 2; half-widths 1/2, 1/2) scaling by ρ keeps a1 > 0 while ρ < 2 and a0 > 0 while
// ρ < 4: ρ = min(2, 4) = 2. At ρ = 2 the member s² + a0 (a0 ∈ [1, 3]) has roots ±j√a0: a
// crossing at ω ∈ [1, √3].
TEST(FamilyMarginTest, CrossingByHand) {
  FamilyResult r = AnalyzeWith(Problem({"1", "a1", "a0"}, {{"a1", MakeRational(1, 2), MakeRational(3, 2)},
                                                           {"a0", MakeRational(3, 2), MakeRational(5, 2)}}),
                               Method::kAuto, true);
  EXPECT_TRUE(r.margin_requested);
  ASSERT_TRUE(r.margin.has_value());
  ASSERT_TRUE(r.margin->value.has_value());
  EXPECT_NEAR(*r.margin->value, 2, 1e-9);
  EXPECT_EQ(r.margin->cause, MarginCause::kCrossing);
  EXPECT_GE(r.margin->frequency, 1 - 1e-6);
  EXPECT_LE(r.margin->frequency, std::sqrt(3.0) + 1e-6);
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_TRUE(*r.robustly_stable);  // ρ > 1, and the exact verdict agrees
}

// s² + s + a0, a0 ∈ [1, 3]: only a0 moves; it reaches 0 at ρ = 2/1 = 2 (a real root at s = 0).
TEST(FamilyMarginTest, ZeroFrequencyByHand) {
  FamilyResult r = AnalyzeWith(Problem({"1", "1", "a0"}, {{"a0", 1, 3}}), Method::kAuto, true);
  ASSERT_TRUE(r.margin.has_value() && r.margin->value.has_value());
  EXPECT_NEAR(*r.margin->value, 2, 1e-9);
  EXPECT_EQ(r.margin->cause, MarginCause::kZeroFrequency);
  EXPECT_EQ(r.margin->frequency, 0);
}

// (1 + q)s + 1, q ∈ [−1/2, 1/2]: the leading coefficient 1 ± ρ/2 reaches 0 at ρ = 2 (ω = ∞).
TEST(FamilyMarginTest, DegreeDropByHand) {
  FamilyResult r = AnalyzeWith(Problem({"1 + q", "1"}, {{"q", MakeRational(-1, 2), MakeRational(1, 2)}}),
                               Method::kAuto, true);
  ASSERT_TRUE(r.margin.has_value() && r.margin->value.has_value());
  EXPECT_NEAR(*r.margin->value, 2, 1e-9);
  EXPECT_EQ(r.margin->cause, MarginCause::kDegreeDrop);
  EXPECT_TRUE(std::isinf(r.margin->frequency));
}

// s² − s + q: the centre has a negative coefficient: ρ = 0. s² + 2s + 1 has no parameter to
// scale: unbounded. A multilinear family has no margin (a note), and a free parameter is an error.
TEST(FamilyMarginTest, NominalUnstableUnboundedUnsupportedAndFree) {
  FamilyResult bad = AnalyzeWith(Problem({"1", "-1", "q"}, {{"q", 1, 2}}), Method::kAuto, true);
  ASSERT_TRUE(bad.margin.has_value() && bad.margin->value.has_value());
  EXPECT_EQ(*bad.margin->value, 0);
  EXPECT_EQ(bad.margin->cause, MarginCause::kNominalUnstable);

  FamilyResult fixed = AnalyzeWith(Problem({"1", "2", "1"}), Method::kAuto, true);
  ASSERT_TRUE(fixed.margin.has_value());
  EXPECT_FALSE(fixed.margin->value.has_value());
  EXPECT_EQ(fixed.margin->cause, MarginCause::kUnbounded);

  FamilyResult multilinear =
      AnalyzeWith(Problem(BarmishMultilinear("(-1/10)"), kUnitSquare), Method::kAuto, true);
  EXPECT_TRUE(multilinear.margin_requested);
  EXPECT_FALSE(multilinear.margin.has_value());
  EXPECT_TRUE(std::any_of(multilinear.notes.begin(), multilinear.notes.end(), [](const std::string& n) {
    return n.find("no margin") == 0 && n.find("interval or affine") != std::string::npos;
  }));

  FamilyOptions options;
  options.margin = true;
  Status free = AnalyzeError(Problem({"1", "g", "1"}, {}, kWholeLine), options);
  EXPECT_EQ(free.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(free.field(), "margin");

  // Not asked: nothing.
  EXPECT_FALSE(AnalyzeOk(Problem({"1", "q", "1"}, {{"q", 1, 2}})).margin_requested);
}

// --- a free parameter ---

// s² + g s + 1 is Hurwitz iff g > 0: over the whole line the set is (0, ∞).
TEST(AnalyzeFamilyFreeTest, QuadraticOverTheWholeLine) {
  FamilyResult r = AnalyzeOk(Problem({"1", "g", "1"}, {}, kWholeLine));
  ASSERT_EQ(r.stable_set.size(), 1u);
  const FreeInterval& iv = r.stable_set[0];
  EXPECT_TRUE(IsRationalValue(iv.from, 0));
  EXPECT_FALSE(iv.from_closed);
  EXPECT_FALSE(iv.to.has_value());
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_FALSE(*r.robustly_stable);  // g <= 0 is in the range
  ASSERT_TRUE(r.witness_free_value.has_value());
  EXPECT_LE(*r.witness_free_value, 0);
  ASSERT_TRUE(r.witness.has_value());
  EXPECT_FALSE(IsHurwitz(r.witness->polynomial));
}

// s³ + g s² + s + 1: Routh gives g > 0 and g·1 > 1·1, so g > 1.
TEST(AnalyzeFamilyFreeTest, CubicRouthBoundOverTheWholeLine) {
  FamilyResult r = AnalyzeOk(Problem({"1", "g", "1", "1"}, {}, kWholeLine));
  ASSERT_EQ(r.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].from, 1));
  EXPECT_FALSE(r.stable_set[0].from_closed);
  EXPECT_FALSE(r.stable_set[0].to.has_value());
  ASSERT_TRUE(r.witness_free_value.has_value());
  EXPECT_LE(*r.witness_free_value, 1);
  ASSERT_TRUE(r.witness.has_value());
  EXPECT_EQ(r.witness->polynomial, (std::vector<Rational>{1, 1, *r.witness_free_value, 1}));
  EXPECT_FALSE(IsHurwitz(r.witness->polynomial));
}

// Within [2, 5] every g > 1: the whole closed range, robustly stable.
TEST(AnalyzeFamilyFreeTest, CubicOnAStableRangeIsClosedAtBothEnds) {
  FamilyResult r = AnalyzeOk(Problem({"1", "g", "1", "1"}, {}, Range{2, 5}));
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_TRUE(*r.robustly_stable);
  ASSERT_EQ(r.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].from, 2));
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].to, 5));
  EXPECT_TRUE(r.stable_set[0].from_closed);
  EXPECT_TRUE(r.stable_set[0].to_closed);
  EXPECT_TRUE(r.reason.empty());
  EXPECT_FALSE(r.witness.has_value());
}

// Within [0, 5]: (1, 5] — open at the Routh bound, closed at the stable range end. The first
// unstable part is [0, 1]; the witness comes from there.
TEST(AnalyzeFamilyFreeTest, CubicOnARangeAcrossTheBound) {
  FamilyResult r = AnalyzeOk(Problem({"1", "g", "1", "1"}, {}, Range{0, 5}));
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_FALSE(*r.robustly_stable);
  ASSERT_EQ(r.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].from, 1));
  EXPECT_FALSE(r.stable_set[0].from_closed);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].to, 5));
  EXPECT_TRUE(r.stable_set[0].to_closed);
  ASSERT_TRUE(r.witness_free_value.has_value());
  EXPECT_GE(*r.witness_free_value, 0);
  EXPECT_LE(*r.witness_free_value, 1);
  ASSERT_TRUE(r.witness.has_value());
  EXPECT_FALSE(IsHurwitz(r.witness->polynomial));
  EXPECT_NE(r.reason.find("only on part of the range"), std::string::npos);
}

// Other range shapes of the same cubic (g > 1): [1, 3] is open at its unstable end 1;
// (−∞, 3] is analysed as g = 3 − t; [0, 1] holds no stable g; [2, 2] is one stable point.
TEST(AnalyzeFamilyFreeTest, CubicOnOtherRangeShapes) {
  FamilyResult left_end_unstable = AnalyzeOk(Problem({"1", "g", "1", "1"}, {}, Range{1, 3}));
  ASSERT_EQ(left_end_unstable.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(left_end_unstable.stable_set[0].from, 1));
  EXPECT_FALSE(left_end_unstable.stable_set[0].from_closed);
  EXPECT_TRUE(left_end_unstable.stable_set[0].to_closed);
  ASSERT_TRUE(left_end_unstable.witness_free_value.has_value());
  EXPECT_EQ(*left_end_unstable.witness_free_value, 1);  // the only unstable point of [1, 3]

  FamilyResult upper_only = AnalyzeOk(Problem({"1", "g", "1", "1"}, {}, Range{std::nullopt, 3}));
  ASSERT_EQ(upper_only.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(upper_only.stable_set[0].from, 1));
  EXPECT_FALSE(upper_only.stable_set[0].from_closed);
  EXPECT_TRUE(IsRationalValue(upper_only.stable_set[0].to, 3));
  EXPECT_TRUE(upper_only.stable_set[0].to_closed);

  FamilyResult none = AnalyzeOk(Problem({"1", "g", "1", "1"}, {}, Range{0, 1}));
  EXPECT_TRUE(none.stable_set.empty());
  ASSERT_TRUE(none.robustly_stable.has_value());
  EXPECT_FALSE(*none.robustly_stable);
  EXPECT_NE(none.reason.find("no value of g"), std::string::npos);

  FamilyResult point = AnalyzeOk(Problem({"1", "g", "1", "1"}, {}, Range{2, 2}));
  ASSERT_TRUE(point.robustly_stable.has_value());
  EXPECT_TRUE(*point.robustly_stable);
  ASSERT_EQ(point.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(point.stable_set[0].from, 2));
  EXPECT_TRUE(IsRationalValue(point.stable_set[0].to, 2));
}

// s + 1 − g² is Hurwitz iff |g| < 1: the two half-line analyses meet through the stable g = 0.
// With the range (−∞, 1/2] the set is (−1, 1/2].
TEST(AnalyzeFamilyFreeTest, NegativeSideAndZeroAreJoined) {
  FamilyResult r = AnalyzeOk(Problem({"1", "1 - g^2"}, {}, kWholeLine));
  ASSERT_EQ(r.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].from, -1));
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].to, 1));
  EXPECT_FALSE(r.stable_set[0].from_closed);
  EXPECT_FALSE(r.stable_set[0].to_closed);

  FamilyResult half = AnalyzeOk(Problem({"1", "1 - g^2"}, {}, Range{std::nullopt, MakeRational(1, 2)}));
  ASSERT_EQ(half.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(half.stable_set[0].from, -1));
  EXPECT_TRUE(IsRationalValue(half.stable_set[0].to, MakeRational(1, 2)));
  EXPECT_TRUE(half.stable_set[0].to_closed);

  // s − g: stable iff g < 0, so (−∞, 0), open at 0 (the member s is not Hurwitz).
  FamilyResult negative = AnalyzeOk(Problem({"1", "-g"}, {}, kWholeLine));
  ASSERT_EQ(negative.stable_set.size(), 1u);
  EXPECT_FALSE(negative.stable_set[0].from.has_value());
  EXPECT_TRUE(IsRationalValue(negative.stable_set[0].to, 0));
  EXPECT_FALSE(negative.stable_set[0].to_closed);
}

// s² + (g − 1)²s + 1 fails only at g = 1: two intervals, and the witness is that one point.
// s² + (g² − 2)²s + 1 fails only at ±√2: no rational witness exists.
TEST(AnalyzeFamilyFreeTest, IsolatedUnstableValues) {
  FamilyResult one = AnalyzeOk(Problem({"1", "(g - 1)^2", "1"}, {}, kWholeLine));
  ASSERT_EQ(one.stable_set.size(), 2u);
  EXPECT_FALSE(one.stable_set[0].from.has_value());
  EXPECT_TRUE(IsRationalValue(one.stable_set[0].to, 1));
  EXPECT_TRUE(IsRationalValue(one.stable_set[1].from, 1));
  EXPECT_FALSE(one.stable_set[1].to.has_value());
  ASSERT_TRUE(one.witness_free_value.has_value());
  EXPECT_EQ(*one.witness_free_value, 1);
  ASSERT_TRUE(one.witness.has_value());
  EXPECT_FALSE(IsHurwitz(one.witness->polynomial));

  FamilyResult roots = AnalyzeOk(Problem({"1", "(g^2 - 2)^2", "1"}, {}, kWholeLine));
  ASSERT_EQ(roots.stable_set.size(), 3u);
  const Polynomial x2_minus_2(std::vector<Rational>{-2, 0, 1});
  ASSERT_TRUE(roots.stable_set[0].to.has_value());
  EXPECT_EQ(roots.stable_set[0].to->value.defining_polynomial(), x2_minus_2);
  EXPECT_LT(roots.stable_set[0].to->value.upper(), 0);  // −√2
  EXPECT_EQ(Compare(roots.stable_set[0].to->value, roots.stable_set[1].from->value), 0);
  EXPECT_EQ(roots.stable_set[2].from->value.defining_polynomial(), x2_minus_2);
  EXPECT_GT(roots.stable_set[2].from->value.lower(), 0);  // +√2
  ASSERT_TRUE(roots.robustly_stable.has_value());
  EXPECT_FALSE(*roots.robustly_stable);
  EXPECT_FALSE(roots.witness.has_value());
}

// Interval coefficient and free parameter: s³ + g s² + c s + 1 with c ∈ [1, 2] needs g > 0 and
// g·c > 1 for every c, so g > 1 (the worst c is 1).
TEST(AnalyzeFamilyFreeTest, IntervalCoefficientWithAFreeParameter) {
  FamilyResult r = AnalyzeOk(Problem({"1", "g", "c", "1"}, {{"c", 1, 2}}, Range{0, std::nullopt}));
  EXPECT_EQ(r.method, Method::kKharitonov);
  ASSERT_EQ(r.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].from, 1));
  EXPECT_FALSE(r.stable_set[0].to.has_value());
}

// An affine family with a free parameter: s² + (q + g)s + (q − g + 2), q ∈ [1, 2], needs
// g > −q and g < q + 2 for every q: (−1, 3). On [0, ∞): [0, 3).
TEST(AnalyzeFamilyFreeTest, AffineFamilyWithAFreeParameter) {
  FamilyResult r = AnalyzeOk(Problem({"1", "q + g", "q - g + 2"}, {{"q", 1, 2}}, kWholeLine));
  EXPECT_EQ(r.method, Method::kEdge);
  ASSERT_EQ(r.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].from, -1));
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].to, 3));

  FamilyResult half = AnalyzeOk(Problem({"1", "q + g", "q - g + 2"}, {{"q", 1, 2}}, Range{0, std::nullopt}));
  ASSERT_EQ(half.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(half.stable_set[0].from, 0));
  EXPECT_TRUE(half.stable_set[0].from_closed);
  EXPECT_TRUE(IsRationalValue(half.stable_set[0].to, 3));
  EXPECT_FALSE(half.stable_set[0].to_closed);
  ASSERT_TRUE(half.witness_free_value.has_value());
  EXPECT_GE(*half.witness_free_value, 3);
  ASSERT_TRUE(half.witness.has_value());
  EXPECT_FALSE(IsHurwitz(half.witness->polynomial));
}

// The leading coefficient g·q + 1, q ∈ [−1, 1], keeps one sign iff |g| < 1 (the rest is
// s + 1): the set is (−1, 1), and the witness at g = −1 drops degree.
TEST(AnalyzeFamilyFreeTest, DegreeDropDependingOnTheFreeParameter) {
  FamilyResult r = AnalyzeOk(Problem({"g*q + 1", "1", "1"}, {{"q", -1, 1}}, kWholeLine));
  ASSERT_EQ(r.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].from, -1));
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].to, 1));
  ASSERT_TRUE(r.witness.has_value());
  EXPECT_EQ(r.witness->polynomial.back(), 0);
}

// The example of the README: a2 = 3 + q1 − q2 + 2q3 reaches 3 + 0 − 2 − 2 = −1 < 0, so no g
// (which does not even occur) makes the family robustly stable.
TEST(AnalyzeFamilyFreeTest, ReadmeExample) {
  FamilyProblem p = Problem({"1", "3 + q1 - q2 + 2*q3", "c1", "5"},
                            {{"q1", 0, 1}, {"q2", MakeRational(1, 2), 2}, {"q3", -1, 1}, {"c1", 1, 2}},
                            Range{0, std::nullopt});
  FamilyResult r = AnalyzeOk(p);
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_FALSE(*r.robustly_stable);
  EXPECT_TRUE(r.stable_set.empty());
  ASSERT_TRUE(r.witness.has_value());
  const Witness& w = *r.witness;
  const Rational a2 = 3 + WitnessValue(w, "q1") - WitnessValue(w, "q2") + 2 * WitnessValue(w, "q3");
  const Rational a1 = WitnessValue(w, "c1");
  EXPECT_EQ(w.polynomial, (std::vector<Rational>{5, a1, a2, 1}));
  EXPECT_TRUE(a2 <= 0 || a2 * a1 <= 5);  // the cubic's Routh conditions fail
}

// Membership of a rational g in a stable set, from its exact ends and closedness.
bool InSet(const std::vector<FreeInterval>& set, const Rational& g) {
  const AlgebraicNumber x(g);
  for (const auto& iv : set) {
    const bool after = !iv.from || Compare(iv.from->value, x) < 0 || (iv.from_closed && Compare(iv.from->value, x) == 0);
    const bool before = !iv.to || Compare(x, iv.to->value) < 0 || (iv.to_closed && Compare(x, iv.to->value) == 0);
    if (after && before) return true;
  }
  return false;
}

// Property: on random interval and affine cubics in g and two parameters, over random range
// shapes, the stable set contains a rational g exactly when the family with g fixed there (no
// free parameter: no substitution, no mapping back, no merging) is robustly stable, and then
// every vertex at g is Hurwitz. Samples: integers, halves and the rational ends of the set.
TEST(AnalyzeFamilyFreeTest, StableSetAgreesWithPointVerdictsOnRandomFamilies) {
  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> small(-3, 3), positive(1, 4), shape(0, 3), which(0, 2);
  int checked = 0, partial = 0, affine = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<std::string> descending = {"1"};
    for (int k = 2; k >= 0; --k) {
      std::string c = std::to_string(positive(rng)) + " + " + std::to_string(small(rng)) + "*g";
      if (trial % 3 == 0) c += " + " + std::to_string(small(rng)) + "*g^2";
      const int j = which(rng);  // 0: no parameter; 1: q1; 2: q1 and q2 (affine when shared)
      if (j >= 1) c += " + " + std::to_string(positive(rng)) + "*q1";
      if (j == 2 && trial % 2 == 0) c += " - q2*g";
      descending.push_back(c);
    }
    Range range;
    const int lo = small(rng), hi = lo + positive(rng);
    switch (shape(rng)) {
      case 0: range = {lo, hi}; break;
      case 1: range = {lo, std::nullopt}; break;
      case 2: range = {std::nullopt, hi}; break;
      default: range = kWholeLine; break;
    }
    const std::vector<Box> boxes = {{"q1", MakeRational(1, 2), 2}, {"q2", -1, 1}};
    FamilyResult r = AnalyzeOk(Problem(descending, boxes, range));
    ASSERT_TRUE(r.robustly_stable.has_value());
    partial += !r.stable_set.empty() && !*r.robustly_stable;
    affine += r.structure == FamilyStructure::kAffine;
    std::vector<Rational> samples;
    for (int i = -12; i <= 12; ++i) samples.push_back(MakeRational(i, 2));
    for (const auto& iv : r.stable_set) {
      for (const auto* b : {iv.from ? &*iv.from : nullptr, iv.to ? &*iv.to : nullptr}) {
        if (b != nullptr && b->value.is_rational()) samples.push_back(b->value.lower());
      }
    }
    for (const Rational& g : samples) {
      if ((range.first && g < *range.first) || (range.second && g > *range.second)) continue;
      FamilyProblem fixed = Problem(descending, boxes, std::nullopt);
      for (auto& c : fixed.coefficients) {
        std::vector<const Rational*> values(static_cast<std::size_t>(c.num_variables()), nullptr);
        values[1] = &g;
        c = c.Substitute(values);
      }
      FamilyResult at = AnalyzeOk(fixed);
      ASSERT_TRUE(at.robustly_stable.has_value());
      EXPECT_EQ(InSet(r.stable_set, g), *at.robustly_stable)
          << "trial " << trial << " at g = " << ToString(g) << ": " << descending[1] << " | " << descending[2] << " | "
          << descending[3];
      if (*at.robustly_stable) {
        for (const Rational& q1 : {boxes[0].lo, boxes[0].hi}) {
          for (const Rational& q2 : {boxes[1].lo, boxes[1].hi}) {
            std::vector<Rational> vertex;
            for (const auto& c : fixed.coefficients) {
              MultiPolynomial v = c.Substitute({nullptr, nullptr, &q1, &q2});
              vertex.push_back(v.is_zero() ? Rational(0) : v.terms().begin()->second);
            }
            EXPECT_TRUE(IsHurwitz(vertex)) << "trial " << trial << " at g = " << ToString(g);
          }
        }
      }
      ++checked;
    }
    // A witness, when given, is a member at a g of the range and is not Hurwitz.
    if (r.witness) {
      ASSERT_TRUE(r.witness_free_value.has_value());
      EXPECT_FALSE(InSet(r.stable_set, *r.witness_free_value));
      EXPECT_FALSE(IsHurwitz(r.witness->polynomial)) << "trial " << trial;
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_GE(partial, 8);  // the property is not checked on trivial sets only
  EXPECT_GE(affine, 4);
  std::printf("%d samples, %d partial sets, %d affine families\n", checked, partial, affine);
}

// --- published families ---
// Sources checked here: the Polynomial Toolbox 2.5 demo `poldemorobpar` (M. Šebek, Z. Hurák,
// PolyX 2000), whose examples follow the parametric-robustness textbooks; the sixth-order
// interval family of its Examples 2–3 is the one B. R. Barmish, "New Tools for Robustness of
// Linear Systems" (Macmillan 1994) works with. The books themselves were not available here,
// so every expected value below is also derived in the test, by hand or by the test's own
// exact Routh array (RouthHurwitz below, which shares no code with the library's solvers).

// Strict Hurwitz by the Routh array over Q: every first-column entry nonzero, one sign.
// `ascending`: a_0 … a_n, a_n ≠ 0.
bool RouthHurwitz(std::vector<Rational> ascending) {
  std::vector<Rational> a(ascending.rbegin(), ascending.rend());  // descending
  std::vector<Rational> r0, r1;
  for (size_t i = 0; i < a.size(); ++i) (i % 2 == 0 ? r0 : r1).push_back(a[i]);
  const int sign = a[0] > 0 ? 1 : -1;
  for (size_t step = 1; step < a.size(); ++step) {
    if (r1.empty() || r1[0] == 0 || (r1[0] > 0 ? 1 : -1) != sign) return false;
    std::vector<Rational> next;
    for (size_t i = 0; i + 1 < r0.size(); ++i) {
      const Rational below = i + 1 < r1.size() ? r1[i + 1] : Rational(0);
      next.push_back((r1[0] * r0[i + 1] - r0[0] * below) / r1[0]);
    }
    r0 = std::move(r1);
    r1 = std::move(next);
  }
  return true;
}

// The four Kharitonov polynomials of ascending bounds lo/hi (patterns on a_0, a_1, a_2, a_3, …
// repeating: −−++, ++−−, −++−, +−−+), written out here independently of solvers/exact/kharitonov.h.
std::vector<std::vector<Rational>> KharitonovByHand(const std::vector<Rational>& lo, const std::vector<Rational>& hi) {
  const char* patterns[] = {"llhh", "hhll", "lhhl", "hllh"};
  std::vector<std::vector<Rational>> out;
  for (const char* pat : patterns) {
    std::vector<Rational> k;
    for (size_t i = 0; i < lo.size(); ++i) k.push_back(pat[i % 4] == 'l' ? lo[i] : hi[i]);
    out.push_back(k);
  }
  return out;
}

TEST(RouthHurwitzTest, KnownRoots) {
  EXPECT_TRUE(RouthHurwitz({6, 11, 6, 1}));    // (s+1)(s+2)(s+3)
  EXPECT_FALSE(RouthHurwitz({-6, 1, 4, 1}));   // (s−1)(s+2)(s+3)
  EXPECT_FALSE(RouthHurwitz({1, 0, 1}));       // s² + 1: on the axis
  EXPECT_FALSE(RouthHurwitz({4, 1, 4, 1}));    // (s² + 1)(s + 4)
  EXPECT_TRUE(RouthHurwitz({24, 50, 35, 10, 1}));  // (s+1)(s+2)(s+3)(s+4)
}

// Barmish's sixth-order interval family (poldemorobpar Examples 2–3):
// [0.45, 0.55] + [1.95, 2.05]s + [2.95, 3.05]s² + [5.95, 6.05]s³ + [3.95, 4.05]s⁴ + [3.95, 4.05]s⁵ + s⁶.
// Robustly stable: the four Kharitonov polynomials pass the test's Routh array.
const std::vector<std::string> kBarmishSixthOrder = {
    "1", "4 + g*t5/20", "4 + g*t4/20", "6 + g*t3/20", "3 + g*t2/20", "2 + g*t1/20", "1/2 + g*t0/20"};

std::vector<Box> UnitBoxes(int count) {
  std::vector<Box> boxes;
  for (int i = 0; i < count; ++i) boxes.push_back({"t" + std::to_string(i), -1, 1});
  return boxes;
}

// Ascending bounds of the sixth-order family with every interval scaled by r about its centre.
std::pair<std::vector<Rational>, std::vector<Rational>> BarmishBounds(const Rational& r) {
  const std::vector<Rational> centre = {MakeRational(1, 2), 2, 3, 6, 4, 4};
  std::vector<Rational> lo, hi;
  for (const Rational& c : centre) {
    lo.push_back(c - r / 20);
    hi.push_back(c + r / 20);
  }
  lo.push_back(1);
  hi.push_back(1);
  return {lo, hi};
}

TEST(PublishedFamiliesTest, BarmishSixthOrderIntervalFamilyIsRobustlyStable) {
  FamilyProblem p = Problem({"1", "c5", "c4", "c3", "c2", "c1", "c0"},
                            {{"c5", MakeRational(79, 20), MakeRational(81, 20)},
                             {"c4", MakeRational(79, 20), MakeRational(81, 20)},
                             {"c3", MakeRational(119, 20), MakeRational(121, 20)},
                             {"c2", MakeRational(59, 20), MakeRational(61, 20)},
                             {"c1", MakeRational(39, 20), MakeRational(41, 20)},
                             {"c0", MakeRational(9, 20), MakeRational(11, 20)}});
  FamilyResult r = AnalyzeOk(p);
  EXPECT_EQ(r.structure, FamilyStructure::kInterval);
  EXPECT_EQ(r.method, Method::kKharitonov);
  ASSERT_TRUE(r.robustly_stable.has_value());
  EXPECT_TRUE(*r.robustly_stable);
  EXPECT_TRUE(r.exact);

  const auto [lo, hi] = BarmishBounds(1);
  for (const auto& k : KharitonovByHand(lo, hi)) EXPECT_TRUE(RouthHurwitz(k));
}

// The same family with its intervals scaled by a free factor g ≥ 0 (the robustness margin of
// issue 4's Tsypkin–Polyak test): the set is [0, ρ) with ρ ≈ 1.09520, an algebraic number. The
// test's Routh array on the hand-made Kharitonov polynomials brackets it: all four pass at
// 1.0951, one fails at 1.0953.
TEST(PublishedFamiliesTest, BarmishSixthOrderMarginAsAFreeScale) {
  FamilyResult r = AnalyzeOk(Problem(kBarmishSixthOrder, UnitBoxes(6), Range{0, std::nullopt}));
  EXPECT_EQ(r.structure, FamilyStructure::kInterval);
  ASSERT_EQ(r.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].from, 0));
  EXPECT_TRUE(r.stable_set[0].from_closed);
  ASSERT_TRUE(r.stable_set[0].to.has_value());
  EXPECT_FALSE(r.stable_set[0].to_closed);
  const AlgebraicNumber& rho = r.stable_set[0].to->value;
  EXPECT_LT(Compare(AlgebraicNumber(MakeRational(10951, 10000)), rho), 0);
  EXPECT_LT(Compare(rho, AlgebraicNumber(MakeRational(10953, 10000))), 0);

  auto all_pass = [](const Rational& scale) {
    const auto [lo, hi] = BarmishBounds(scale);
    bool ok = true;
    for (const auto& k : KharitonovByHand(lo, hi)) ok = ok && RouthHurwitz(k);
    return ok;
  };
  EXPECT_TRUE(all_pass(MakeRational(10951, 10000)));
  EXPECT_FALSE(all_pass(MakeRational(10953, 10000)));
  // And the bracket is tight to the printed digits: bisect the hand-made test to 1e-12.
  Rational a = MakeRational(10951, 10000), b = MakeRational(10953, 10000);
  while (b - a > MakeRational(1, 1000000000000)) {
    const Rational m = (a + b) / 2;
    (all_pass(m) ? a : b) = m;
  }
  EXPECT_LT(Compare(AlgebraicNumber(a), rho), 0);
  EXPECT_LE(Compare(rho, AlgebraicNumber(b)), 0);
}

// poldemorobpar Example 1: p0 + q·p1 with p0 = s⁴ + 6s³ + 12s² + 10s + 3, p1 = s³ + s; the
// maximal stability interval of q. By hand (quartic Hurwitz: a3·a2·a1 − a3²·a0 − a1²·a4 > 0 and
// all coefficients positive): (6+q)·12·(10+q) − 3(6+q)² − (10+q)² = 8q² + 136q + 512 > 0, i.e.
// q² + 17q + 64 > 0, with q > −6: q > (−17 + √33)/2 ≈ −5.62772, unbounded above.
TEST(PublishedFamiliesTest, PolynomialToolboxStabilityInterval) {
  FamilyResult r = AnalyzeOk(Problem({"1", "6 + g", "12", "10 + g", "3"}, {}, kWholeLine));
  ASSERT_EQ(r.stable_set.size(), 1u);
  const FreeInterval& iv = r.stable_set[0];
  ASSERT_TRUE(iv.from.has_value());
  EXPECT_FALSE(iv.from_closed);
  EXPECT_FALSE(iv.to.has_value());
  // (−17 + √33)/2 is the larger root of q² + 17q + 64: check the defining polynomial's sign
  // change across the reported end, and its digits.
  EXPECT_NEAR(iv.from->value.ToDouble(), (-17 + std::sqrt(33.0)) / 2, 1e-12);
  EXPECT_EQ(SignAt(Polynomial({64, 17, 1}), iv.from->value), 0);
}

// poldemorobpar Example 5 (the affine family the issue quotes, "3 + q1 − q2 + 2·q3"):
// (3 + q1 − q2 + 2q3) + (3 + 3q1 + q2 + q3)s + (3 + 3q1 − 3q2 + q3)s² + (1 + 2q1 − q2 + 2q3)s³,
// |qi| ≤ 0.245. The demo concludes "robustly stable" from value sets plotted for ω ∈ [0, 1.5];
// that test assumes the degree does not drop, and here it does: the leading coefficient ranges
// over 1 ± 5·0.245 ∋ 0. The member q = (−0.245, 0.245, −0.245) has a3 = −0.225 < 0 < a0 = 2.02,
// so a real positive root (Descartes / sign of p(0) vs p(+∞)). Not robustly stable.
TEST(PublishedFamiliesTest, PolynomialToolboxAffineExampleDropsDegree) {
  const std::vector<std::string> descending = {"1 + 2*q1 - q2 + 2*q3", "3 + 3*q1 - 3*q2 + q3", "3 + 3*q1 + q2 + q3",
                                               "3 + q1 - q2 + 2*q3"};
  const Rational r = MakeRational(49, 200);
  FamilyResult result = AnalyzeOk(Problem(descending, {{"q1", -r, r}, {"q2", -r, r}, {"q3", -r, r}}));
  EXPECT_EQ(result.structure, FamilyStructure::kAffine);
  ASSERT_TRUE(result.robustly_stable.has_value());
  EXPECT_FALSE(*result.robustly_stable);
  EXPECT_TRUE(result.exact);
  EXPECT_NE(result.reason.find("degree drop"), std::string::npos) << result.reason;
  ASSERT_TRUE(result.witness.has_value());
  const Rational q1 = WitnessValue(*result.witness, "q1"), q2 = WitnessValue(*result.witness, "q2"),
                 q3 = WitnessValue(*result.witness, "q3");
  EXPECT_LE(1 + 2 * q1 - q2 + 2 * q3, 0);  // the witness's leading coefficient has left (0, ∞)

  const Rational a3 = 1 - 2 * r - r - 2 * r, a0 = 3 - r - r - 2 * r;  // the member named above
  EXPECT_LT(a3, 0);
  EXPECT_GT(a0, 0);
}

// The same family with |qi| ≤ g: robustly stable exactly for g ∈ [0, 1/5). At 1/5 the vertex
// (−1, 1, −1)·g zeroes the leading coefficient; below it the test checks, on a 5×5×5 grid of
// the box at g = 199/1000, the cubic Routh conditions by hand (a3, a2, a1, a0 > 0, a2·a1 > a3·a0).
TEST(PublishedFamiliesTest, PolynomialToolboxAffineExampleMarginIsOneFifth) {
  const std::vector<std::string> descending = {"1 + g*(2*t1 - t2 + 2*t3)", "3 + g*(3*t1 - 3*t2 + t3)",
                                               "3 + g*(3*t1 + t2 + t3)", "3 + g*(t1 - t2 + 2*t3)"};
  FamilyResult r = AnalyzeOk(Problem(descending, {{"t1", -1, 1}, {"t2", -1, 1}, {"t3", -1, 1}}, Range{0, std::nullopt}));
  EXPECT_EQ(r.method, Method::kEdge);
  ASSERT_EQ(r.stable_set.size(), 1u);
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].from, 0));
  EXPECT_TRUE(IsRationalValue(r.stable_set[0].to, MakeRational(1, 5)));
  EXPECT_FALSE(r.stable_set[0].to_closed);

  const Rational g = MakeRational(199, 1000);
  int members = 0;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      for (int k = -2; k <= 2; ++k) {
        const Rational q1 = g * i / 2, q2 = g * j / 2, q3 = g * k / 2;
        const Rational a3 = 1 + 2 * q1 - q2 + 2 * q3, a2 = 3 + 3 * q1 - 3 * q2 + q3, a1 = 3 + 3 * q1 + q2 + q3,
                       a0 = 3 + q1 - q2 + 2 * q3;
        EXPECT_TRUE(a3 > 0 && a2 > 0 && a1 > 0 && a0 > 0 && a2 * a1 > a3 * a0) << i << j << k;
        ++members;
      }
    }
  }
  EXPECT_EQ(members, 125);
  EXPECT_EQ(1 + MakeRational(1, 5) * (2 * -1 - 1 + 2 * -1), 0);  // the vertex at g = 1/5
}

// --- invalid problems ---

TEST(AnalyzeFamilyErrorTest, EachWithItsDomainPath) {
  FamilyProblem empty;
  EXPECT_EQ(AnalyzeError(empty).field(), "coefficients");

  std::vector<std::string> many(42, "1");
  Status degree = AnalyzeError(Problem(many));
  EXPECT_EQ(degree.code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(degree.field(), "coefficients");

  FamilyProblem reversed = Problem({"1", "q", "1"}, {{"q", 2, 1}});
  EXPECT_EQ(AnalyzeError(reversed).field(), "parameters.q");

  FamilyProblem clash = Problem({"1", "q", "1"}, {{"q", 1, 2}}, kWholeLine);
  clash.free->name = "q";
  EXPECT_EQ(AnalyzeError(clash).field(), "free.name");

  FamilyProblem backwards_range = Problem({"1", "g", "1"}, {}, Range{3, 2});
  EXPECT_EQ(AnalyzeError(backwards_range).field(), "free.range");

  FamilyProblem zero_lead = Problem({"q - q", "1"}, {{"q", 1, 2}});
  EXPECT_EQ(AnalyzeError(zero_lead).field(), "coefficients[s^1]");

  FamilyProblem undeclared_free = Problem({"1", "g", "1"});
  EXPECT_EQ(AnalyzeError(undeclared_free).field(), "coefficients[s^1]");

  std::vector<Box> thirteen;
  std::string sum = "1";
  for (int j = 0; j < 13; ++j) {
    thirteen.push_back({"q" + std::to_string(j), 1, 2});
    sum += " + q" + std::to_string(j);
  }
  Status parameters = AnalyzeError(Problem({"1", sum, "1"}, thirteen));
  EXPECT_EQ(parameters.code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(parameters.field(), "parameters");

  // Affine with 11 parameters: above the Edge theorem's limit of 10.
  std::vector<Box> eleven(thirteen.begin(), thirteen.begin() + 11);
  std::string again = "1";
  for (int j = 0; j < 11; ++j) again += " + q" + std::to_string(j);
  Status edges = AnalyzeError(Problem({"1", again, again}, eleven));
  EXPECT_EQ(edges.code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(edges.field(), "parameters");

  FamilyOptions passed;  // a deadline already passed is not invalid input
  passed.deadline = Deadline::In(std::chrono::milliseconds(0));
  EXPECT_EQ(AnalyzeError(Problem({"1", "1"}), passed).code(), StatusCode::kDeadlineExceeded);
}

}  // namespace
}  // namespace dob
