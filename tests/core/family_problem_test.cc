// A family given directly (core/family_problem.h): what its validation refuses, with the field,
// and how BuildFamily substitutes constants and drops unused parameters.
#include "core/family_problem.h"

#include <gtest/gtest.h>

#include "tests/core/family_problems.h"

namespace dob {
namespace {

using testing::Problem;

TEST(ValidateFamilyProblemTest, RefusesWithTheField) {
  const ProblemLimits limits;
  EXPECT_TRUE(ValidateFamilyProblem(Problem({"1", "q", "1"}, {{"q", 1, 2}}), limits).ok());
  const Status zero_lead = ValidateFamilyProblem(Problem({"0", "1", "1"}), limits);
  EXPECT_EQ(zero_lead.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(zero_lead.field(), "coefficients[s^2]");  // by power of s: the wire's index is proto's
  // Zero as written, before constants are substituted: q1 − q1 (moved here from the decoder's test).
  const Status cancelled = ValidateFamilyProblem(Problem({"q1 - q1", "1"}, {{"q1", 0, 1}}), limits);
  EXPECT_EQ(cancelled.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(cancelled.field(), "coefficients[s^1]");
  EXPECT_NE(cancelled.message().find("leading coefficient is zero"), std::string::npos) << cancelled.message();
  const Status backwards = ValidateFamilyProblem(Problem({"1", "q", "1"}, {{"q", 2, 1}}), limits);
  EXPECT_EQ(backwards.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(backwards.field(), "parameters.q");
  FamilyProblem same_name = Problem({"1", "q", "1"}, {{"q", 1, 2}});
  same_name.parameters.push_back(same_name.parameters[0]);  // names are checked before the coefficients
  const Status twice = ValidateFamilyProblem(same_name, limits);
  EXPECT_NE(twice.message().find("used twice"), std::string::npos) << twice.message();
  const Status undeclared = ValidateFamilyProblem(Problem({"1", "g", "1"}), limits);
  EXPECT_EQ(undeclared.field(), "coefficients[s^1]");
  ProblemLimits small;
  small.max_degree = 1;
  EXPECT_EQ(ValidateFamilyProblem(Problem({"1", "1", "1"}), small).code(), StatusCode::kLimitExceeded);
}

// s² + c·s + q·r, c = [3, 3] a constant, r in no coefficient: c is substituted, r dropped (a note).
TEST(BuildFamilyTest, SubstitutesConstantsAndDropsUnusedParameters) {
  std::vector<std::string> notes;
  const PolynomialFamily f = BuildFamily(Problem({"1", "c", "q"}, {{"c", 3, 3}, {"q", 1, 2}, {"r", 0, 1}}), notes);
  ASSERT_EQ(f.parameters.size(), 1u);
  EXPECT_EQ(f.parameters[0].name, "q");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("r occurs in no coefficient"), std::string::npos) << notes[0];
  EXPECT_EQ(f.coefficients[1], MultiPolynomial::Constant(f.num_variables(), 3));
}

}  // namespace
}  // namespace dob
