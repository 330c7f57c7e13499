#include "core/window_problem.h"

#include <algorithm>

#include "core/domain_path.h"
#include "polynomial/hurwitz.h"

namespace dob {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

Status ValidateWeight(const Weight& w, const std::string& path) {
  if (w.numerator.is_zero()) return InvalidArgument("the weight's numerator is zero", MemberPath(path, "numerator"));
  if (w.denominator.is_zero()) return InvalidArgument("the weight's denominator is zero", MemberPath(path, "denominator"));
  if (w.denominator.degree() > kMaxWeightDegree) {
    return LimitExceeded("the weight's denominator has degree " + std::to_string(w.denominator.degree()) +
                             "; the limit is " + std::to_string(kMaxWeightDegree),
                         MemberPath(path, "denominator"));
  }
  if (w.numerator.degree() > w.denominator.degree()) {
    return InvalidArgument("the weight is improper (numerator degree " + std::to_string(w.numerator.degree()) +
                               " above denominator degree " + std::to_string(w.denominator.degree()) +
                               "): its gain grows without bound",
                           path);
  }
  if (!IsHurwitz(w.denominator)) {
    return InvalidArgument("the weight's denominator " + w.denominator.ToString("s") +
                               " is not Hurwitz: a weight must be stable",
                           MemberPath(path, "denominator"));
  }
  const Polynomial common = Gcd(w.numerator, w.denominator);
  if (common.degree() > 0) {
    return InvalidArgument("the weight's numerator and denominator share the factor " + common.ToString("s") + "; cancel it",
                           path);
  }
  return Status::Ok();
}

}  // namespace

const char* ConstraintField(const ConstraintKind& kind) {
  return std::visit(Overloaded{[](const UnmodelledDynamics&) { return "unstructured"; },
                               [](const NominalPerformance&) { return "performance"; },
                               [](const SensorNoise&) { return "noise"; },
                               [](const SensitivityPeak&) { return "sensitivity_peak"; }},
                    kind);
}

std::string ConstraintName(const ConstraintKind& kind) {
  return std::visit(Overloaded{[](const UnmodelledDynamics&) -> std::string { return "unmodelled dynamics, ‖W·T‖∞ < 1"; },
                               [](const NominalPerformance&) -> std::string { return "nominal performance, ‖W_P·S‖∞ < 1"; },
                               [](const SensorNoise&) -> std::string { return "sensor noise's control effort, ‖W_n·U‖∞ < 1"; },
                               [](const SensitivityPeak& p) -> std::string { return "sensitivity peak, ‖S‖∞ < " + ToString(p.limit); }},
                    kind);
}

Status ValidateWindowConstraint(const WindowConstraint& c) {
  const std::string field = ConstraintField(c.kind);
  if (const auto* u = std::get_if<UnmodelledDynamics>(&c.kind)) DOB_RETURN_IF_ERROR(ValidateWeight(u->weight, MemberPath(field, "weight")));
  if (const auto* p = std::get_if<NominalPerformance>(&c.kind)) DOB_RETURN_IF_ERROR(ValidateWeight(p->weight, MemberPath(field, "weight")));
  if (const auto* n = std::get_if<SensorNoise>(&c.kind)) DOB_RETURN_IF_ERROR(ValidateWeight(n->weight, MemberPath(field, "weight")));
  if (const auto* s = std::get_if<SensitivityPeak>(&c.kind); s != nullptr && s->limit <= 0) {
    return InvalidArgument("the peak limit M of ‖S‖∞ < M must be positive", MemberPath(field, "limit"));
  }
  const std::string loops = MemberPath(field, "loops");
  if (c.loops.empty()) return InvalidArgument("name at least one loop: \"inner\", \"outer\"", loops);
  for (std::size_t i = 0; i < c.loops.size(); ++i) {
    if (std::count(c.loops.begin(), c.loops.end(), c.loops[i]) > 1) return InvalidArgument("loop named twice", ItemPath(loops, i));
  }
  return Status::Ok();
}

}  // namespace dob
