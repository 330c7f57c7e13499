// Families given directly, for the tests of core/family_problem.h and solvers/family_analysis.h:
// coefficients as exact expressions, in descending powers of s.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/family_problem.h"
#include "polynomial/expression.h"

namespace dob::testing {

struct Box {
  std::string name;
  Rational lo, hi;
};

// A problem from descending coefficient expressions in the parameters and, when `free` is
// given, in the free parameter "g" with range [min, max] (nullopt = unbounded).
FamilyProblem Problem(const std::vector<std::string>& descending, const std::vector<Box>& boxes = {},
                      std::optional<std::pair<std::optional<Rational>, std::optional<Rational>>> free = std::nullopt) {
  FamilyProblem p;
  std::vector<std::string> names = {"s", "g"};
  for (const auto& b : boxes) {
    p.parameters.push_back({b.name, "parameters." + b.name, b.lo, b.hi});
    names.push_back(b.name);
  }
  if (free) p.free = FreeParameter{"g", free->first, free->second};
  for (auto it = descending.rbegin(); it != descending.rend(); ++it) {
    StatusOr<MultiPolynomial> c = ParseExpression(*it, names);
    EXPECT_TRUE(c.ok()) << *it << ": " << c.status().message();
    p.coefficients.push_back(c.ok() ? *c : MultiPolynomial(static_cast<int>(names.size())));
  }
  return p;
}

}  // namespace dob::testing
