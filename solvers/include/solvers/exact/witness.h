// Witnesses: at a bandwidth g0 where a family is not robustly stable, a member that shows it.
//
// A witness is a parameter point in the box (exact values), the member's characteristic
// polynomial there (exact, ascending in s), the stability condition it violates (exact), and,
// for information, its roots computed in floating point (Eigen's eigenvalues of the companion
// matrix; numeric, never a verdict). A person can paste the coefficients into MATLAB's roots()
// and see the instability. Where the only failing members lie exactly on the stability boundary
// (a Hurwitz determinant that touches zero without changing sign), the witness is `marginal`:
// it has roots on the imaginary axis but none strictly inside the right half plane.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/family.h"
#include "base/deadline.h"
#include "base/status.h"

namespace dob {

struct Witness {
  std::vector<std::pair<std::string, Rational>> parameters;  // name → value, in family order
  std::vector<Rational> polynomial;                          // ascending in s
  std::string violates;                                      // e.g. "Hurwitz determinant Δ3 = -57/4 ≤ 0"
  bool marginal = false;
  std::vector<std::complex<double>> roots;                   // numeric, largest real part first
};

// Searches the family at g0 for a member that is not Hurwitz: the four Kharitonov polynomials
// when `interval_structure` (they are members then), then every vertex, then every edge (a κ
// where Δ_{n−1} along the edge has the opposite sign to its ends, else at a tangential zero).
// Returns nullopt when every vertex and edge is Hurwitz at g0 (the family is then robustly
// stable there, by the Edge theorem, for an affine family), and also when the only failing
// members sit at an irrational point of an edge where Δ_{n−1} touches zero without changing
// sign (no member with rational parameters shows that). Requires an interval or affine
// family. DeadlineExceeded when `deadline` passes (looked at before every Kharitonov polynomial,
// vertex and edge, and inside each edge's determinant, isolation and refinement). Cost: up to
// 2^m vertex tests and m·2^(m−1) κ-root isolations.
StatusOr<std::optional<Witness>> FindWitness(const PolynomialFamily& family, const Rational& g0,
                                             bool interval_structure, const Deadline& deadline = Deadline::Never());

// The condition a polynomial (ascending, nominal degree kept) violates, in words with exact
// values; empty when it is Hurwitz.
std::string ViolatedCondition(const std::vector<Rational>& ascending);

// Numeric roots (Eigen, companion matrix), largest real part first. Empty for degree < 1 or a
// zero leading coefficient.
std::vector<std::complex<double>> NumericRoots(const std::vector<Rational>& ascending);

}  // namespace dob
