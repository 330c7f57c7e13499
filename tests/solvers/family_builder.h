// A PolynomialFamily from descending coefficient expressions, for the numeric-path tests.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "core/family.h"
#include "polynomial/expression.h"

namespace dob::testing {

// Coefficients in descending powers of s, as exact expressions in "g0" and the named
// parameters, each with its box [first, second]. A bad expression fails the test.
inline PolynomialFamily FamilyFrom(const std::vector<std::string>& descending, const std::vector<std::string>& names,
                                   const std::vector<std::pair<Rational, Rational>>& boxes) {
  PolynomialFamily f;
  std::vector<std::string> vars = {"s", "g0"};
  for (size_t j = 0; j < names.size(); ++j) {
    f.parameters.push_back({names[j], "parameters." + names[j], boxes[j].first, boxes[j].second});
    vars.push_back(names[j]);
  }
  for (auto it = descending.rbegin(); it != descending.rend(); ++it) {
    StatusOr<MultiPolynomial> c = ParseExpression(*it, vars);
    EXPECT_TRUE(c.ok()) << *it;
    f.coefficients.push_back(c.ok() ? *c : MultiPolynomial(static_cast<int>(vars.size())));
  }
  return f;
}

}  // namespace dob::testing
