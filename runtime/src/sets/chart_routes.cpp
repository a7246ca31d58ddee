// The paving `path` and `cuspidal` share (chart_routes.hpp): the leaves found through an index
// on their first side, a shortest chain of free leaves sharing faces between two points
// (Dijkstra over the leaves' centres), and its waypoints, each segment inside one leaf.
#include "sets/chart_routes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace singc::detail {
namespace {

using Sides = std::vector<Interval>;

constexpr double kTurn = 2 * std::numbers::pi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The gap between two sides: on the line, or on the circle for a whole turn.
double side_gap(Interval a, Interval b, bool circle) {
  double gap = kInfinity;
  for (const double shift : {0.0, -kTurn, kTurn}) {
    if (!circle && shift != 0.0) continue;
    gap = std::min(gap, std::max({0.0, b.lo + shift - a.hi, a.lo - b.hi - shift}));
  }
  return gap;
}

/// The least distance between points of two boxes of the axes (Euclidean, turns wrapped).
double box_gap(const Sides& a, const Sides& b, const QuantityChart& chart) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double g = side_gap(a[k], b[k], chart.axes()[k].circle);
    sum += g * g;
  }
  return std::sqrt(sum);
}

/// The boxes the boundary set may cross (the paving's undecided and untested leaves), sorted
/// on the first axis, for the least distance from a box to them.
class Obstacles {
 public:
  Obstacles(const std::vector<ChartLeaf>& leaves, const QuantityChart& chart) : chart_(chart) {
    for (const ChartLeaf& leaf : leaves)
      if (leaf.status == AspectStatus::boundary || leaf.status == AspectStatus::untested)
        boxes_.push_back(leaf.sides);
    std::sort(boxes_.begin(), boxes_.end(),
              [](const Sides& a, const Sides& b) { return a[0].lo < b[0].lo; });
    for (const Sides& b : boxes_) widest_ = std::max(widest_, b[0].width());
  }

  /// The least distance from `box` to an obstacle, or `limit` when none is nearer.
  double gap(const Sides& box, double limit) const {
    double best = limit;
    const bool circle = chart_.axes()[0].circle;
    for (const double shift : {0.0, -kTurn, kTurn}) {
      if (!circle && shift != 0.0) continue;
      // Obstacles whose first side starts within the window of the box shifted by a turn.
      const double from = box[0].lo + shift - limit - widest_, to = box[0].hi + shift + limit;
      auto it = std::lower_bound(boxes_.begin(), boxes_.end(), from,
                                 [](const Sides& b, double v) { return b[0].lo < v; });
      for (; it != boxes_.end() && (*it)[0].lo <= to; ++it)
        best = std::min(best, box_gap(box, *it, chart_));
    }
    return best;
  }

  /// The least distance from `box` to an obstacle (infinite when there is none).
  double nearest(const Sides& box) const {
    if (boxes_.empty()) return kInfinity;
    for (double limit = 0.01;; limit *= 4) {
      const double g = gap(box, limit);
      if (g < limit || limit > 16 * kTurn) return g;
    }
  }

 private:
  const QuantityChart& chart_;
  std::vector<Sides> boxes_;
  double widest_ = 0.0;
};

Sides point_box(const std::vector<double>& p) {
  Sides out;
  for (const double v : p) out.emplace_back(v);
  return out;
}

std::vector<double> centre(const Sides& box) {
  std::vector<double> c;
  for (const Interval& side : box) c.push_back(side.mid());
  return c;
}

/// The distance between two points of the axes (turns wrapped).
double distance(const std::vector<double>& a, const std::vector<double>& b,
                const QuantityChart& chart) {
  return box_gap(point_box(a), point_box(b), chart);
}

/// The face two neighbouring leaves share: a point in the middle of it, in each leaf's own
/// coordinates (across the seam of a turn, pi in one and -pi in the other).
std::pair<std::vector<double>, std::vector<double>> shared_face(const Sides& a, const Sides& b) {
  std::vector<double> in_a, in_b;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].hi == b[k].lo || a[k].lo == b[k].hi) {
      const double v = a[k].hi == b[k].lo ? a[k].hi : a[k].lo;
      in_a.push_back(v);
      in_b.push_back(v);
    } else if (a[k].lo < b[k].hi && b[k].lo < a[k].hi) {
      const double v = 0.5 * (std::max(a[k].lo, b[k].lo) + std::min(a[k].hi, b[k].hi));
      in_a.push_back(v);
      in_b.push_back(v);
    } else {  // the seam: a's upper end is b's lower one a turn on, or the reverse
      const bool up = std::abs(a[k].hi - (b[k].lo + kTurn)) < 1e-12;
      in_a.push_back(up ? a[k].hi : a[k].lo);
      in_b.push_back(up ? b[k].lo : b[k].hi);
    }
  }
  return {in_a, in_b};
}

/// Whether two configurations (a value per quantity) are at most sigma apart in every one.
bool close(const std::vector<double>& a, const std::vector<double>& b, const QuadraticSystem& s,
           double sigma) {
  for (std::size_t q = 0; q < a.size(); ++q) {
    const double d = s.quantities[q].kind == QuantityKind::angle
                         ? std::remainder(a[q] - b[q], kTurn)
                         : a[q] - b[q];
    if (std::abs(d) > sigma) return false;
  }
  return true;
}

/// Appends the waypoints of the segment from a to b (points of the axes, in one box) after a,
/// as many as keep consecutive ones sigma apart in every quantity.
void add_segment(const QuantityChart& chart, const QuadraticSystem& s, const std::vector<double>& a,
                 const std::vector<double>& b, double sigma,
                 std::vector<std::vector<double>>& out) {
  const auto at = [&](double t) {
    std::vector<double> p(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) p[k] = a[k] + t * (b[k] - a[k]);
    return chart.quantities_at(p);
  };
  constexpr std::size_t kMostSteps = std::size_t(1) << 20;
  for (std::size_t n = 1;; n *= 2) {
    // At the most steps, every point: the segment whole, however coarse.
    const bool last = n >= kMostSteps;
    std::vector<std::vector<double>> points{at(0.0)};
    bool fine = true;
    for (std::size_t j = 1; j <= n && (fine || last); ++j) {
      points.push_back(at(double(j) / double(n)));
      fine = fine && close(points[j - 1], points[j], s, sigma);
    }
    if (fine || last) {
      out.insert(out.end(), points.begin() + 1, points.end());
      return;
    }
  }
}

/// Angles made continuous along the path: each the turn of its value nearest the one before.
void unwrap(const QuadraticSystem& s, std::vector<std::vector<double>>& path) {
  for (std::size_t i = 1; i < path.size(); ++i)
    for (std::size_t q = 0; q < s.quantities.size(); ++q)
      if (s.quantities[q].kind == QuantityKind::angle)
        path[i][q] = path[i - 1][q] + std::remainder(path[i][q] - path[i - 1][q], kTurn);
}

/// The shortest chain of free leaves from `start` to `goal` through shared faces, over the
/// leaves that `usable` accepts; empty when there is none.
template <class Usable>
std::vector<std::size_t> chain(const ChartPaving& paving, std::size_t start, std::size_t goal,
                               const QuantityChart& chart, const Usable& usable) {
  const std::size_t n = paving.leaves.size();
  std::vector<std::vector<std::size_t>> next(n);
  for (const auto& [a, b] : paving.faces) next[a].push_back(b), next[b].push_back(a);
  std::vector<double> cost(n, kInfinity);
  std::vector<std::size_t> before(n, n);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[start] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [c, l] = open.top();
    open.pop();
    if (c > cost[l]) continue;
    if (l == goal) break;
    const std::vector<double> here = centre(paving.leaves[l].sides);
    for (const std::size_t m : next[l]) {
      if (!usable(m)) continue;
      const double step = c + distance(here, centre(paving.leaves[m].sides), chart);
      if (step < cost[m]) cost[m] = step, before[m] = l, open.push({step, m});
    }
  }
  if (cost[goal] == kInfinity) return {};
  std::vector<std::size_t> out{goal};
  while (out.back() != start) out.push_back(before[out.back()]);
  std::reverse(out.begin(), out.end());
  return out;
}

/// p with each angle turned into the box's side where it lies there a turn away.
std::vector<double> into(const Sides& box, std::vector<double> p, const QuantityChart& chart) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!chart.axes()[k].circle) continue;
    p[k] = std::remainder(p[k], kTurn);
    if (!box[k].contains(p[k])) p[k] += box[k].contains(p[k] + kTurn) ? kTurn : -kTurn;
  }
  return p;
}

/// Whether two sides meet (on the circle for a whole turn).
bool sides_meet(Interval a, Interval b, bool circle) {
  return side_gap(a, b, circle) == 0.0;
}

/// The length two sides share (on the circle for a whole turn): 0 when they only touch.
double shared_length(Interval a, Interval b, bool circle) {
  double most = 0.0;
  for (const double shift : {0.0, -kTurn, kTurn}) {
    if (!circle && shift != 0.0) continue;
    most = std::max(most, std::min(a.hi, b.hi + shift) - std::max(a.lo, b.lo + shift));
  }
  return most;
}

/// Whether two boxes share a face or more: positive length on every axis but at most one, and
/// meet on that one. The C-space over two boxes it covers whole then passes from one to the
/// other (never two boxes touching at an edge or a corner: method.md section 8).
bool share_a_face(const Sides& a, const Sides& b, const QuantityChart& chart) {
  int touching = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const bool circle = chart.axes()[k].circle;
    if (!sides_meet(a[k], b[k], circle)) return false;
    touching += shared_length(a[k], b[k], circle) > 0.0 ? 0 : 1;
  }
  return touching <= 1;
}

bool meets(const Sides& a, const Sides& b, const QuantityChart& chart) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!sides_meet(a[k], b[k], chart.axes()[k].circle)) return false;
  return true;
}

}  // namespace

ChartRoutes::ChartRoutes(const QuantityChart& chart, const QuadraticSystem& cspace,
                         const QuadraticSystem& boundary, const SolverOptions& options,
                         const PhaseProgressCallback& on_progress)
    : chart_(chart),
      cspace_(cspace),
      sigma_(options.sigma),
      fine_(options),
      tester_(chart, cspace, boundary, options) {
  fine_.sigma = options.sigma / 4;
  paving_ = pave_chart(
      chart, [&](const Sides& sides, bool finest) { return tester_(sides, finest); }, options,
      on_progress);
  by_first_.resize(paving_.leaves.size());
  for (std::size_t l = 0; l < by_first_.size(); ++l) by_first_[l] = l;
  std::sort(by_first_.begin(), by_first_.end(), [&](std::size_t a, std::size_t b) {
    return paving_.leaves[a].sides[0].lo < paving_.leaves[b].sides[0].lo;
  });
  for (const ChartLeaf& leaf : paving_.leaves)
    widest_first_ = std::max(widest_first_, leaf.sides[0].width());
}

template <class Visit>
void ChartRoutes::each_leaf_meeting(const Sides& sides, const Visit& visit) const {
  const bool circle = chart_.axes()[0].circle;
  std::vector<std::size_t> met;
  for (const double shift : {0.0, -kTurn, kTurn}) {
    if (!circle && shift != 0.0) continue;
    const double from = sides[0].lo + shift - widest_first_, to = sides[0].hi + shift;
    auto it = std::lower_bound(
        by_first_.begin(), by_first_.end(), from,
        [&](std::size_t l, double v) { return paving_.leaves[l].sides[0].lo < v; });
    for (; it != by_first_.end() && paving_.leaves[*it].sides[0].lo <= to; ++it) {
      const Sides& leaf = paving_.leaves[*it].sides;
      bool meets = true;
      for (std::size_t k = 0; k < sides.size() && meets; ++k)
        meets = sides_meet(leaf[k], sides[k], chart_.axes()[k].circle);
      if (meets) met.push_back(*it);
    }
  }
  std::sort(met.begin(), met.end());
  met.erase(std::unique(met.begin(), met.end()), met.end());
  for (const std::size_t l : met) visit(paving_.leaves[l], l);
}

std::size_t ChartRoutes::free_leaf(const std::vector<double>& p, const std::string& end) const {
  // A free leaf holding p when there is one; otherwise what holds it says why not.
  // Turns into [-pi, pi], where the leaves are: a value given a turn or more away.
  std::vector<double> within = p;
  for (std::size_t k = 0; k < within.size(); ++k)
    if (chart_.axes()[k].circle) within[k] = std::remainder(within[k], kTurn);
  int held = -1;
  each_leaf_meeting(point_box(within), [&](const ChartLeaf&, std::size_t l) {
    if (held >= 0 && paving_.leaves[std::size_t(held)].status == AspectStatus::free) return;
    held = int(l);
  });
  const AspectStatus status =
      held < 0 ? AspectStatus::boundary : paving_.leaves[std::size_t(held)].status;
  if (status == AspectStatus::free) return std::size_t(held);
  if (status == AspectStatus::unjoined)
    throw std::invalid_argument(end + " lies on the C-space's edge (a joint limit cuts its box)");
  if (status == AspectStatus::untested)
    throw std::invalid_argument(end +
                                " lies in a box the paving did not reach (a limit stopped it)");
  std::ostringstream text;
  text << end << " is not proven free of the boundary at sigma " << sigma_
       << ": it may be singular (or try a smaller --sigma)";
  throw std::invalid_argument(text.str());
}

int ChartRoutes::region_over(const Sides& sides) const {
  int region = -1;
  bool one = true, any = false;
  each_leaf_meeting(sides, [&](const ChartLeaf& leaf, std::size_t) {
    any = true;
    if (leaf.status != AspectStatus::free || leaf.region < 0 ||
        (region >= 0 && leaf.region != region))
      one = false;
    region = leaf.region;
  });
  return any && one ? region : -1;
}

int ChartRoutes::region_near(const Sides& sides) {
  const int coarse = region_over(sides);
  if (coarse >= 0) return coarse;
  // The undecided leaves the sides meet are paved again, finer; any other kind of leaf there
  // (on the C-space's edge, untested) keeps the sides out of every region.
  std::vector<std::size_t> undecided;
  std::set<int> coarse_regions;
  bool elsewhere = false;
  each_leaf_meeting(sides, [&](const ChartLeaf& leaf, std::size_t l) {
    if (leaf.status == AspectStatus::boundary) undecided.push_back(l);
    if (leaf.status == AspectStatus::free && leaf.region >= 0) coarse_regions.insert(leaf.region);
    elsewhere = elsewhere || (leaf.status != AspectStatus::boundary &&
                              (leaf.status != AspectStatus::free || leaf.region < 0));
  });
  if (elsewhere || undecided.empty()) return -1;
  // Where the undecided band is thicker than one leaf the fine free boxes may reach no coarse
  // free one: then the band's next ring of undecided leaves is paved too.
  for (int ring = 0; ring < kRings; ++ring) {
    const int region = fine_region(sides, undecided, coarse_regions);
    if (region != kUnreached) return region;
    std::set<std::size_t> wider(undecided.begin(), undecided.end());
    for (const std::size_t u : undecided)
      each_leaf_meeting(paving_.leaves[u].sides, [&](const ChartLeaf& leaf, std::size_t l) {
        if (leaf.status == AspectStatus::boundary) wider.insert(l);
      });
    if (wider.size() == undecided.size() || wider.size() > kMostUndecided) return -1;
    undecided.assign(wider.begin(), wider.end());
  }
  return -1;
}

int ChartRoutes::fine_region(const Sides& sides, const std::vector<std::size_t>& undecided,
                             const std::set<int>& coarse) {
  const ChartPaving fine = pave_chart(chart_,
                                      [&](const Sides& box, bool finest) {
                                        const bool near = std::any_of(
                                            undecided.begin(), undecided.end(), [&](std::size_t u) {
                                              return meets(box, paving_.leaves[u].sides, chart_);
                                            });
                                        return near ? tester_(box, finest) : ChartVerdict::outside;
                                      },
                                      fine_, {});
  if (!fine.complete) return -1;
  // The fine region that holds the whole of `sides`.
  int local = -1;
  for (const ChartLeaf& leaf : fine.leaves) {
    if (!meets(leaf.sides, sides, chart_)) continue;
    if (leaf.status != AspectStatus::free || leaf.region < 0 ||
        (local >= 0 && leaf.region != local))
      return -1;
    local = leaf.region;
  }
  if (local < 0) return -1;
  // The coarse regions its free boxes pass into through a face.
  // A coarse free leaf that meets the sides borders the fine region too (the sides lie in it).
  std::set<int> reached = coarse;
  for (const ChartLeaf& leaf : fine.leaves) {
    if (leaf.region != local) continue;
    each_leaf_meeting(leaf.sides, [&](const ChartLeaf& coarse_leaf, std::size_t) {
      if (coarse_leaf.status == AspectStatus::free && coarse_leaf.region >= 0 &&
          share_a_face(leaf.sides, coarse_leaf.sides, chart_))
        reached.insert(coarse_leaf.region);
    });
  }
  if (reached.empty()) return kUnreached;
  return reached.size() == 1 ? *reached.begin() : -1;
}

PathOutcome ChartRoutes::route(const std::vector<double>& from, const std::vector<double>& to,
                               double clearance, PathResult& out) const {
  const QuantityChart& chart = chart_;
  const std::size_t start = free_leaf(from, "--from");
  const std::size_t goal = free_leaf(to, "--to");
  const Obstacles obstacles(paving_.leaves, chart);
  std::vector<signed char> usable(paving_.leaves.size(), -1);  // -1 until asked
  const auto accepts = [&](std::size_t l) {
    if (paving_.leaves[l].status != AspectStatus::free) return false;
    if (clearance <= 0.0) return true;
    if (usable[l] < 0) usable[l] = obstacles.gap(paving_.leaves[l].sides, clearance) >= clearance;
    return usable[l] == 1;
  };
  if (paving_.leaves[start].region != paving_.leaves[goal].region || !accepts(start) ||
      !accepts(goal))
    return PathOutcome::apart;
  const std::vector<std::size_t> boxes = chain(paving_, start, goal, chart, accepts);
  if (boxes.empty()) return PathOutcome::apart;

  // Through each box from where the path enters it to where it leaves: one segment per box.
  out.waypoints.assign(1, chart.quantities_at(from));
  std::vector<double> entry = into(paving_.leaves[start].sides, from, chart);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Sides& box = paving_.leaves[boxes[i]].sides;
    std::vector<double> exit = into(paving_.leaves[goal].sides, to, chart), next_entry;
    if (i + 1 < boxes.size())
      std::tie(exit, next_entry) = shared_face(box, paving_.leaves[boxes[i + 1]].sides);
    add_segment(chart, cspace_, entry, exit, sigma_, out.waypoints);
    entry = next_entry;
  }
  out.waypoints.back() = chart.quantities_at(to);
  unwrap(cspace_, out.waypoints);

  out.boxes_crossed = boxes.size();
  // Each point of a segment is within half its length of an end: the segment's clearance is
  // at least the nearer end's less that.
  const auto axes_of = [&](const std::vector<double>& waypoint) {
    std::vector<double> p;
    for (std::size_t k = 0; k < chart.axes().size(); ++k) {
      const double v = waypoint[std::size_t(chart.axes()[k].quantity)];
      p.push_back(chart.axes()[k].circle ? std::remainder(v, kTurn) : v);
    }
    return p;
  };
  std::vector<double> here = axes_of(out.waypoints.front());
  double near_here = obstacles.nearest(point_box(here));
  out.length = 0.0;
  out.smallest_clearance = near_here;
  for (std::size_t i = 1; i < out.waypoints.size(); ++i) {
    const std::vector<double> there = axes_of(out.waypoints[i]);
    const double near_there = obstacles.nearest(point_box(there));
    const double step = distance(here, there, chart);
    out.length += step;
    out.smallest_clearance =
        std::min(out.smallest_clearance, std::max(0.0, std::min(near_here, near_there) - step / 2));
    here = there;
    near_here = near_there;
  }
  return PathOutcome::found;
}

}  // namespace singc::detail
