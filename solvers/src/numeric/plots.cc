#include "solvers/numeric/plots.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>

#include "solvers/numeric/mikhailov.h"

namespace dob {
namespace {

constexpr int kMaxDrawnG0 = 10;

std::complex<double> ValueAt(const std::vector<double>& ascending, double omega) {
  std::complex<double> v = 0, s(0, omega);
  for (auto it = ascending.rbegin(); it != ascending.rend(); ++it) v = v * s + *it;
  return v;
}

std::vector<double> ToDoubles(const std::vector<Rational>& v) {
  std::vector<double> out;
  for (const Rational& x : v) out.push_back(ToDouble(x));
  return out;
}

// The plotted ω range: the root bounds widened ×100 each way.
std::pair<double, double> FrequencyRange(const std::vector<double>& a) {
  const auto [lo, hi] = RootMagnitudeBounds(a, 1e-3);
  return {lo / 100, hi * 100};
}

using CurveFunction = std::function<std::pair<double, double>(double)>;

// f, except that once `deadline` has expired every value is NaN (which the sampler drops at
// once) and `expired` is set: a curve of 2,000 margin evaluations takes a good part of a second
// at degree 40, so the deadline is looked at per evaluation, and the caller gives up after it.
CurveFunction UnderDeadline(CurveFunction f, const Deadline& deadline, bool& expired) {
  return [f = std::move(f), &deadline, &expired](double t) {
    if (expired || deadline.expired()) {
      expired = true;
      return std::make_pair(std::nan(""), std::nan(""));
    }
    return f(t);
  };
}

// Adaptive samples plus the points that matter exactly (axis crossings, the touching ω), merged
// in t order within the budget.
std::vector<CurvePoint> SampleWith(const CurveFunction& f, double lo, double hi, int budget, std::vector<double> forced) {
  forced.erase(std::remove_if(forced.begin(), forced.end(), [&](double t) { return !(t >= 0) || !std::isfinite(t); }),
               forced.end());
  if (static_cast<int>(forced.size()) > budget / 2) forced.resize(budget / 2);
  std::vector<CurvePoint> points = SampleCurve(f, lo, hi, budget - static_cast<int>(forced.size()), true);
  for (double t : forced) {
    const auto [x, y] = f(t);
    if (std::isfinite(x) && std::isfinite(y)) points.push_back({t, x, y});
  }
  std::sort(points.begin(), points.end(), [](const CurvePoint& a, const CurvePoint& b) { return a.t < b.t; });
  points.erase(std::unique(points.begin(), points.end(), [](const CurvePoint& a, const CurvePoint& b) { return a.t == b.t; }),
               points.end());
  return points;
}

PlotCurve MikhailovCurve(const std::vector<double>& p, Loop loop, const std::string& member, double g0, int budget,
                         const Deadline& deadline, bool& expired) {
  PlotCurve c{loop, "mikhailov", member, g0, {}};
  const CurveFunction f = UnderDeadline(
      [&](double omega) {
        const std::complex<double> v = ValueAt(p, omega);
        const double scale = 1 + std::abs(v);
        return std::make_pair(v.real() / scale, v.imag() / scale);
      },
      deadline, expired);
  const auto [lo, hi] = FrequencyRange(p);
  // ω = 0 and the zeros of Re p(jω) and Im p(jω)/ω — where the curve crosses the axes, whose
  // order is the Mikhailov criterion — are drawn exactly.
  const MikhailovResult m = MikhailovTest(p);
  std::vector<double> forced = {0};
  forced.insert(forced.end(), m.re_zeros.begin(), m.re_zeros.end());
  forced.insert(forced.end(), m.im_zeros.begin(), m.im_zeros.end());
  c.points = SampleWith(f, lo, hi, budget, forced);
  return c;
}

// The member drawn for a loop at g0: the one g_lower's first condition names, else the midpoint.
struct Drawn {
  std::string label;
  std::vector<double> polynomial;
};

Drawn MemberFor(const LoopAnalysis& l, const PreparedMargin* prepared, double g0) {
  if (l.g_lower && !l.g_lower->conditions.empty()) {
    const BoundaryCondition& c = l.g_lower->conditions.front();
    if (auto m = BoundaryMember(l.family, c, Rational(g0))) {
      std::string label = c.Describe();
      return {label, ToDoubles(*m)};
    }
  }
  if (prepared) return {"midpoint member", CentreMember(*prepared, g0)};
  return {"", {}};
}

void AddCurvesAt(const LoopAnalysis& l, const PreparedMargin* prepared, double g0, int budget, PlotData& out,
                 const Deadline& deadline, bool& expired) {
  const Drawn d = MemberFor(l, prepared, g0);
  if (d.polynomial.size() >= 2 && d.polynomial.back() != 0) {
    out.mikhailov.push_back(MikhailovCurve(d.polynomial, l.loop, d.label, g0, budget, deadline, expired));
  }
  if (!prepared || expired) return;
  const auto [lo, hi] = FrequencyRange(CentreMember(*prepared, g0));
  PlotCurve z{l.loop, prepared->interval ? "tsypkin_polyak" : "zero_exclusion_radius", "midpoint member and its value sets",
              g0, {}};
  // The ω where the value set comes closest to 0 (the margin's crossing) is drawn exactly.
  const Margin margin = RobustnessMargin(*prepared, g0);
  std::vector<double> forced;
  if (margin.cause == MarginCause::kCrossing) forced.push_back(margin.frequency);
  if (prepared->interval) {
    z.points = SampleWith(UnderDeadline(
                              [&](double omega) {
                                const auto p = TsypkinPolyakPoint(*prepared, g0, omega);
                                return p ? *p : std::make_pair(std::nan(""), std::nan(""));
                              },
                              deadline, expired),
                          lo, hi, budget, forced);
  } else {
    z.points = SampleWith(
        UnderDeadline([&](double omega) { return std::make_pair(omega, ZeroExclusionRadius(*prepared, g0, omega)); },
                      deadline, expired),
        lo, hi, budget, forced);
  }
  out.z.push_back(std::move(z));
}

}  // namespace

Status PlotOptions::Validate() const {
  if (point_budget < 8 || point_budget > 2000) {
    return InvalidArgument("the point budget must be between 8 and 2000", "plots.points");
  }
  return Status::Ok();
}

StatusOr<PlotData> MakePlots(const AnalysisResult& result, const PlotOptions& options, const Deadline& deadline) {
  constexpr const char* kStage = "the plots";
  bool expired = false;
  PlotData out;
  const int budget = options.point_budget;
  std::vector<double> requested(options.at_g0.begin(),
                                options.at_g0.begin() + std::min<size_t>(options.at_g0.size(), kMaxDrawnG0));
  for (const LoopAnalysis* l : {&result.inner, &result.outer}) {
    StatusOr<PreparedMargin> prepared = PrepareMargin(l->family);
    const PreparedMargin* pm = prepared.ok() && !l->never_stable ? &*prepared : nullptr;
    std::optional<double> g_lower;
    if (const NumericDetails* numeric = l->found.numeric()) {
      g_lower = numeric->bound.g_lower;
    } else if (l->g_lower) {
      g_lower = l->g_lower->value.ToDouble();
    }
    if (g_lower && *g_lower > 0) AddCurvesAt(*l, pm, *g_lower, budget, out, deadline, expired);
    for (double g0 : requested) AddCurvesAt(*l, pm, g0, budget, out, deadline, expired);
    if (expired) return deadline.Check(kStage);
    if (!pm) continue;
    double lo = 1e-2, hi = 1e4;
    std::vector<double> anchors = requested;
    if (g_lower && *g_lower > 0) anchors.push_back(*g_lower);
    if (!anchors.empty()) {
      lo = *std::min_element(anchors.begin(), anchors.end()) / 10;
      hi = *std::max_element(anchors.begin(), anchors.end()) * 10;
    }
    PlotCurve m{l->loop, "margin", "ρ(g0)", 0, {}};
    m.points = SampleCurve(UnderDeadline(
                               [&](double g0) {
                                 const Margin r = RobustnessMargin(*pm, g0);
                                 return std::make_pair(g0, r.value ? *r.value : std::nan(""));
                               },
                               deadline, expired),
                           lo, hi, budget, true);
    if (expired) return deadline.Check(kStage);
    out.margin.push_back(std::move(m));
  }
  return out;
}

}  // namespace dob
