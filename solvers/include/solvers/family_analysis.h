// AnalyzeFamily(): robust stability of a polynomial family given directly (POST /v1/family):
// exact for interval and affine dependence, a verified worst-case search for the rest.
//
// The family is p(s) = Σ_k a_k(g, q)·s^k with coefficients polynomial in box parameters
// q_j ∈ [lo_j, hi_j] and, optionally, in one free parameter g without a box, ranging over a
// closed [min, max] whose ends may be unbounded. Without g the answer is whether every member
// of the box is Hurwitz (of full degree n: a member whose leading coefficient vanishes is a
// degree drop, not robustly stable). With g it is, in addition, the set of g in [min, max] for
// which every member is Hurwitz, as disjoint intervals with algebraic endpoints.
//
// Method. The family is built in core/family.h's layout (variable 0 = s, 1 = g, 2 + j = the j-th
// box parameter with lo < hi; parameters with lo == hi are constants and are substituted; the
// ones that occur nowhere are dropped) and classified (ClassifyStructure):
// - interval → KharitonovStableSet, affine → EdgeStableSet: both exact;
// - multilinear / polynomial → the worst-case search (solvers/numeric/worst_case.h; method kNumeric):
//   neither theorem is exact there and deciding by vertices or edges would be wrong (a
//   multilinear family can have every vertex and edge Hurwitz and an unstable member inside).
//   A member the search finds is verified exactly, so it decides: robustly_stable = false,
//   exact = true. Otherwise there is no verdict (robustly_stable unset): "no counterexample
//   found" with the search's effort — evidence, never a proof, so never `true`. Without a free
//   parameter the search runs once (at g = 0, which the family does not use); with one it runs
//   at a few sample values of g (SearchFreeValues), left to right, and stops at the first
//   verified member; no stable set in g is computed.
// Degree invariance is decided on its own and intersected with the solvers' sets: the set of
// g where the leading coefficient has one strict sign over the whole box (outside it a member
// drops degree). The Edge theorem presumes it, and EdgeStableSet alone misses a leading
// coefficient that changes sign along an edge whose two vertices are both Hurwitz.
// The solvers decide g0 ∈ (0, ∞). A range [a, b] is mapped onto that axis
// (solvers/src/detail/linear_substitution.h): with a finite, g = a + t and the set is cut at t < b − a;
// with only b finite, g = b − t; with neither, g = t and g = −t, and g = 0 by itself. A
// rational end of the range (and 0 in the last case) is decided by an exact test of the
// family with g fixed there: an end is in the stable set iff the family is robustly stable at
// it, so a stable interval may be closed at a range end (and is open everywhere else: the
// robustly stable set is open in g, because the Hurwitz polynomials of degree n are an open
// set and the box is compact).
//
// Options (FamilyOptions): method kNumeric also runs the search on interval and affine
// families, as a cross-check only (at g = 0, or at SearchFreeValues until a member is found):
// the exact verdict, witness and set stay authoritative, and a verified member the search
// finds where the exact answer says stable is reported as an inconsistency in `notes`.
// `margin` adds the robustness margin ρ (solvers/numeric/margin.h, numeric) of an interval or affine
// family without a free parameter; a multilinear or polynomial family gets no margin (a note
// says why); with a free parameter `margin` is InvalidArgument.
//
// Answers are results (unstable, degree drop, "no counterexample found"); Status is
// for what could not run: invalid problem (InvalidArgument naming the field by domain path),
// limits (LimitExceeded), deadline (DeadlineExceeded), library faults (Internal). No
// exceptions.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "core/family.h"
#include "core/family_problem.h"
#include "core/model.h"
#include "base/deadline.h"
#include "solvers/numeric/margin.h"
#include "solvers/exact/stable_set.h"
#include "solvers/stable_set_method.h"
#include "solvers/exact/witness.h"
#include "solvers/numeric/worst_case.h"

namespace dob {

struct FamilyOptions {
  // max_degree bounds the degree in s and the degree in the free parameter; max_parameters
  // the box parameters (constants and interval coefficients included); max_edge_parameters the
  // uncertain parameters of an affine family (m·2^(m−1) edges).
  ProblemLimits limits;
  // When the analysis must stop (base/deadline.h); Never() by default.
  Deadline deadline = Deadline::Never();
  // kAuto: the exact method the structure takes (ChooseMethod), or the search where none is
  // exact; kNumeric: the same, plus the worst-case search as a cross-check on interval and affine
  // families. The other methods are not offered for a family given directly (Validate).
  Method method = Method::kAuto;
  bool margin = false;  // report the robustness margin ρ (no free parameter allowed)
  // Seed and budget of each worst-case search run; its deadline is set from `deadline`.
  WorstCaseOptions search;
  Status Validate() const;  // also: search.max_evaluations >= 0, method kAuto or kNumeric
};

// The values of g the worst-case search tries for a family with a free parameter over
// [min, max] (unset = unbounded), increasing: five equally spaced points of a bounded range
// (one for [a, a]); a + {0, 1, 10, 100} for [a, ∞); b − {100, 10, 1, 0} for (−∞, b];
// {−10, −1, 0, 1, 10} for the whole line. A sample, not a sweep: a failing g between them can
// be missed, which is one more reason a search never answers "robustly stable".
std::vector<Rational> SearchFreeValues(const std::optional<Rational>& min, const std::optional<Rational>& max);

// The worst-case search's effort and outcome over its runs (one per searched value of g),
// all numeric except a found member, which is verified exactly.
struct FamilySearch {
  bool found = false;                   // a member verified exactly not Hurwitz
  std::optional<Rational> found_at;     // with a free parameter: the g where it was found
  std::vector<Rational> free_values;    // with a free parameter: the g searched, in order
  double best_abscissa = 0;             // the largest real part of a root found, over all runs
  std::vector<double> best_point;       // where (family parameter order)
  std::optional<Rational> best_free_value;  // with a free parameter: the g of best_point
  int evaluations = 0, exact_checks = 0;    // summed over the runs
  std::string solver;                   // of the last run, e.g. "centre+vertices, nlopt:..."
  unsigned seed = 1;
  std::string message;                  // how the (last) run ended, in words
};

// A piece of the stable set in g: from/to unset = −∞/+∞. Closed at an end only where that
// end is a finite end of the range at which the family is robustly stable. A degenerate
// [x, x] (both closed) appears only for a one-point range.
struct FreeInterval {
  std::optional<Boundary> from, to;
  bool from_closed = false, to_closed = false;
};

struct FamilyResult {
  // true: every member Hurwitz for every g in the range (no free parameter: for the box);
  // false: some member for some g is not (a witness shows it when one is found);
  // nullopt: not decided (multilinear or polynomial structure and no member found by the
  // search), see `reason`. Never true from the search.
  std::optional<bool> robustly_stable;
  FamilyStructure structure = FamilyStructure::kInterval;
  // kKharitonov / kEdge for interval / affine families (ChooseMethod); kNumeric for multilinear
  // / polynomial ones (the search); nullopt only when nothing ran.
  std::optional<Method> method;
  // The verdict and the stable set are exact (false when undecided, or when the Edge theorem
  // decided a degenerate point conservatively as unstable). True for a verdict from a member
  // found by the search: that member is verified exactly.
  bool exact = false;
  std::string reason;  // why not robustly stable / why undecided; empty when robustly stable

  std::optional<Witness> witness;          // an unstable member (parameters: every box parameter)
  std::optional<Rational> witness_free_value;  // the value of g at which `witness` was found

  bool has_free = false;
  std::string free_name;
  std::optional<Rational> free_min, free_max;
  // With a free parameter and an exact method (kKharitonov / kEdge): disjoint, increasing,
  // within [free_min, free_max]. Never computed by the search (has_stable_set() false).
  std::vector<FreeInterval> stable_set;
  bool has_stable_set() const {
    return has_free && (method == Method::kKharitonov || method == Method::kEdge);
  }

  // The worst-case search, when it ran (multilinear/polynomial families; method kNumeric).
  std::optional<FamilySearch> search;
  // FamilyOptions::margin: `margin_requested`, and ρ when the structure allows one (interval
  // or affine); unset otherwise (a note says why).
  bool margin_requested = false;
  std::optional<Margin> margin;

  PolynomialFamily family;  // the analysed family (constants substituted, unused parameters dropped)
  std::vector<std::string> notes;
  int critical_points = 0;  // summed over the solver runs
  double elapsed_ms = 0;
};

// Validates `problem` (fields named by domain path, core/domain_path.h: "coefficients[s^2]",
// "parameters.q1", "free.name", "free.range") and options, builds the family and decides it.
// InvalidArgument: empty coefficients, a zero leading coefficient (as written, before
// constants are substituted), s or an undeclared free parameter in a coefficient, bad or
// duplicate names, lo > hi, min > max, `margin` with a free parameter ("margin").
// LimitExceeded: degree in s or in g above max_degree, more than max_parameters parameters,
// an affine family with more than max_edge_parameters uncertain parameters.
// DeadlineExceeded once options.deadline passes or is cancelled: it is handed to every stage
// (building and classifying the family, the substitution of the free parameter, the solvers and
// each of their steps, the range ends, the witness, the margin, each search run), so the
// analysis stops within one step of it; a search cut short by it is never reported as "no
// counterexample found".
// Cost: one stable-set analysis per side of the range (two when it is unbounded on both
// sides) plus one exact test per rational end; for the witness, one FindWitness. A search run
// costs up to 2^min(m,10) + 1 + search.max_evaluations numeric root computations (milliseconds
// for small degrees), times the number of SearchFreeValues with a free parameter. The margin:
// one RobustnessMargin, O(grid · degree · parameters).
StatusOr<FamilyResult> AnalyzeFamily(const FamilyProblem& problem, const FamilyOptions& options);

}  // namespace dob
