// Free segments of a chart's axes (free_segment.hpp): the tries round the circle axes, a few
// point tests to reject a try fast, then a cover of boxes cut at the chart's quarter turns and
// halved until det M's sign is proven over each.
#include "sets/free_segment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singc::detail {
namespace {

constexpr double kTurn = 2 * std::numbers::pi;
/// Points tested before the boxes, in halving order (the middle first).
constexpr int kSamples = 64;
/// Halvings of a piece at most: a piece is at least 2^-14 of the segment.
constexpr int kDepth = 14;
/// Boxes of one try at most.
constexpr std::size_t kMostBoxes = 20000;
/// Circle axes turned the long way round at most, in one try.
constexpr int kMostLongWays = 6;

using Point = std::vector<double>;

Point along(const Point& from, const Point& step, double t) {
  Point p = from;
  for (std::size_t k = 0; k < p.size(); ++k) p[k] += t * step[k];
  return p;
}

/// The steps of the tries: each circle axis's turn from `from` to `to` the short way, or the
/// long way, shorter steps first.
std::vector<Point> tries(const QuantityChart& chart, const Point& from, const Point& to) {
  Point short_way(from.size());
  std::vector<std::size_t> circles;
  for (std::size_t k = 0; k < from.size(); ++k) {
    const bool circle = chart.axes()[k].circle;
    short_way[k] = circle ? std::remainder(to[k] - from[k], kTurn) : to[k] - from[k];
    if (circle) circles.push_back(k);
  }
  const std::size_t n = std::min<std::size_t>(circles.size(), kMostLongWays);
  std::vector<Point> out;
  for (std::size_t mask = 0; mask < (std::size_t(1) << n); ++mask) {
    Point step = short_way;
    for (std::size_t b = 0; b < n; ++b)
      if (mask & (std::size_t(1) << b)) {
        double& d = step[circles[b]];
        d -= std::copysign(kTurn, d);
      }
    out.push_back(std::move(step));
  }
  auto length = [](const Point& p) {
    double sum = 0;
    for (const double v : p) sum += v * v;
    return sum;
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const Point& a, const Point& b) { return length(a) < length(b); });
  return out;
}

/// Where the segment crosses a cut of the chart (a quarter turn, a turn away, or a range's
/// end), in (0, 1), sorted: on each piece between them cos and sin are monotone, so the
/// enclosures over a piece's box are tight.
std::vector<double> crossings(const QuantityChart& chart, const Point& from, const Point& step) {
  std::vector<double> ts{0.0, 1.0};
  for (std::size_t k = 0; k < from.size(); ++k) {
    if (step[k] == 0.0) continue;
    const QuantityChart::Axis& a = chart.axes()[k];
    const double lo = std::min(from[k], from[k] + step[k]);
    const double hi = std::max(from[k], from[k] + step[k]);
    for (const double cut : a.cuts) {
      const int turns = a.circle ? int(std::ceil((hi - lo) / kTurn)) + 2 : 0;
      // The cut's last turn at or below lo, then each turn up past hi.
      const double base = a.circle ? cut + kTurn * std::floor((lo - cut) / kTurn) : cut;
      for (int m = a.circle ? -1 : 0; m <= turns; ++m) {
        const double t = (base + m * kTurn - from[k]) / step[k];
        if (t > 0.0 && t < 1.0) ts.push_back(t);
      }
    }
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end(), [](double a, double b) { return b - a < 1e-12; }),
           ts.end());
  ts.back() = 1.0;
  return ts;
}

/// The box of the axes over the piece between two points, each angle's side moved a whole
/// number of turns so that its middle is in (-pi, pi].
std::vector<Interval> piece_box(const QuantityChart& chart, const Point& a, const Point& b) {
  std::vector<Interval> sides;
  for (std::size_t k = 0; k < a.size(); ++k) {
    double lo = std::min(a[k], b[k]), hi = std::max(a[k], b[k]);
    if (chart.axes()[k].circle) {
      const double shift = kTurn * std::ceil((0.5 * (lo + hi) - std::numbers::pi) / kTurn);
      lo -= shift;
      hi -= shift;
    }
    sides.push_back({lo, hi});
  }
  return sides;
}

/// The boxes along one try, appended as each piece is proven.
class Tube {
 public:
  Tube(const BoundaryOverChart& tester, const QuantityChart& chart, const Point& from,
       const Point& step, int sign)
      : tester_(tester), chart_(chart), from_(from), step_(step), sign_(sign) {}

  /// Whether [t0, t1] is covered, its boxes' far ends appended to the waypoints.
  bool piece(double t0, double t1, int depth) {
    const Point a = along(from_, step_, t0), b = along(from_, step_, t1);
    const std::vector<Interval> sides = piece_box(chart_, a, b);
    Box box;
    const bool on_cspace = chart_.cover(sides, box) == QuantityChart::Cover::whole;
    if (on_cspace && tester_.determinant_sign(sides) == sign_) {
      waypoints_.push_back(b);
      return ++boxes_ <= kMostBoxes;
    }
    if (depth >= kDepth) return false;
    const double mid = 0.5 * (t0 + t1);
    return piece(t0, mid, depth + 1) && piece(mid, t1, depth + 1);
  }

  FreeSegment done() {
    FreeSegment out;
    out.waypoints.push_back(from_);
    out.waypoints.insert(out.waypoints.end(), waypoints_.begin(), waypoints_.end());
    out.boxes = boxes_;
    return out;
  }

 private:
  const BoundaryOverChart& tester_;
  const QuantityChart& chart_;
  const Point& from_;
  const Point& step_;
  const int sign_;
  std::vector<Point> waypoints_;
  std::size_t boxes_ = 0;
};

/// Whether det M has the sign `sign` at the test points: t = 1/2, 1/4, 3/4, 1/8, ...
bool samples_agree(const BoundaryOverChart& tester, const Point& from, const Point& step,
                   int sign) {
  for (int denominator = 2, tested = 0; tested < kSamples; denominator *= 2)
    for (int numerator = 1; numerator < denominator && tested < kSamples; numerator += 2, ++tested)
      if (tester.determinant_sign_at(along(from, step, double(numerator) / denominator)) != sign)
        return false;
  return true;
}

}  // namespace

std::optional<FreeSegment> free_segment(const BoundaryOverChart& tester, const QuantityChart& chart,
                                        const Point& from, const Point& to, int sign) {
  if (sign == 0) return std::nullopt;
  for (const Point& step : tries(chart, from, to)) {
    if (!samples_agree(tester, from, step, sign)) continue;
    Tube tube(tester, chart, from, step, sign);
    const std::vector<double> ts = crossings(chart, from, step);
    bool covered = true;
    for (std::size_t i = 0; i + 1 < ts.size() && covered; ++i)
      covered = tube.piece(ts[i], ts[i + 1], 0);
    if (covered) return tube.done();
  }
  return std::nullopt;
}

}  // namespace singc::detail
