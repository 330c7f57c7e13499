// Structure classification and common-factor splitting of core/family.h.
#include "core/family.h"

#include <gtest/gtest.h>

namespace dob {
namespace {

namespace fv = family_variable;

// A family in (s, g0, q1, q2) from a MultiPolynomial built by the test.
struct Vars {
  MultiPolynomial s = MultiPolynomial::Variable(4, fv::kS);
  MultiPolynomial g = MultiPolynomial::Variable(4, fv::kG0);
  MultiPolynomial q1 = MultiPolynomial::Variable(4, fv::kFirstParameter);
  MultiPolynomial q2 = MultiPolynomial::Variable(4, fv::kFirstParameter + 1);
  MultiPolynomial one = MultiPolynomial::Constant(4, 1);
  std::vector<UncertainParameter> params = {{"q1", "", 1, 2}, {"q2", "", 3, 4}};
  PolynomialFamily Family(const MultiPolynomial& p) const { return PolynomialFamily::FromPolynomial(p, params); }
};

TEST(ClassifyStructureTest, FourKinds) {
  Vars v;
  // q1 in s^2 only, q2 in s^0 only, both linear, multipliers may depend on g0: interval.
  EXPECT_EQ(ClassifyStructure(v.Family(v.s * v.s * v.s + v.s * v.s * v.q1 * v.g + v.s * v.g + v.q2)),
            FamilyStructure::kInterval);
  // q1 in two coefficients: affine.
  EXPECT_EQ(ClassifyStructure(v.Family(v.s * v.s + v.s * v.q1 + v.q1 + v.q2)), FamilyStructure::kAffine);
  // a product q1·q2: multilinear.
  EXPECT_EQ(ClassifyStructure(v.Family(v.s * v.s + v.s + v.q1 * v.q2)), FamilyStructure::kMultilinear);
  // q1²: polynomial.
  EXPECT_EQ(ClassifyStructure(v.Family(v.s * v.s + v.s + v.q1 * v.q1)), FamilyStructure::kPolynomial);
}

TEST(SplitCommonFactorTest, SplitsWhatEveryMemberShares) {
  Vars v;
  // (s + 9)·(q1 s² + g0 s + q2): every member has the factor s + 9.
  MultiPolynomial rest = v.q1 * v.s * v.s + v.g * v.s + v.q2;
  CommonFactorSplit split = SplitCommonFactor(v.Family((v.s + v.one * Rational(9)) * rest));
  EXPECT_EQ(split.factor, Polynomial({9, 1}));
  ASSERT_EQ(split.rest.degree(), 2);
  EXPECT_EQ(split.rest.coefficients[2], v.q1);
  EXPECT_EQ(split.rest.coefficients[1], v.g);
  EXPECT_EQ(split.rest.coefficients[0], v.q2);
  // Nothing shared: factor 1, family unchanged.
  CommonFactorSplit none = SplitCommonFactor(v.Family(rest + v.one));
  EXPECT_EQ(none.factor, Polynomial({1}));
  EXPECT_EQ(none.rest.coefficients, v.Family(rest + v.one).coefficients);
}

// The shape shortcut (a monomial group beside a constant term: no factor) must not hide a
// factor s^j, nor one shared by groups that are all monomials but have no constant term.
TEST(SplitCommonFactorTest, PowersOfSWithMonomialGroups) {
  Vars v;
  // s·(q1 s + g0): the groups q1·s² and g0·s are monomials, neither has a constant term.
  CommonFactorSplit split = SplitCommonFactor(v.Family(v.s * (v.q1 * v.s + v.g)));
  EXPECT_EQ(split.factor, Polynomial({0, 1}));
  ASSERT_EQ(split.rest.degree(), 1);
  EXPECT_EQ(split.rest.coefficients[1], v.q1);
  EXPECT_EQ(split.rest.coefficients[0], v.g);
  // s²·(q1 s + q2 + g0 s²) + s²: the same with a group (1·s²) beside them, factor s².
  CommonFactorSplit square = SplitCommonFactor(v.Family(v.s * v.s * (v.q1 * v.s + v.q2 + v.g * v.s * v.s + v.one)));
  EXPECT_EQ(square.factor, Polynomial({0, 0, 1}));
  // q1·s + (s + 1)·g0: q1·s is a monomial group and g0·(s + 1) has a constant term: no factor,
  // family unchanged.
  const MultiPolynomial p = v.q1 * v.s + (v.s + v.one) * v.g;
  CommonFactorSplit none = SplitCommonFactor(v.Family(p));
  EXPECT_EQ(none.factor, Polynomial({1}));
  EXPECT_EQ(none.rest.coefficients, v.Family(p).coefficients);
  // (s + 2)·(q1 + g0·s) + 0: no monomial group, found by the gcd path.
  CommonFactorSplit shared = SplitCommonFactor(v.Family((v.s + v.one * Rational(2)) * (v.q1 + v.g * v.s)));
  EXPECT_EQ(shared.factor, Polynomial({2, 1}));
}

TEST(AffineFormTest, MultipliersInG0) {
  Vars v;
  // s^1 coefficient: 3 + g0·q1 − 2 q2 g0²
  AffineCoefficient c = AffineForm(v.Family(v.s * (v.one * Rational(3) + v.g * v.q1 - v.q2 * v.g * v.g * Rational(2))))[1];
  EXPECT_EQ(c.constant, Polynomial({3}));
  ASSERT_EQ(c.terms.size(), 2u);
  EXPECT_EQ(c.terms[0].parameter, 0);
  EXPECT_EQ(c.terms[0].multiplier, Polynomial({0, 1}));
  EXPECT_EQ(c.terms[1].parameter, 1);
  EXPECT_EQ(c.terms[1].multiplier, Polynomial({0, 0, -2}));
}

}  // namespace
}  // namespace dob

namespace dob {
namespace {

// The leading coefficient's range over the box, when it is free of g0 and of products.
TEST(FixedLeadingRangeTest, RangeOrNothing) {
  Vars v;  // q1 ∈ [1, 2], q2 ∈ [3, 4]
  // s²·(5 − 2q1 + q2) + s: range [5 − 4 + 3, 5 − 2 + 4] = [4, 7]
  auto r = FixedLeadingRange(v.Family(v.s * v.s * (v.one * Rational(5) - v.q1 * Rational(2) + v.q2) + v.s));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->first, 4);
  EXPECT_EQ(r->second, 7);
  EXPECT_FALSE(FixedLeadingRange(v.Family(v.s * (v.q1 + v.g) + v.one)).has_value());    // depends on g0
  EXPECT_FALSE(FixedLeadingRange(v.Family(v.s * (v.q1 * v.q2) + v.one)).has_value());  // a product
}

}  // namespace
}  // namespace dob
