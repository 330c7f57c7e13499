#include "solvers/numeric/curve_sampling.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <queue>

namespace dob {
namespace {

constexpr double kMinTurn = 0.05;         // rad: a straight stretch still counts as this curved
constexpr double kUniformWeight = 1e-3;   // every segment is refined eventually
constexpr double kMinRelativeWidth = 1e-13;
// Near a pole the chords grow without bound as the segment shrinks: cap the shape term per unit
// of relative width, so that a pole gets a few levels of extra refinement, not the whole budget.
constexpr double kMaxShapePerWidth = 64;
constexpr double kViewMargin = 10;  // extents beyond the robust box: out of view

struct Node {
  double t, u;  // u = t, or log t with log spacing: the variable the grid is uniform in
  double x, y;
  bool finite;
  int prev, next;
  int stamp = 0;  // bumped whenever the score of the segment starting here changes
};

struct Entry {
  double score;
  int left, stamp;
  bool operator<(const Entry& o) const { return score != o.score ? score < o.score : left > o.left; }
};

bool OppositeSigns(double a, double b) { return (a > 0 && b < 0) || (a < 0 && b > 0); }

class Sampler {
 public:
  Sampler(const std::function<std::pair<double, double>(double)>& f, bool log_spacing, double span)
      : f_(f), log_(log_spacing), span_(span) {}

  int Add(double t, int prev, int next) {
    const std::pair<double, double> v = f_(t);
    const bool finite = std::isfinite(v.first) && std::isfinite(v.second);
    nodes_.push_back({t, log_ ? std::log(t) : t, v.first, v.second, finite, prev, next});
    const int id = static_cast<int>(nodes_.size()) - 1;
    if (prev >= 0) nodes_[static_cast<std::size_t>(prev)].next = id;
    if (next >= 0) nodes_[static_cast<std::size_t>(next)].prev = id;
    return id;
  }

  // The scale of the curve from the coarse samples: the box between the 5th and 95th percentiles
  // of x and of y, so that a spike at a pole does not flatten everything else. Samples more than
  // kViewMargin extents outside that box are "out of view".
  void SetExtent() {
    std::vector<double> xs, ys;
    for (const Node& n : nodes_)
      if (n.finite) xs.push_back(n.x), ys.push_back(n.y);
    if (xs.empty()) return;
    std::sort(xs.begin(), xs.end());
    std::sort(ys.begin(), ys.end());
    const double last = static_cast<double>(xs.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(0.05 * last));
    const auto hi = static_cast<std::size_t>(std::ceil(0.95 * last));
    double x0 = xs[lo], x1 = xs[hi], y0 = ys[lo], y1 = ys[hi];
    extent_ = std::hypot(x1 - x0, y1 - y0);
    if (!(extent_ > 0)) {  // nearly constant apart from outliers: the full range, else any scale
      x0 = xs.front(), x1 = xs.back(), y0 = ys.front(), y1 = ys.back();
      extent_ = std::hypot(x1 - x0, y1 - y0);
      if (!(extent_ > 0)) extent_ = std::max({1.0, std::fabs(x0), std::fabs(y0)});
    }
    if (!std::isfinite(extent_)) extent_ = DBL_MAX;
    const double margin = kViewMargin * extent_;
    view_x0_ = x0 - margin, view_x1_ = x1 + margin, view_y0_ = y0 - margin, view_y1_ = y1 + margin;
  }

  // Rescores the segment starting at `left` and queues it when it may be split.
  void Update(int left) {
    if (left < 0) return;
    Node& n = node(left);
    ++n.stamp;
    const double s = Score(left);
    if (s > 0) queue_.push({s, left, n.stamp});
  }

  // Splits the best segment; false when none is left to split.
  bool SplitBest() {
    while (!queue_.empty()) {
      const Entry e = queue_.top();
      queue_.pop();
      if (e.stamp != node(e.left).stamp) continue;  // stale
      const int left = e.left, right = node(left).next;
      const int mid = Add(Midpoint(left, right), left, right);
      Update(node(left).prev);
      Update(left);
      Update(mid);
      Update(right);
      return true;
    }
    return false;
  }

  std::vector<CurvePoint> Points(int first, int* dropped) const {
    std::vector<CurvePoint> out;
    int bad = 0;
    for (int i = first; i >= 0; i = node(i).next) {
      const Node& n = node(i);
      if (n.finite)
        out.push_back({n.t, n.x, n.y});
      else
        ++bad;
    }
    if (dropped != nullptr) *dropped = bad;
    return out;
  }

 private:
  Node& node(int i) { return nodes_[static_cast<std::size_t>(i)]; }
  const Node& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }

  double Midpoint(int left, int right) const {
    const Node &a = node(left), &b = node(right);
    return log_ ? std::sqrt(a.t) * std::sqrt(b.t) : a.t + (b.t - a.t) / 2;
  }

  // Angle between the chords a→b and b→c, in [0, π]; 0 when a chord is missing or degenerate.
  double Turn(int a, int b, int c) const {
    if (a < 0 || c < 0) return 0;
    const Node &p = node(a), &q = node(b), &r = node(c);
    if (!p.finite || !q.finite || !r.finite) return 0;
    const double ux = q.x - p.x, uy = q.y - p.y, vx = r.x - q.x, vy = r.y - q.y;
    const double cross = ux * vy - uy * vx, dot = ux * vx + uy * vy;
    if (cross == 0 && dot == 0) return 0;
    const double angle = std::atan2(std::fabs(cross), dot);
    return std::isfinite(angle) ? angle : 0;
  }

  bool InView(const Node& n) const {
    return n.finite && n.x >= view_x0_ && n.x <= view_x1_ && n.y >= view_y0_ && n.y <= view_y1_;
  }

  double Score(int left) const {
    const int right = node(left).next;
    if (right < 0) return 0;
    const Node &a = node(left), &b = node(right);
    const double width = (b.u - a.u) / span_;
    const double t = Midpoint(left, right);
    if (width < kMinRelativeWidth || !(t > a.t && t < b.t)) return 0;
    const bool a_seen = InView(a), b_seen = InView(b);
    if (!a_seen && !b_seen) return kUniformWeight * width;       // nothing to draw between them
    if (!a_seen || !b_seen) return (1 + kUniformWeight) * width;  // where the curve leaves the view
    const double chord = std::hypot(b.x - a.x, b.y - a.y) / extent_;
    const double turn = std::max(Turn(a.prev, left, right), Turn(left, right, b.next));
    const double shape = (std::isfinite(chord) ? chord : kMaxShapePerWidth) * std::max(turn, kMinTurn);
    double score = std::min(shape, kMaxShapePerWidth * width) + kUniformWeight * width;
    if (OppositeSigns(a.x, b.x) || OppositeSigns(a.y, b.y)) score += width;
    return score;
  }

  const std::function<std::pair<double, double>(double)>& f_;
  bool log_;
  double span_;
  double extent_ = 1;
  double view_x0_ = -DBL_MAX, view_x1_ = DBL_MAX, view_y0_ = -DBL_MAX, view_y1_ = DBL_MAX;
  std::vector<Node> nodes_;
  std::priority_queue<Entry> queue_;
};

}  // namespace

std::vector<CurvePoint> SampleCurve(const std::function<std::pair<double, double>(double)>& f, double t_lo,
                                    double t_hi, int budget, bool log_spacing, int* dropped) {
  if (dropped != nullptr) *dropped = 0;
  if (!f || budget < 2 || !std::isfinite(t_lo) || !std::isfinite(t_hi) || !(t_lo < t_hi)) return {};
  if (log_spacing && !(t_lo > 0)) return {};
  const double span = log_spacing ? std::log(t_hi) - std::log(t_lo) : t_hi - t_lo;
  if (!std::isfinite(span) || !(span > 0)) return {};

  Sampler sampler(f, log_spacing, span);
  // A quarter of the budget on the grid: enough not to miss gross features, the rest adaptive.
  const int coarse = std::clamp(budget / 4, std::min(budget, 5), budget);
  int previous = -1;
  for (int i = 0; i < coarse; ++i) {
    const double s = static_cast<double>(i) / (coarse - 1);
    double t = log_spacing ? std::exp(std::log(t_lo) + span * s) : t_lo + (t_hi - t_lo) * s;
    if (i == 0) t = t_lo;
    if (i == coarse - 1) t = t_hi;
    previous = sampler.Add(t, previous, -1);
  }
  sampler.SetExtent();
  for (int i = 0; i < coarse; ++i) sampler.Update(i);
  int used = coarse;
  while (used < budget && sampler.SplitBest()) ++used;
  return sampler.Points(0, dropped);
}

}  // namespace dob
