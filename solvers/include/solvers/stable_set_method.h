// The one seam for analyses of a family's robustly stable set in g0 > 0: one method enum, one
// interface, one chooser (docs/ARCHITECTURE.md "Adding an analysis").
//
// Every orchestrator (Analyze for a DOb problem, AnalyzeFamily for a family given directly)
// asks ChooseMethod which method runs for the requested one and the family's structure, checks
// that method's limits once and runs it (StableSetMethodFor(chosen).Run) on each family it has. The answer is generic (StableSetOfFamily): the set, whether it is exact
// and whether it is the true set or only a subset of it, the notes, and the method's own details
// as their own type. A DOb orchestrator labels the evidence with its loop afterwards; the methods
// know nothing of loops.
//
// Methods today:
//   kKharitonov  Kharitonov's theorem on the interval hull (kharitonov_stable_set.h): exact for an
//                interval family, only SUFFICIENT for an affine one (its set is then a subset of
//                the true set: conservative).
//   kEdge        the Edge theorem (edge_stable_set.h): exact for interval and affine families.
//   kNumeric     root finding in g0 on the robustness margin ρ(g0) − 1 (margin.h): NUMERIC.
// Multilinear and polynomial families have no method here (ChooseMethod: nullopt); a family
// given directly then gets the worst-case search (worst_case.h), which is evidence, not a set.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/family.h"
#include "core/model.h"
#include "base/deadline.h"
#include "solvers/numeric/margin.h"
#include "solvers/exact/stable_set.h"

namespace dob {

enum class Method {
  kAuto,        // the exact method that fits the structure: interval → Kharitonov, affine → Edge
  kKharitonov,  // Kharitonov on the interval hull: exact for interval, sufficient only for affine
  kEdge,        // Edge theorem: exact for interval and affine families
  kNumeric,     // root finding on the robustness margin ρ(g0) − 1: numeric
};
const char* MethodName(Method method);  // "auto", "kharitonov", "edge", "numeric"

// The one chooser: the method that runs when `requested` is asked for on a family of
// `structure` (kAuto resolved; never kAuto). nullopt: no stable-set method applies (multilinear
// or polynomial structure). Cost O(1).
std::optional<Method> ChooseMethod(Method requested, FamilyStructure structure);

// Per-method details: each method's own effort figures, nothing left empty for the others.
struct KharitonovDetails {
  int pieces = 0;  // pieces of the g0 axis (multiplier sign changes + 1)
};
struct EdgeDetails {
  int vertices = 0;  // 2^m
  int edges = 0;     // m·2^(m−1)
};
struct NumericDetails {
  NumericBound bound;  // the numeric set and g_lower (doubles), and the margin's cause there
};
using MethodDetails = std::variant<KharitonovDetails, EdgeDetails, NumericDetails>;

// What a method found for one family.
struct StableSetOfFamily {
  Method method = Method::kKharitonov;  // the method that ran
  bool exact = true;                    // exact arithmetic throughout (false: numeric, or a point decided without proof)
  // The method is only sufficient for this family: `set` is a subset of the true set, so an
  // empty set or a missing bound decides nothing (Kharitonov on the hull of an affine family).
  bool conservative = false;
  // The exact methods' set. A numeric method keeps its set in NumericDetails (doubles) and
  // leaves this empty.
  StableSetInG0 set;
  int critical_points = 0;
  std::vector<std::string> notes;  // what the method wants the reader to know, in words
  MethodDetails details;

  const NumericDetails* numeric() const { return std::get_if<NumericDetails>(&details); }
};

struct StableSetMethodOptions {
  ProblemLimits limits;                   // max_edge_parameters bounds the Edge theorem
  NumericBoundOptions numeric;            // kNumeric: scan range, tolerance
  Deadline deadline = Deadline::Never();  // handed to every step of the method
};

// The interface each method implements; one instance per method (StableSetMethodFor).
class StableSetMethod {
 public:
  virtual ~StableSetMethod() = default;
  virtual Method id() const = 0;
  // The method's own limits for `family`: LimitExceeded without a field (the caller knows where
  // the family came from and names it). Cost O(1).
  virtual Status CheckLimits(const PolynomialFamily& family, const ProblemLimits& limits) const;
  // Requires an interval or affine family. DeadlineExceeded once options.deadline passes;
  // InternalError if a library fails. Cost: the method's (see its header).
  virtual StatusOr<StableSetOfFamily> Run(const PolynomialFamily& family, FamilyStructure structure,
                                          const StableSetMethodOptions& options) const = 0;
  // The answer before the method has found anything: its method, exactness, whether it is only
  // sufficient for `structure`, and empty details of its own kind. Every Run starts from it, and
  // an orchestrator that decides a family without running the method (a shared unstable factor)
  // reports it. Cost O(1).
  virtual StableSetOfFamily Empty(FamilyStructure structure) const = 0;
};

// The instance for a chosen method (not kAuto). Cost O(1).
const StableSetMethod& StableSetMethodFor(Method chosen);

}  // namespace dob
