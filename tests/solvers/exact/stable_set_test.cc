// Interval-union algebra of solvers/exact/stable_set.h with rational endpoints.
#include "solvers/exact/stable_set.h"

#include <gtest/gtest.h>

namespace dob {
namespace {

Boundary B(const Rational& v) { return {AlgebraicNumber(v), {}}; }

StableSetInG0 Set(std::vector<std::pair<Rational, std::optional<Rational>>> intervals) {
  StableSetInG0 s;
  for (auto& [from, to] : intervals) {
    s.intervals.push_back({B(from), to ? std::optional<Boundary>(B(*to)) : std::nullopt});
  }
  return s;
}

TEST(StableSetTest, LowerBoundSemantics) {
  EXPECT_EQ(Set({{0, std::nullopt}}).LowerBound()->value.lower(), 0);     // all of (0, ∞): g_lower = 0
  EXPECT_EQ(Set({{0, 1}, {5, std::nullopt}}).LowerBound()->value.lower(), 5);
  EXPECT_EQ(Set({{0, 1}}).LowerBound(), nullptr);                         // bounded: no finite bound
  EXPECT_EQ(StableSetInG0{}.LowerBound(), nullptr);                       // empty
}

TEST(StableSetTest, IntersectOverlapsAndTouches) {
  StableSetInG0 a = Set({{0, 2}, {5, std::nullopt}});
  StableSetInG0 b = Set({{1, 6}, {7, std::nullopt}});
  StableSetInG0 c = Intersect(a, b);  // (1, 2) ∪ (5, 6) ∪ (7, ∞)
  ASSERT_EQ(c.intervals.size(), 3u);
  EXPECT_EQ(c.intervals[0].from.value.lower(), 1);
  EXPECT_EQ(c.intervals[0].to->value.lower(), 2);
  EXPECT_EQ(c.intervals[1].from.value.lower(), 5);
  EXPECT_EQ(c.intervals[1].to->value.lower(), 6);
  EXPECT_EQ(c.intervals[2].from.value.lower(), 7);
  EXPECT_FALSE(c.intervals[2].to.has_value());
  // Open intervals that only touch have an empty intersection.
  EXPECT_TRUE(Intersect(Set({{0, 1}}), Set({{1, std::nullopt}})).empty());
  EXPECT_TRUE(Intersect(Set({{0, 1}}), StableSetInG0{}).empty());
  EXPECT_TRUE(c.Contains(Rational(3, 2)));
  EXPECT_FALSE(c.Contains(2));
  EXPECT_FALSE(c.Contains(Rational(13, 2)));
}

}  // namespace
}  // namespace dob
