#include "detail/double_root.h"

#include "polynomial/real_roots.h"

namespace dob {

StatusOr<Meetings> MeetingsInY(const BivariatePolynomial& primitive, const char* stage, const Deadline& deadline) {
  Meetings m;
  if (primitive.degree_in_y() < 2) return m;
  DOB_ASSIGN_OR_RETURN(EliminationOfY elimination, EliminateY(primitive, deadline));
  BivariatePolynomial square_free = primitive;
  if (elimination.resultant.is_zero()) {
    DOB_ASSIGN_OR_RETURN(square_free, SquareFreePartInY(primitive, deadline));
    if (square_free.degree_in_y() >= 2) {
      DOB_ASSIGN_OR_RETURN(elimination, EliminateY(square_free, deadline));
    }
  }
  m.has_lead = true;
  m.lead = square_free.leading();
  if (square_free.degree_in_y() >= 2) {
    // Res(f, f') = ±lead·disc(f): divide the leading coefficient out so that its roots are not
    // mistaken for meeting roots.
    DOB_RETURN_IF_ERROR(deadline.Check(stage));
    m.has_discriminant = true;
    m.discriminant = DivideWithRemainder(elimination.resultant, m.lead).quotient;
    m.s0 = std::move(elimination.s0);
    m.s1 = std::move(elimination.s1);
  }
  return m;
}

StatusOr<PointVerdict> MeetingVerdict(const Meetings& m, bool meeting, bool lead_zero, const AlgebraicNumber& g,
                                      bool up_to_one, bool& exact, const Deadline& deadline) {
  if (!meeting) return PointVerdict::kLikeNeighbours;
  if (lead_zero) {
    exact = false;  // several multiple roots, or one escaping: decided conservatively
    return PointVerdict::kOutside;
  }
  DOB_ASSIGN_OR_RETURN(const int at_s1, SignAt(m.s1, g, deadline));
  if (at_s1 == 0) {
    exact = false;
    return PointVerdict::kOutside;
  }
  // y* = −s0/s1 ≥ 0 iff −s0·s1 ≥ 0; y* ≤ 1 iff (s0 + s1)·s1 ≥ 0.
  DOB_ASSIGN_OR_RETURN(const int at_s0, SignAt(m.s0, g, deadline));
  bool inside = -at_s0 * at_s1 >= 0;
  if (inside && up_to_one) {
    DOB_ASSIGN_OR_RETURN(const int at_sum, SignAt(m.s0 + m.s1, g, deadline));
    inside = at_sum * at_s1 >= 0;
  }
  return inside ? PointVerdict::kOutside : PointVerdict::kLikeNeighbours;
}

}  // namespace dob
