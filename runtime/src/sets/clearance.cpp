// The SET `clearance` (singc/clearance.hpp): best-first branch and bound on the distance from
// a configuration to the boundary set, over the boxes of a chart's free quantities.
#include <singc/clearance.hpp>

#include "sets/boundary_over_chart.hpp"
#include "sets/chart_paving.hpp"
#include "sets/quantity_chart.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <string>

namespace singc {
namespace {

constexpr double kTurn = 2 * std::numbers::pi;

/// The distance on the circle between two angles.
double circle_distance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), kTurn);
  return std::min(d, kTurn - d);
}

/// The angle congruent to v in [lo, lo + 2 pi).
double turned_from(double v, double lo) {
  return lo + std::fmod(std::fmod(v - lo, kTurn) + kTurn, kTurn);
}

/// The distances from v to the points of a side, on the circle for an angle (a side of at most
/// a quarter turn, as the chart's boxes are), on the line otherwise.
struct SideDistance {
  double nearest, farthest, closest_point;
};

SideDistance side_distance(double v, Interval side, bool angle) {
  if (!angle) {
    const double p = std::clamp(v, side.lo, side.hi);
    return {std::abs(v - p), std::max(std::abs(v - side.lo), std::abs(side.hi - v)), p};
  }
  const double to_lo = circle_distance(v, side.lo), to_hi = circle_distance(v, side.hi);
  SideDistance d{0.0, 0.0, turned_from(v, side.lo)};
  if (d.closest_point > side.hi) {
    d.nearest = std::min(to_lo, to_hi);
    d.closest_point = to_lo < to_hi ? side.lo : side.hi;
  }
  // Along the arc the distance grows towards the antipode: it, or the farther end.
  const bool holds_antipode = turned_from(v + std::numbers::pi, side.lo) <= side.hi;
  d.farthest = holds_antipode ? std::numbers::pi : std::max(to_lo, to_hi);
  return d;
}

struct Open {
  double lower;  // the distance from the query to the box
  std::vector<Interval> sides;
  bool operator<(const Open& other) const { return lower > other.lower; }  // nearest on top
};

class Query {
 public:
  Query(const detail::QuantityChart& chart, const QuadraticSystem& cspace,
        const ClearanceQuery& query) {
    std::vector<int> over = query.over;
    if (over.empty()) {
      for (const auto& axis : chart.axes())
        if (cspace.quantities[std::size_t(axis.quantity)].role == Role::input)
          over.push_back(axis.quantity);
      if (over.empty())
        for (const auto& axis : chart.axes()) over.push_back(axis.quantity);
    }
    over_ = over;
    for (const int q : over) {
      const int axis = chart.axis_of(q);
      const std::string name = cspace.quantities.at(std::size_t(q)).name;
      if (axis < 0)
        throw std::invalid_argument("'" + name +
                                    "' is not a free quantity of the C-space (fixed, or following "
                                    "from the others): the distance is measured over free ones");
      const auto value = query.at.find(q);
      if (value == query.at.end())
        throw std::invalid_argument("--at gives no value of '" + name + "'");
      measured_.push_back(
          {std::size_t(axis), value->second, chart.axes()[std::size_t(axis)].angle});
    }
  }

  const std::vector<int>& over() const { return over_; }

  /// The nearest and farthest distances from the query to a box of the axes.
  std::pair<double, double> distances(const std::vector<Interval>& sides) const {
    double near = 0.0, far = 0.0;
    for (const Measured& m : measured_) {
      const SideDistance d = side_distance(m.value, sides[m.axis], m.angle);
      near += d.nearest * d.nearest;
      far += d.farthest * d.farthest;
    }
    // Widened past the rounding of the sums, the square roots and the turns' remainders.
    return {std::max(0.0, std::sqrt(near) * (1 - 1e-12) - 1e-12),
            std::sqrt(far) * (1 + 1e-12) + 1e-12};
  }

  /// The point of the box nearest the query (its centre on the axes not measured).
  std::vector<double> nearest_point(const std::vector<Interval>& sides) const {
    std::vector<double> p;
    for (const Interval& side : sides) p.push_back(side.mid());
    for (const Measured& m : measured_)
      p[m.axis] = side_distance(m.value, sides[m.axis], m.angle).closest_point;
    return p;
  }

 private:
  struct Measured {
    std::size_t axis;
    double value;
    bool angle;
  };
  std::vector<int> over_;
  std::vector<Measured> measured_;
};

std::vector<double> between(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> m(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) m[i] = 0.5 * (a[i] + b[i]);
  return m;
}

}  // namespace

ClearanceResult clearance(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                          const ClearanceQuery& query, const SolverOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const std::optional<detail::QuantityChart> chart = detail::QuantityChart::of(cspace);
  if (!chart)
    throw std::invalid_argument(
        "clearance needs a C-space that is a graph over its free quantities (a serial arm's, a "
        "planar R-P-R platform's); this one has loops of another shape");
  detail::BoundaryOverChart walls(*chart, cspace, boundary, options);
  if (!walls.has_kernel())
    throw std::invalid_argument(
        "clearance needs the boundary set '" + boundary.set + "' as a square kernel matrix " +
        (boundary.alternatives.empty() ? std::string("M(q) u = 0")
                                       : "M(q) u = 0, and this one is a union of systems"));
  const Query distance(*chart, cspace, query);

  std::priority_queue<Open> open;
  for (std::vector<Interval>& cell : detail::chart_cells(*chart))
    open.push({distance.distances(cell).first, std::move(cell)});

  ClearanceResult out;
  out.over = distance.over();
  out.upper = std::numeric_limits<double>::infinity();
  std::vector<double> nearest_axes;
  double stuck = std::numeric_limits<double>::infinity();  // boxes too small to split
  const auto out_of_time = [&] {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return (options.time_limit > 0 && seconds >= options.time_limit) ||
           (options.max_boxes > 0 && out.boxes >= options.max_boxes) ||
           (options.stop != nullptr && options.stop->load());
  };
  while (!open.empty() && std::min(open.top().lower, stuck) < out.upper - options.sigma) {
    if (out_of_time()) {
      out.complete = false;
      break;
    }
    Open box = open.top();
    open.pop();
    ++out.boxes;
    if (walls(box.sides, false) != detail::ChartVerdict::undecided) continue;  // free: no point
    // Opposite proven signs of det M at two points of the box: the segment between them, in
    // the box and on the C-space (a chart), crosses the boundary set. The two: the point
    // nearest the query and its mirror through the centre, a little beyond the box so that a
    // set on its far face is crossed too (the chart is the whole space of its axes, so the
    // segment stays on the C-space), and the box's hull with it bounds the distance.
    std::vector<double> a = distance.nearest_point(box.sides), b;
    std::vector<Interval> reach = box.sides;
    for (std::size_t k = 0; k < box.sides.size(); ++k) {
      const double mirror = box.sides[k].lo + box.sides[k].hi - a[k];
      double beyond = a[k] + (1.0 + 1e-3) * (mirror - a[k]);
      // Past a limited axis's range there is no C-space for the segment to cross.
      const auto& axis = chart->axes()[k];
      if (!axis.circle) beyond = std::clamp(beyond, axis.cuts.front(), axis.cuts.back());
      b.push_back(beyond);
      reach[k] = hull(reach[k], Interval(b[k]));
    }
    // Where the C-space covers only part of the reach (a joint limit's edge), the segment may
    // leave it: no crossing is proven there.
    Box over_reach;
    const bool on_cspace = chart->cover(reach, over_reach) == detail::QuantityChart::Cover::whole;
    const int sa = on_cspace ? walls.determinant_sign_at(a) : 0;
    const int sb = on_cspace ? walls.determinant_sign_at(b) : 0;
    if (sa != 0 && sb != 0 && sa != sb) {
      const double far = distance.distances(reach).second;
      if (far < out.upper) {
        out.upper = far;
        // The crossing found by bisection on the proven signs: the nearest configuration.
        for (int step = 0; step < 60; ++step) {
          const std::vector<double> m = between(a, b);
          const int sm = walls.determinant_sign_at(m);
          if (sm == 0) break;
          (sm == sa ? a : b) = m;
        }
        nearest_axes = between(a, b);
      }
    }
    std::size_t widest = 0;
    for (std::size_t k = 1; k < box.sides.size(); ++k)
      if (box.sides[k].width() > box.sides[widest].width()) widest = k;
    if (box.sides[widest].width() < 1e-4 * options.sigma) {
      stuck = std::min(stuck, box.lower);
      continue;
    }
    const double at = box.sides[widest].mid();
    std::vector<Interval> low = box.sides, high = box.sides;
    low[widest].hi = at;
    high[widest].lo = at;
    open.push({distance.distances(low).first, std::move(low)});
    open.push({distance.distances(high).first, std::move(high)});
  }
  out.lower = std::min(open.empty() ? out.upper : open.top().lower, stuck);
  if (!nearest_axes.empty()) out.nearest = chart->quantities_at(nearest_axes);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace singc
