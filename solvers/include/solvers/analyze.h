// Analyze(): the one entry point from a DOb problem to its robustly stable bandwidths.
//
// For each loop (inner P_i, outer P_o; docs/ARCHITECTURE.md §3) it builds the family, splits off the
// factor every member shares, classifies the structure and computes the exact set of g0 > 0
// for which every member is Hurwitz; g_lower of a loop is the left end of the unbounded part
// of that set. The design's set is the intersection over the loops in `require`.
// Answers such as "no finite g_lower" or "internally unstable" are results; Status reports only
// what could not be run (invalid problem, limits, unsupported structure, deadline, fault).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "core/family.h"
#include "core/model.h"
#include "core/reading.h"
#include "base/deadline.h"
#include "solvers/numeric/margin.h"
#include "solvers/numeric/min_g0.h"
#include "solvers/exact/stable_set.h"
#include "solvers/stable_set_method.h"
#include "solvers/exact/witness.h"

namespace dob {

struct AnalysisOptions {
  Method method = Method::kAuto;
  ProblemLimits limits;
  // When the analysis must stop (base/deadline.h): the request's own deadline, handed to
  // every stage (building and classifying the loops, the stable-set solvers and each of their
  // steps, the cross-check's optimisers, the margins, the witnesses). Never() by default; the
  // service sets it from its time limit.
  Deadline deadline = Deadline::Never();
  // Bandwidths to check individually (> 0): each gets a verdict per loop and, where a loop is
  // not robustly stable, a destabilising member (AnalysisResult::at_g0). At most 100.
  std::vector<Rational> at_g0;
  // Bandwidths (> 0) at which to report each loop's robustness margin ρ (margin.h). At most 100.
  std::vector<Rational> margins_g0;
  NumericBoundOptions numeric;  // method kNumeric: scan range, tolerance
  // Cross-check each loop's g_lower numerically: the margin's root (Brent) and the least
  // robustly stable g0 by NLopt and by Ipopt (min_g0.h), for any method. Costs tens of ms.
  bool cross_check = false;
  Status Validate() const;
};

// One loop at one requested bandwidth.
struct LoopAtG0 {
  // nullopt: not decided (outside a sufficient method's or a numeric set, and no member shows
  // instability).
  std::optional<bool> robustly_stable = false;
  std::optional<Witness> witness;  // when not robustly stable and a member shows it
  std::string reason;              // when there is no member to show (e.g. a shared unstable factor)
};

struct AnalysisAtG0 {
  Rational g0;
  std::optional<bool> robustly_stable = false;  // over the required loops; nullopt: not decided
  LoopAtG0 inner, outer;
};

// What the answer's set is, for a reader: the true set, a subset of it (a method that is only
// sufficient, or a point decided without proof), or a numeric estimate.
enum class SetStanding { kExact, kSubset, kNumeric };
const char* SetStandingName(SetStanding standing);  // "exact", "subset", "numeric"

struct LoopAnalysis {
  Loop loop = Loop::kInner;
  FamilyStructure structure = FamilyStructure::kInterval;
  PolynomialFamily family;    // the analysed family (shared factor removed)
  Polynomial common_factor;   // monic, in s; 1 when none
  bool common_factor_hurwitz = true;
  bool never_stable = false;  // internally unstable or a non-Hurwitz shared factor: no g0 helps
  // What the stable-set method found (method, exactness, set, its own details); its evidence is
  // labelled with this loop. For a never-stable loop the method did not run: its set is empty.
  StableSetOfFamily found;
  std::optional<Boundary> g_lower;  // of found.set; nullopt: no finite bound
  // false when the method could not decide the question it was asked: a sufficient method (or a
  // numeric scan over a finite range) that found no bound says nothing about whether one
  // exists. `undecided_reason` then names the method that decides it.
  bool decided = true;
  std::string undecided_reason;
  std::vector<std::string> notes;   // why a set is empty or bounded, in words
  // Advice beside a note, for the summary (AnalysisResult::hints), e.g. `"require": ["outer"]`.
  std::optional<std::string> hint;
  // AnalysisOptions::cross_check: "brent:margin" (the numeric bound) then NLopt and Ipopt;
  // empty when the loop has no positive g_lower to check. `cross_check_note` says why not.
  std::vector<MinG0Result> cross_check;
  std::string cross_check_note;

  SetStanding standing() const;
};

// Both loops' margins at one requested bandwidth.
struct MarginAtG0 {
  Rational g0;
  Margin inner, outer;
};

struct AnalysisResult {
  std::vector<Loop> require;
  StableSetInG0 set;                 // intersection over the required loops
  std::optional<Boundary> g_lower;   // of that intersection
  LoopAnalysis inner, outer;
  std::vector<std::string> warnings;  // the loops' (realisability, a reduced controller) and the reading's
  ProblemAsRead as_read;             // the model as read (core/reading.h)
  std::vector<AnalysisAtG0> at_g0;   // one per AnalysisOptions::at_g0, in order
  std::vector<MarginAtG0> margins;   // one per AnalysisOptions::margins_g0, in order
  // Method kNumeric: the intersection over the required loops, numerically (then `set` and
  // `g_lower` above stay empty).
  struct NumericSet {
    std::vector<NumericInterval> intervals;
    std::optional<double> g_lower;
  };
  std::optional<NumericSet> numeric;
  // As LoopAnalysis::decided, over the required loops: false when no finite g_lower was found
  // and a required loop is undecided. `undecided_reason` is the first such loop's.
  bool decided = true;
  std::string undecided_reason;
  // The required loops' hints, lifted into the summary (e.g. `"require": ["outer"]` for an
  // unstable nominal plant).
  std::vector<std::string> hints;
  double elapsed_ms = 0;             // analysis time, wall clock

  const LoopAnalysis& loop(Loop l) const { return l == Loop::kInner ? inner : outer; }
  bool exact() const;           // every required loop exact
  bool conservative() const;    // some required loop's method only sufficient
  SetStanding standing() const; // of `set` (or `numeric`)
  // One line: "g_lower = 24.0173230361747 (outer loop, ...)". `refined_g_lower` (optional) is
  // g_lower itself, already refined by the caller, which saves refining it again here.
  std::string Summary(const AlgebraicNumber* refined_g_lower = nullptr) const;
  std::string Report() const;   // a few lines per loop, for the CLI and logs
};

// Validates the problem (ValidateProblem) and options, then analyses both loops.
// Cost for the paper's interval example: well under a millisecond (docs/performance.md).
StatusOr<AnalysisResult> Analyze(const DobProblem& problem, const AnalysisOptions& options);

}  // namespace dob
