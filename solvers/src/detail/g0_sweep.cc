#include "detail/g0_sweep.h"

#include "polynomial/real_roots.h"

namespace dob {

StatusOr<SweepResult> SweepG0(const std::vector<SweepCondition>& conditions, const GapTest& gap_inside,
                              const PointTest& point_verdict, const Deadline& deadline, RootIsolationCache* cache,
                              const EvidenceFilter& evidence) {
  std::vector<const Polynomial*> polynomials;
  polynomials.reserve(conditions.size());
  for (const auto& c : conditions) polynomials.push_back(&c.polynomial);
  DOB_ASSIGN_OR_RETURN(PositiveRootSet critical, IsolatePositiveRoots(polynomials, cache, deadline));
  std::vector<bool> gap;
  for (const auto& sample : critical.gap_samples) {
    // One exact test per gap: a Routh test of degree up to 40, or κ-roots of an edge.
    DOB_RETURN_IF_ERROR(deadline.Check("the exact sample tests"));
    DOB_ASSIGN_OR_RETURN(bool inside, gap_inside(sample));
    gap.push_back(inside);
  }
  SweepResult result;
  result.critical_points = static_cast<int>(critical.roots.size());
  // The start of the interval being built, when one is open (g0 = 0 for the first gap).
  bool is_open = gap[0];
  Boundary open_from{AlgebraicNumber(Rational(0)), {}};
  for (std::size_t i = 0; i < critical.roots.size(); ++i) {
    std::vector<BoundaryCondition> here;
    for (int index : evidence ? evidence(critical.roots[i], critical.vanishing[i]) : critical.vanishing[i]) {
      here.push_back(conditions[static_cast<std::size_t>(index)].what);
    }
    bool point_inside = false;
    if (gap[i] && gap[i + 1]) {
      DOB_RETURN_IF_ERROR(deadline.Check("the tests of critical bandwidths"));
      DOB_ASSIGN_OR_RETURN(PointVerdict verdict, point_verdict(critical.roots[i], critical.vanishing[i]));
      point_inside = verdict == PointVerdict::kLikeNeighbours;
    }
    Boundary boundary{std::move(critical.roots[i]), std::move(here)};  // roots[i] is not read again
    const bool close = is_open && !(point_inside && gap[i + 1]);
    const bool open = (close || !is_open) && gap[i + 1];  // the same point may close and reopen
    if (close) {
      if (open) {
        result.set.intervals.push_back({std::move(open_from), boundary});
      } else {
        result.set.intervals.push_back({std::move(open_from), std::move(boundary)});
      }
      is_open = false;
    }
    if (open) {
      open_from = std::move(boundary);
      is_open = true;
    }
  }
  if (is_open) result.set.intervals.push_back({std::move(open_from), std::nullopt});
  return result;
}

}  // namespace dob
