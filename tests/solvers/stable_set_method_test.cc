// The one seam for stable-set methods (solvers/stable_set_method.h): the chooser's table, each
// method's own limits, and the generic answer with per-method details.
#include "solvers/stable_set_method.h"

#include <gtest/gtest.h>

#include "tests/solvers/family_builder.h"

namespace dob {
namespace {

using testing::FamilyFrom;

TEST(ChooseMethodTest, AutoPicksTheExactMethodForTheStructure) {
  EXPECT_EQ(ChooseMethod(Method::kAuto, FamilyStructure::kInterval), Method::kKharitonov);
  EXPECT_EQ(ChooseMethod(Method::kAuto, FamilyStructure::kAffine), Method::kEdge);
  for (Method m : {Method::kKharitonov, Method::kEdge, Method::kNumeric}) {
    EXPECT_EQ(ChooseMethod(m, FamilyStructure::kInterval), m);
    EXPECT_EQ(ChooseMethod(m, FamilyStructure::kAffine), m);
  }
  for (Method m : {Method::kAuto, Method::kKharitonov, Method::kEdge, Method::kNumeric}) {
    EXPECT_FALSE(ChooseMethod(m, FamilyStructure::kMultilinear).has_value());
    EXPECT_FALSE(ChooseMethod(m, FamilyStructure::kPolynomial).has_value());
  }
}

// m parameters, one per coefficient of s^m + … + 1 (an interval family).
PolynomialFamily IntervalFamilyIn(int m) {
  std::vector<std::string> coefficients = {"1"}, names;
  std::vector<std::pair<Rational, Rational>> boxes;
  for (int j = 1; j <= m; ++j) {
    names.push_back("q" + std::to_string(j));
    boxes.emplace_back(1, 2);
    coefficients.push_back("q" + std::to_string(j));
  }
  return FamilyFrom(coefficients, names, boxes);
}

TEST(StableSetMethodTest, OnlyTheEdgeTheoremHasAParameterLimit) {
  ProblemLimits limits;
  limits.max_edge_parameters = 3;
  const PolynomialFamily f = IntervalFamilyIn(4);
  const Status edge = StableSetMethodFor(Method::kEdge).CheckLimits(f, limits);
  EXPECT_EQ(edge.code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(edge.message(), "4 uncertain parameters; the Edge theorem analyses m·2^(m−1) = 32 edges, and the limit "
                            "for it is 3 parameters");
  EXPECT_TRUE(edge.field().empty());  // the caller names where the family came from
  EXPECT_TRUE(StableSetMethodFor(Method::kEdge).CheckLimits(IntervalFamilyIn(3), limits).ok());
  EXPECT_TRUE(StableSetMethodFor(Method::kKharitonov).CheckLimits(f, limits).ok());
  EXPECT_TRUE(StableSetMethodFor(Method::kNumeric).CheckLimits(f, limits).ok());
}

// s² + q·s + 1, q ∈ [1, 2], free of g0: Hurwitz for every member, so every method's set is all of
// (0, ∞); each reports its own details, and only the numeric one is not exact.
TEST(StableSetMethodTest, EachMethodAnswersWithItsOwnDetails) {
  const PolynomialFamily f = FamilyFrom({"1", "q", "1"}, {"q"}, {{1, 2}});
  const StableSetMethodOptions options;
  StatusOr<StableSetOfFamily> k = StableSetMethodFor(Method::kKharitonov).Run(f, FamilyStructure::kInterval, options);
  ASSERT_TRUE(k.ok()) << k.status().message();
  EXPECT_EQ(k->method, Method::kKharitonov);
  EXPECT_TRUE(k->exact);
  EXPECT_FALSE(k->conservative);
  EXPECT_TRUE(std::holds_alternative<KharitonovDetails>(k->details));
  ASSERT_NE(k->set.LowerBound(), nullptr);
  EXPECT_EQ(k->set.LowerBound()->value.lower(), 0);
  for (const auto& iv : k->set.intervals) {
    for (const auto& c : iv.from.conditions) EXPECT_FALSE(c.loop.has_value());  // a family has no loop
  }
  // The same family read as affine: Kharitonov on its hull is only sufficient.
  EXPECT_TRUE(StableSetMethodFor(Method::kKharitonov).Run(f, FamilyStructure::kAffine, options)->conservative);

  StatusOr<StableSetOfFamily> e = StableSetMethodFor(Method::kEdge).Run(f, FamilyStructure::kInterval, options);
  ASSERT_TRUE(e.ok()) << e.status().message();
  ASSERT_TRUE(std::holds_alternative<EdgeDetails>(e->details));
  EXPECT_EQ(std::get<EdgeDetails>(e->details).vertices, 2);
  EXPECT_EQ(std::get<EdgeDetails>(e->details).edges, 1);
  EXPECT_EQ(e->numeric(), nullptr);

  StatusOr<StableSetOfFamily> n = StableSetMethodFor(Method::kNumeric).Run(f, FamilyStructure::kInterval, options);
  ASSERT_TRUE(n.ok()) << n.status().message();
  EXPECT_FALSE(n->exact);
  ASSERT_NE(n->numeric(), nullptr);
  EXPECT_TRUE(n->set.empty());
  ASSERT_TRUE(n->numeric()->bound.g_lower.has_value());
  EXPECT_EQ(*n->numeric()->bound.g_lower, 0);  // stable from the scan's start on: all of (0, ∞)
}

}  // namespace
}  // namespace dob
