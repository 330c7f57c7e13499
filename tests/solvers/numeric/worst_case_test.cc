// Tests of solvers/numeric/worst_case.h. The families and their answers are derived by hand; every
// witness is re-checked here by the cubic's Routh conditions written out in the test.
#include "solvers/numeric/worst_case.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "polynomial/expression.h"
#include "tests/deadline_bounds.h"
#include "tests/solvers/family_builder.h"

namespace dob {
namespace {

using testing::FamilyFrom;

Rational Value(const Witness& w, const std::string& name) {
  for (const auto& [n, v] : w.parameters) {
    if (n == name) return v;
  }
  ADD_FAILURE() << name;
  return 0;
}

// B. R. Barmish's multilinear example (ECE 717, University of Wisconsin–Madison):
// s³ + (1+q1+q2)s² + (1+q1+q2)s + (1/2 + ε + 3q1 + 3q2 + 2q1q2), q ∈ [0, 1]². By hand, the
// cubic's Routh condition a2·a1 − a3·a0 = 1/2 − ε − q1 − q2 + q1² + q2², which is 1/2 − ε at
// every vertex, at least 1/4 − ε on every edge, and −ε at the centre (1/2, 1/2). With ε = 1/10:
// vertices and edges Hurwitz, the centre not — the search must find a verified unstable member.
TEST(WorstCaseTest, MultilinearFamilyWithStableVerticesAndEdges) {
  const PolynomialFamily f = FamilyFrom({"1", "1 + q1 + q2", "1 + q1 + q2", "1/2 + 1/10 + 3*q1 + 3*q2 + 2*q1*q2"},
                                        {"q1", "q2"}, {{0, 1}, {0, 1}});
  StatusOr<WorstCaseResult> r = SearchDestabilisingMember(f, 0);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->witness.has_value()) << r->message;
  const Rational q1 = Value(*r->witness, "q1"), q2 = Value(*r->witness, "q2");
  EXPECT_TRUE(q1 >= 0 && q1 <= 1 && q2 >= 0 && q2 <= 1);
  EXPECT_LE(MakeRational(1, 2) - MakeRational(1, 10) - q1 - q2 + q1 * q1 + q2 * q2, 0);  // Routh fails by hand
  EXPECT_FALSE(r->witness->violates.empty());
  EXPECT_GE(r->best_abscissa, 0);
}

// The same family with ε = −1/10 is robustly stable (a2·a1 − a3·a0 ≥ 1/10 everywhere): no witness,
// and the message says it is evidence, not proof.
TEST(WorstCaseTest, StableMultilinearFamilyGivesNoWitness) {
  const PolynomialFamily f = FamilyFrom({"1", "1 + q1 + q2", "1 + q1 + q2", "1/2 - 1/10 + 3*q1 + 3*q2 + 2*q1*q2"},
                                        {"q1", "q2"}, {{0, 1}, {0, 1}});
  StatusOr<WorstCaseResult> r = SearchDestabilisingMember(f, 0);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->witness.has_value());
  EXPECT_LT(r->best_abscissa, 0);
  EXPECT_GT(r->evaluations, 100);
  EXPECT_NE(r->message.find("not a proof"), std::string::npos);
  // Reproducible: the same seed, the same search.
  StatusOr<WorstCaseResult> again = SearchDestabilisingMember(f, 0);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->best_point, r->best_point);
  EXPECT_EQ(again->evaluations, r->evaluations);
}

// Polynomial dependence: s² + (q² − q + 1/8)s + 1, q ∈ [0, 1]: the s coefficient is −1/8 at q = 1/2
// (by hand), positive at both ends — a vertex check would miss it.
TEST(WorstCaseTest, PolynomialDependenceInsideTheBox) {
  const PolynomialFamily f = FamilyFrom({"1", "q^2 - q + 1/8", "1"}, {"q"}, {{0, 1}});
  StatusOr<WorstCaseResult> r = SearchDestabilisingMember(f, 0);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->witness.has_value()) << r->message;
  const Rational q = Value(*r->witness, "q");
  EXPECT_LE(q * q - q + MakeRational(1, 8), 0);
}

// The deadline covers every stage. A stable cubic in m parameters, with S = 1 + Σq ≥ 1,
// s³ + 3S⁴s² + 3S⁴s + S⁴ with q ∈ [0, 1]^m (a2·a1 = 9S⁸ > S⁴ = a0 by hand), gives no witness
// (each coefficient has C(m+4, 4) terms, so a member costs tens of microseconds), so without a deadline the search runs all its stages; with 1 ms it must stop with
// DeadlineExceeded — in the 2^10 vertices for m = 10, in NLopt for m = 12 (no vertices) — and
// never claim "no destabilising member found" for a search it cut short.
PolynomialFamily StableCubicIn(int m) {
  std::string sum = "1";
  std::vector<std::string> names;
  std::vector<std::pair<Rational, Rational>> boxes;
  for (int j = 1; j <= m; ++j) {
    names.push_back("q" + std::to_string(j));
    boxes.emplace_back(0, 1);
    sum += " + q" + std::to_string(j);
  }
  const std::string s4 = "(" + sum + ")^4";
  return FamilyFrom({"1", "3*" + s4, "3*" + s4, s4}, names, boxes);
}

TEST(WorstCaseTest, DeadlineStopsTheVertexStage) {
  const PolynomialFamily f = StableCubicIn(10);
  StatusOr<WorstCaseResult> full = SearchDestabilisingMember(f, 0);
  ASSERT_TRUE(full.ok());
  EXPECT_FALSE(full->witness.has_value());
  EXPECT_GT(full->evaluations, 1024);
  WorstCaseOptions o;
  o.deadline = Deadline::In(std::chrono::milliseconds(1));
  StatusOr<WorstCaseResult> cut = SearchDestabilisingMember(f, 0, o);
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.status().code(), StatusCode::kDeadlineExceeded) << cut.status().message();
  EXPECT_NE(cut.status().message().find("vertices"), std::string::npos) << cut.status().message();
}

// The message says what ran: with 10 parameters the centre and the 2^10 vertices, with 12 the
// centre only (the vertices are skipped above 10), then NLopt.
TEST(WorstCaseTest, MessageSaysWhatRan) {
  WorstCaseOptions o;
  o.max_evaluations = 200;
  StatusOr<WorstCaseResult> ten = SearchDestabilisingMember(StableCubicIn(10), 0, o);
  ASSERT_TRUE(ten.ok()) << ten.status().message();
  EXPECT_NE(ten->message.find("the centre and the vertices, then NLopt"), std::string::npos) << ten->message;
  StatusOr<WorstCaseResult> twelve = SearchDestabilisingMember(StableCubicIn(12), 0, o);
  ASSERT_TRUE(twelve.ok()) << twelve.status().message();
  EXPECT_EQ(twelve->message.find("the centre and the vertices"), std::string::npos) << twelve->message;
  EXPECT_NE(twelve->message.find("vertices skipped above 10 parameters"), std::string::npos) << twelve->message;
  EXPECT_EQ(twelve->solver.rfind("centre,", 0), 0u) << twelve->solver;
}

TEST(WorstCaseTest, DeadlineStopsTheOptimiser) {
  const PolynomialFamily f = StableCubicIn(12);
  WorstCaseOptions o;
  o.deadline = Deadline::In(std::chrono::milliseconds(1));
  StatusOr<WorstCaseResult> cut = SearchDestabilisingMember(f, 0, o);
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.status().code(), StatusCode::kDeadlineExceeded) << cut.status().message();
}

// A client that leaves stops the search wherever it is — here in NLopt, with a budget of a
// million evaluations (minutes) — within the slack, and the Status says why.
TEST(WorstCaseTest, CancellationStopsTheSearch) {
  const PolynomialFamily f = StableCubicIn(12);
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  WorstCaseOptions o;
  o.max_evaluations = 1000000;
  o.deadline = Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled);
  std::thread client([cancelled] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    cancelled->store(true);
  });
  const auto start = std::chrono::steady_clock::now();
  StatusOr<WorstCaseResult> cut = SearchDestabilisingMember(f, 0, o);
  const double ms = testing::MillisecondsSince(start);
  client.join();
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(cut.status().message().find("client went away"), std::string::npos) << cut.status().message();
  EXPECT_LT(ms, 100.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

}  // namespace
}  // namespace dob
