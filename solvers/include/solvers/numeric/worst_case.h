// Worst-case parameter search: a destabilising member of a family whose structure no exact
// theorem covers (multilinear or polynomial dependence), or an honest "none found".
//
// The search minimises −α(q), α the spectral abscissa (largest real part of the member's roots,
// Eigen companion eigenvalues, numeric) — with a member that drops or flips degree counted as
// +1 — over the parameter box with NLopt (optimize.h: GN_ISRES global, then BOBYQA), started
// after the centre and every vertex (up to 2^10) have been tried. Any candidate with α ≥ −ε is
// re-checked EXACTLY: its parameters are rounded to short rationals inside the box and the
// member's exact Routh test decides. Only an exactly verified member is returned as a witness;
// otherwise the result reports the effort (evaluations, seed) and the best α found, which is
// evidence, not proof, of robust stability. Reproducible: fixed seed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/family.h"
#include "base/deadline.h"
#include "solvers/exact/witness.h"

namespace dob {

struct WorstCaseOptions {
  unsigned seed = 1;
  int max_evaluations = 4000;  // NLopt's budget (vertices and centre come on top)
  // When the search must stop (base/deadline.h): checked before every vertex and every
  // exact check, and by NLopt at every evaluation. Never() by default.
  Deadline deadline = Deadline::Never();
};

struct WorstCaseResult {
  std::optional<Witness> witness;   // exactly verified not Hurwitz; nullopt: none found
  double best_abscissa = 0;         // the largest α found (numeric); ≥ 0 means unstable numerically
  std::vector<double> best_point;   // where (family parameter order)
  int evaluations = 0;              // members evaluated numerically (vertices, centre, NLopt)
  int exact_checks = 0;             // candidates re-checked exactly
  std::string solver;               // e.g. "vertices+centre, nlopt:GN_ISRES+LN_BOBYQA"
  std::string message;              // how the search ended, in words
};

// Searches the family at the fixed value g0 of variable 1 (0 when the family does not use it).
// DeadlineExceeded when options.deadline passes (or is cancelled) before the search is done: a
// search cut short never reports "no destabilising member found". Cost: up to 2^min(m,10) + 1 +
// max_evaluations root computations of degree n, O(n³) each, and at most 20 exact checks.
StatusOr<WorstCaseResult> SearchDestabilisingMember(const PolynomialFamily& family, const Rational& g0,
                                                    const WorstCaseOptions& options = {});

}  // namespace dob
