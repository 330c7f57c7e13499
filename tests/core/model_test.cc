// Domain checks of core/model.h: controller reduction and the validation errors with pointers.
#include "core/model.h"

#include <gtest/gtest.h>

#include "tests/core/test_problems.h"

namespace dob {
namespace {

using testing::PaperProblem;

TEST(ControllerTest, PidWithoutIntegralIsPd) {
  Controller pd = Controller::Pid(10, 0, Rational(1, 2));
  EXPECT_EQ(pd.denominator, Polynomial({1}));  // Cd = 1, not s
  EXPECT_EQ(pd.numerator, Polynomial({10, Rational(1, 2)}));
  Controller pid = Controller::Pid(10, 30, Rational(1, 2));
  EXPECT_EQ(pid.denominator, Polynomial({0, 1}));
  EXPECT_EQ(pid.numerator, Polynomial({30, 10, Rational(1, 2)}));
}

TEST(ValidateProblemTest, PaperProblemIsValid) {
  EXPECT_TRUE(ValidateProblem(PaperProblem(), {}).ok());
  EXPECT_TRUE(ValidateProblem(PaperProblem(true), {}).ok());
}

TEST(ValidateProblemTest, CommonFactorInNominalModel) {
  DobProblem p = PaperProblem();
  p.nominal.numerator = Polynomial({2, 1});         // s + 2
  p.nominal.denominator = Polynomial({2, 3, 1});    // (s + 1)(s + 2)
  Status s = ValidateProblem(p, {});
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.field(), "nominal");
  EXPECT_NE(s.message().find("s + 2"), std::string::npos) << s.message();
}

TEST(ValidateProblemTest, ZeroLeadingPlantCoefficientNamesTheField) {
  DobProblem p = PaperProblem();
  p.plant.denominator.ascending.back() = testing::Exact(0);
  Status s = ValidateProblem(p, {});
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.field(), "plant.denominator[s^2]");  // by power of s: the wire's index is proto's
}

TEST(ValidateProblemTest, Limits) {
  DobProblem p = PaperProblem();
  ProblemLimits limits;
  limits.max_parameters = 2;
  EXPECT_EQ(ValidateProblem(p, limits).code(), StatusCode::kLimitExceeded);
  limits = {};
  limits.max_degree = 4;  // the outer loop has degree 5 before the common factor is removed
  EXPECT_EQ(ValidateProblem(p, limits).code(), StatusCode::kLimitExceeded);
  p = PaperProblem();
  p.dob.order = 0;
  EXPECT_EQ(ValidateProblem(p, {}).field(), "dob.order");
  p = PaperProblem();
  p.require.clear();
  EXPECT_EQ(ValidateProblem(p, {}).field(), "require");
  p = PaperProblem();
  p.controller.denominator = Polynomial();
  EXPECT_EQ(ValidateProblem(p, {}).field(), "controller.denominator");
}

}  // namespace
}  // namespace dob
