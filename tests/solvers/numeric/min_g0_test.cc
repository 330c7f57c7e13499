// Tests of solvers/numeric/min_g0.h: NLopt and Ipopt on the least robustly stable g0 of the paper's
// loops agree with the exact values (reference.h, docs/ARCHITECTURE.md §7) and with each other.
#include "solvers/numeric/min_g0.h"

#include <gtest/gtest.h>

#include "core/loop.h"
#include "tests/core/test_problems.h"
#include "tests/solvers/reference.h"

namespace dob {
namespace {

void ExpectBothFind(const PolynomialFamily& f, double exact) {
  StatusOr<PreparedMargin> prepared = PrepareMargin(f);
  ASSERT_TRUE(prepared.ok());
  const NumericBound bound = NumericGLower(*prepared);
  ASSERT_TRUE(bound.g_lower && bound.unstable_below);
  StatusOr<std::vector<MinG0Result>> r = MinimumStableG0(*prepared, bound, NumericBoundOptions{});
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->size(), 2u);
  for (const MinG0Result& m : *r) {
    ASSERT_TRUE(m.g0.has_value()) << m.solver << ": " << m.message;
    EXPECT_NEAR(*m.g0, exact, 1e-6 * exact) << m.solver << ": " << m.message;
    EXPECT_GT(m.evaluations, 0);
  }
  EXPECT_NE((*r)[0].solver.find("nlopt"), std::string::npos);
  EXPECT_NE((*r)[1].solver.find("ipopt"), std::string::npos);
  EXPECT_NEAR(*(*r)[0].g0, *(*r)[1].g0, 1e-6 * exact);
}

TEST(MinimumStableG0Test, PaperIntervalLoops) {
  const DobLoops loops = BuildLoopFamilies(testing::PaperProblem());
  ExpectBothFind(loops.inner.reduced, testing::PaperInnerGLower());
  ExpectBothFind(loops.outer.reduced, testing::PaperOuterGLower());
}

TEST(MinimumStableG0Test, PaperAffineLoops) {
  const DobLoops loops = BuildLoopFamilies(testing::PaperProblem(true));
  ExpectBothFind(loops.inner.reduced, testing::PaperAffineInnerGLower());
  ExpectBothFind(loops.outer.reduced, testing::PaperAffineOuterGLower());
}

TEST(MinimumStableG0Test, NothingToCrossCheck) {
  StatusOr<std::vector<MinG0Result>> r = MinimumStableG0(PreparedMargin{}, NumericBound{}, NumericBoundOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
}

// The cross-check's runs keep the request's deadline: one already passed is DeadlineExceeded
// (waiting for NLopt's lock), never a result.
TEST(MinimumStableG0Test, PassedDeadlineIsAStatus) {
  const DobLoops loops = BuildLoopFamilies(testing::PaperProblem());
  StatusOr<PreparedMargin> prepared = PrepareMargin(loops.inner.reduced);
  ASSERT_TRUE(prepared.ok());
  const NumericBound bound = NumericGLower(*prepared);
  MinG0Options options;
  options.deadline = Deadline::In(std::chrono::milliseconds(0));
  StatusOr<std::vector<MinG0Result>> r = MinimumStableG0(*prepared, bound, NumericBoundOptions{}, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
}

}  // namespace
}  // namespace dob
