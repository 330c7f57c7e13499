#include "solvers/stable_set_method.h"

#include <string>

#include "solvers/exact/edge_stable_set.h"
#include "solvers/exact/kharitonov_stable_set.h"

namespace dob {

const char* MethodName(Method method) {
  switch (method) {
    case Method::kAuto: return "auto";
    case Method::kKharitonov: return "kharitonov";
    case Method::kEdge: return "edge";
    case Method::kNumeric: return "numeric";
  }
  return "unknown";
}

std::optional<Method> ChooseMethod(Method requested, FamilyStructure structure) {
  if (structure != FamilyStructure::kInterval && structure != FamilyStructure::kAffine) return std::nullopt;
  if (requested != Method::kAuto) return requested;
  return structure == FamilyStructure::kInterval ? Method::kKharitonov : Method::kEdge;
}

Status StableSetMethod::CheckLimits(const PolynomialFamily&, const ProblemLimits&) const { return Status::Ok(); }

namespace {

class KharitonovMethod final : public StableSetMethod {
 public:
  Method id() const override { return Method::kKharitonov; }
  StableSetOfFamily Empty(FamilyStructure structure) const override {
    StableSetOfFamily out;
    out.method = id();
    out.conservative = structure != FamilyStructure::kInterval;  // the hull of an affine family
    out.details = KharitonovDetails{};
    return out;
  }
  StatusOr<StableSetOfFamily> Run(const PolynomialFamily& family, FamilyStructure structure,
                                  const StableSetMethodOptions& options) const override {
    DOB_ASSIGN_OR_RETURN(KharitonovStableSetResult k, KharitonovStableSet(family, options.deadline));
    StableSetOfFamily out = Empty(structure);
    out.set = std::move(k.set);
    out.critical_points = k.critical_points;
    out.details = KharitonovDetails{k.pieces};
    return out;
  }
};

class EdgeMethod final : public StableSetMethod {
 public:
  Method id() const override { return Method::kEdge; }
  Status CheckLimits(const PolynomialFamily& family, const ProblemLimits& limits) const override {
    const int m = static_cast<int>(family.parameters.size());
    if (m <= limits.max_edge_parameters) return Status::Ok();
    return LimitExceeded(std::to_string(m) + " uncertain parameters; the Edge theorem analyses m·2^(m−1) = " +
                         std::to_string(m * (1L << (m - 1))) + " edges, and the limit for it is " +
                         std::to_string(limits.max_edge_parameters) + " parameters");
  }
  StableSetOfFamily Empty(FamilyStructure) const override {
    StableSetOfFamily out;
    out.method = id();
    out.details = EdgeDetails{};
    return out;
  }
  StatusOr<StableSetOfFamily> Run(const PolynomialFamily& family, FamilyStructure structure,
                                  const StableSetMethodOptions& options) const override {
    DOB_ASSIGN_OR_RETURN(EdgeStableSetResult e, EdgeStableSet(family, options.deadline));
    StableSetOfFamily out = Empty(structure);
    out.exact = e.exact;
    out.set = std::move(e.set);
    out.critical_points = e.critical_points;
    out.details = EdgeDetails{e.vertices, e.edges};
    if (!e.exact) {
      out.notes.push_back("a bandwidth where several κ-roots of an edge's Hurwitz determinant meet at once was "
                          "counted as unstable without proof (conservative at that single point)");
    }
    return out;
  }
};

class NumericMethod final : public StableSetMethod {
 public:
  Method id() const override { return Method::kNumeric; }
  StableSetOfFamily Empty(FamilyStructure) const override {
    StableSetOfFamily out;
    out.method = id();
    out.exact = false;
    out.details = NumericDetails{};
    return out;
  }
  StatusOr<StableSetOfFamily> Run(const PolynomialFamily& family, FamilyStructure structure,
                                  const StableSetMethodOptions& options) const override {
    DOB_ASSIGN_OR_RETURN(PreparedMargin prepared, PrepareMargin(family));
    StableSetOfFamily out = Empty(structure);
    // O(100) margin evaluations of O(grid·degree·parameters) flops: milliseconds at the limits.
    out.details = NumericDetails{NumericGLower(prepared, options.numeric)};
    DOB_RETURN_IF_ERROR(options.deadline.Check("the numeric bound"));
    return out;
  }
};

}  // namespace

const StableSetMethod& StableSetMethodFor(Method chosen) {
  static const KharitonovMethod kharitonov;
  static const EdgeMethod edge;
  static const NumericMethod numeric;
  switch (chosen) {
    case Method::kEdge: return edge;
    case Method::kNumeric: return numeric;
    case Method::kAuto:  // resolved by ChooseMethod before
    case Method::kKharitonov: break;
  }
  return kharitonov;
}

}  // namespace dob
