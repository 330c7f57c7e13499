// Private to proto/ (the layering test keeps other modules out of proto/detail/): the JSON form
// of an exact algebraic number, shared by the /v1/g-lower and /v1/family encoders.
//
// {polynomial: integer coefficients in descending powers, primitive, positive leading
// coefficient, square-free; interval: two 10-digit decimals that isolate the number; decimal:
// 30 digits; rational: "p/q" when the number is rational} and the nearest double. One refinement
// to 1e-32 serves all of them; for a root of a defining polynomial of degree ~10³ with
// thousand-digit coefficients it takes seconds, so it runs under the request's deadline.
#pragma once

#include <nlohmann/json.hpp>

#include <deque>
#include <utility>
#include <vector>

#include "polynomial/algebraic_number.h"
#include "base/deadline.h"
#include "base/status.h"

namespace dob::detail {

using Json = nlohmann::ordered_json;

inline Json IntegerJson(const Integer& n) {
  if (n.fits_slong_p()) return Json(n.get_si());
  return Json(n.get_str(10));  // beyond 64 bits: exact decimal text
}

struct ExactForms {
  double value;  // the nearest double
  Json exact;
};

// `refined` (optional) receives the number refined to 1e-32, for later decimal forms at no cost.
// DeadlineExceeded when `deadline` passes during the refinement (looked at before every step).
inline StatusOr<ExactForms> ComputeExactForms(const AlgebraicNumber& number, const Deadline& deadline,
                                              AlgebraicNumber* refined = nullptr) {
  static const Rational kWidth(1, Integer("100000000000000000000000000000000"));  // 1e-32
  AlgebraicNumber x = number;
  DOB_RETURN_IF_ERROR(x.RefineToWidth(kWidth, deadline));
  Json out = Json::object();
  out.get_ref<Json::object_t&>().reserve(4);  // members live in a vector: no regrowth
  Json coefficients = Json::array();
  std::vector<Integer> c = PrimitiveIntegerCoefficients(x.defining_polynomial());
  for (auto it = c.rbegin(); it != c.rend(); ++it) coefficients.push_back(IntegerJson(*it));
  out["polynomial"] = std::move(coefficients);
  auto [lo, hi] = x.DecimalInterval(10);
  Json interval = Json::array();
  interval.push_back(std::move(lo));
  interval.push_back(std::move(hi));
  out["interval"] = std::move(interval);
  out["decimal"] = x.ToDecimal(30);
  if (x.is_rational()) out["rational"] = ToString(x.lower());
  const double value = x.ToDouble();
  if (refined != nullptr) *refined = std::move(x);
  return ExactForms{value, std::move(out)};
}

// The exact forms of the numbers of one response, each computed once: the same endpoint appears
// several times (g_lower, its loop, the stable sets). Entries stay where they are (a deque), so
// references returned earlier remain valid. Lookup is linear: a response holds a handful.
class ExactFormsMemo {
 public:
  struct Entry {
    AlgebraicNumber number;   // as asked for (the key)
    AlgebraicNumber refined;  // refined to 1e-32: its decimal forms are then cheap
    ExactForms forms;
  };

  // The entry of x, computed under `deadline` when new (DeadlineExceeded as ComputeExactForms).
  StatusOr<const Entry*> Of(const AlgebraicNumber& x, const Deadline& deadline) {
    for (const Entry& e : entries_) {
      if (e.number.lower() == x.lower() && e.number.upper() == x.upper() &&
          e.number.defining_polynomial() == x.defining_polynomial()) {
        return &e;
      }
    }
    AlgebraicNumber refined;  // filled by ComputeExactForms
    DOB_ASSIGN_OR_RETURN(ExactForms forms, ComputeExactForms(x, deadline, &refined));
    entries_.push_back({x, std::move(refined), std::move(forms)});
    return &entries_.back();
  }

 private:
  std::deque<Entry> entries_;
};

}  // namespace dob::detail
