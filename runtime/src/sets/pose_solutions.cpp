// The configurations of one pose (pose_solutions.hpp): the C-space with the pose held searched
// at a fine sigma, its boxes grouped where they touch, and each group proven to hold one
// isolated configuration by a Krawczyk certificate.
#include "sets/pose_solutions.hpp"

#include "sets/path_ends.hpp"
#include "sets/union_find.hpp"

#include <singc/angle.hpp>
#include <singc/certify.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace singc::detail {
namespace {

constexpr double kTurn = 2 * std::numbers::pi;
/// The search's sigma: narrow enough for the certificate of an isolated point, which tolerates
/// far wider boxes than a curve's; a pose of Wenger's 3R takes a few dozen boxes.
constexpr double kSearchSigma = 1e-4;
/// Random starts of Newton's method on a chart too wide to search (kMostSearchedAxes); their
/// seed is fixed, so that a pose gives the same configurations every run.
constexpr int kNewtonStarts = 480;
constexpr std::uint64_t kNewtonSeed = 1;
/// Two of Newton's points closer than this on every axis are one configuration.
constexpr double kSamePoint = 1e-7;

bool boxes_meet(const Box& a, const Box& b, const std::vector<int>& configuration) {
  return std::all_of(configuration.begin(), configuration.end(), [&](int v) {
    return a[std::size_t(v)].lo <= b[std::size_t(v)].hi &&
           b[std::size_t(v)].lo <= a[std::size_t(v)].hi;
  });
}

/// A group of the search's boxes and what its hull's certificate proved.
struct Group {
  std::vector<std::size_t> members;
  Box hull;
  bool certified = false;
  Box region;  ///< the certificate's region (the hull when not certified)
  std::string reason;
};

/// The hull of the members and its certificate: certified only when the certificate's
/// parameters are exactly the held variables, so that it proves isolated points.
void certify_group(const QuadraticSystem& s, const std::vector<Box>& boxes,
                   const std::vector<int>& held, Group& g) {
  g.hull = boxes[g.members.front()];
  for (const std::size_t m : g.members)
    for (std::size_t v = 0; v < g.hull.size(); ++v) g.hull[v] = hull(g.hull[v], boxes[m][v]);
  const Certificate c = certify(s, g.hull);
  g.certified = c.certified && c.parameters == held;
  g.region = g.certified ? c.region : g.hull;
  g.reason = c.certified && !g.certified ? "its certificate is not of an isolated point" : c.reason;
  // The region is padded around the hull: where it passes a coordinate's range (a slide's
  // limit is a bound of the box, not a row) the one solution it proves may lie outside the
  // C-space.
  for (std::size_t v = 0; v < s.variables.size() && g.certified; ++v)
    if (s.variables[v].kind == VariableKind::coordinate &&
        !is_subset({g.region[v]}, {s.initial_box[v]})) {
      g.certified = false;
      g.region = g.hull;
      g.reason = "its certificate reaches past the range of " + s.variables[v].name;
    }
}

/// The groups of boxes that touch, each joined again where their certified regions meet
/// (the two may hold one configuration).
std::vector<Group> groups_of(const QuadraticSystem& s, const std::vector<Box>& boxes,
                             const std::vector<int>& held) {
  const std::vector<int> configuration = s.configuration_variables();
  UnionFind sets(boxes.size());
  for (std::size_t a = 0; a < boxes.size(); ++a)
    for (std::size_t b = a + 1; b < boxes.size(); ++b)
      if (boxes_meet(boxes[a], boxes[b], configuration)) sets.join(a, b);
  std::vector<Group> groups;
  std::vector<int> group_of(boxes.size(), -1);
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const std::size_t root = sets.find(b);
    if (group_of[root] < 0) group_of[root] = int(groups.size()), groups.emplace_back();
    groups[std::size_t(group_of[root])].members.push_back(b);
  }
  for (Group& g : groups) certify_group(s, boxes, held, g);
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t a = 0; a < groups.size() && !joined; ++a)
      for (std::size_t b = a + 1; b < groups.size() && !joined; ++b) {
        if (!boxes_meet(groups[a].region, groups[b].region, configuration)) continue;
        groups[a].members.insert(groups[a].members.end(), groups[b].members.begin(),
                                 groups[b].members.end());
        groups.erase(groups.begin() + std::ptrdiff_t(b));
        certify_group(s, boxes, held, groups[a]);
        joined = true;
      }
  }
  return groups;
}

bool within(const std::vector<Interval>& sides, const std::vector<double>& p,
            const QuantityChart& chart) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    double v = p[k];
    if (chart.axes()[k].circle) v = sides[k].mid() + std::remainder(v - sides[k].mid(), kTurn);
    if (!sides[k].contains(v)) return false;
  }
  return true;
}

/// The solution's point on the axes: Newton's method from the box's centre, or the centre
/// itself when Newton's point leaves the box.
std::vector<double> point_in(const QuantityChart& chart, const QuadraticSystem& cspace,
                             const std::map<int, double>& pose, const Box& box) {
  const std::vector<Interval> sides = axes_over(chart, cspace, box);
  const QuantityVariables vars = quantity_variables(cspace);
  std::vector<double> centre;
  std::map<int, double> values = pose;
  for (const QuantityChart::Axis& a : chart.axes()) {
    const auto q = std::size_t(a.quantity);
    centre.push_back(a.angle ? std::atan2(box[std::size_t(vars.sine[q])].mid(),
                                          box[std::size_t(vars.cosine[q])].mid())
                             : box[std::size_t(vars.value[q])].mid());
    values[a.quantity] = centre.back();  // a hint: the one start of Newton's method
  }
  try {
    std::vector<double> p = complete_end(chart, cspace, values, "the pose");
    if (within(sides, p, chart)) return p;
  } catch (const std::invalid_argument&) {
    // Newton's method did not converge from the centre: keep the centre.
  }
  return centre;
}

/// Whether two points of the axes are within kSamePoint on every axis (turns wrapped).
bool same_point(const QuantityChart& chart, const std::vector<double>& a,
                const std::vector<double>& b) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = chart.axes()[k].circle ? std::remainder(a[k] - b[k], kTurn) : a[k] - b[k];
    if (std::abs(d) > kSamePoint) return false;
  }
  return true;
}

/// The box of the held system `s` over a little box of the axes around `p`: the C-space's
/// enclosure there, with the held variables' pinned sides.
Box box_around(const QuantityChart& chart, const QuadraticSystem& s, const std::vector<double>& p,
               const std::vector<int>& held) {
  std::vector<Interval> sides;
  for (const double v : p) {
    const double r = 1e-7 * (1 + std::abs(v));
    sides.push_back({v - r, v + r});
  }
  Box box;
  chart.cover(sides, box);
  for (const int v : held) box[std::size_t(v)] = s.initial_box[std::size_t(v)];
  propagate_definitions(s, box);
  return box;
}

/// solve_pose() on a chart too wide to search: Newton's points, each certified.
PoseSolutions newton_pose(const QuantityChart& chart, const QuadraticSystem& cspace,
                          const std::map<int, double>& pose, const PoseLayout& layout,
                          const SolverOptions& options, const std::vector<double>& start) {
  const QuadraticSystem s = held_pose(cspace, pose, layout.rotation);
  const std::vector<int> held = held_variables(cspace, pose, layout.rotation);
  std::mt19937_64 random(kNewtonSeed);
  std::vector<std::vector<double>> starts;
  if (!start.empty()) starts.push_back(start);
  for (int k = 0; k < kNewtonStarts; ++k) starts.push_back(random_axes(chart, random));
  // The starts are shared out among the threads, every options.threads-th one each; the
  // points are then taken in the starts' order, so any number of threads finds the same.
  std::vector<std::optional<std::vector<double>>> reached(starts.size());
  const std::size_t workers =
      std::clamp<std::size_t>(std::size_t(std::max(1, options.threads)), 1, starts.size());
  const auto work = [&](std::size_t first) {
    for (std::size_t k = first; k < starts.size(); k += workers) {
      if (options.stop != nullptr && options.stop->load()) return;
      std::map<int, double> values = pose;
      for (std::size_t a = 0; a < starts[k].size(); ++a)
        values[chart.axes()[a].quantity] = starts[k][a];
      try {
        reached[k] = complete_end(chart, cspace, values, "the pose");
      } catch (const std::invalid_argument&) {
        // Newton's method did not converge from this start.
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
  }
  std::vector<std::vector<double>> found;
  for (std::optional<std::vector<double>>& p : reached)
    if (p && std::none_of(found.begin(), found.end(),
                          [&](const std::vector<double>& f) { return same_point(chart, f, *p); }))
      found.push_back(std::move(*p));
  std::vector<Box> boxes;
  for (const std::vector<double>& p : found) boxes.push_back(box_around(chart, s, p, held));
  PoseSolutions out;
  out.reason = "a chart of " + std::to_string(chart.axes().size()) +
               " axes is not searched whole: these are the configurations Newton's method "
               "reached from " +
               std::to_string(starts.size()) + " starts, each certified";
  for (const Group& g : groups_of(s, boxes, held)) {
    // The certified region holds the solution, not always Newton's point: a later try of the
    // certificate narrows it around the solution. A point outside is moved in, or the
    // configuration is left uncertified, since a path from it would not start at the solution.
    std::vector<double> p = found[g.members.front()];
    const std::vector<Interval> sides = axes_over(chart, cspace, g.region);
    if (!within(sides, p, chart)) p = point_in(chart, cspace, pose, g.region);
    const bool inside = within(sides, p, chart);
    out.solutions.push_back({g.region, g.certified && inside, std::move(p)});
  }
  return out;
}

bool in_rotation(const std::optional<std::array<int, 9>>& rotation, int q) {
  return rotation && std::find(rotation->begin(), rotation->end(), q) != rotation->end();
}

/// The rows that hold a frame's rotation R to the pose's R* (held_pose): the three entries of
/// R*^T R - (R*^T R)^T, and trace(R*^T R) >= 1.
void hold_rotation(const QuadraticSystem& cspace, const std::map<int, double>& pose,
                   const std::array<int, 9>& rotation, QuadraticSystem& s) {
  const QuantityVariables vars = quantity_variables(cspace);
  auto variable = [&](int k, int j) {
    return vars.value[std::size_t(rotation[std::size_t(3 * k + j)])];
  };
  auto target = [&](int k, int j) { return pose.at(rotation[std::size_t(3 * k + j)]); };
  // (R*^T R)_ij - (R*^T R)_ji = sum_k R*_ki R_kj - R*_kj R_ki, for (i, j) = (1,0), (0,2), (2,1).
  for (const auto& [i, j] : {std::pair{1, 0}, std::pair{0, 2}, std::pair{2, 1}}) {
    LinearRow row;
    for (int k = 0; k < 3; ++k) {
      row.terms.push_back({variable(k, j), target(k, i)});
      row.terms.push_back({variable(k, i), -target(k, j)});
    }
    s.equations.push_back(std::move(row));
  }
  LinearRow trace;
  trace.rhs = 1.0;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) trace.terms.push_back({variable(k, i), target(k, i)});
  s.inequalities.push_back(std::move(trace));
}

}  // namespace

std::vector<int> held_variables(const QuadraticSystem& cspace, const std::map<int, double>& pose,
                                const std::optional<std::array<int, 9>>& rotation) {
  const QuantityVariables vars = quantity_variables(cspace);
  std::vector<int> held;
  for (const auto& [q, value] : pose)
    if (!in_rotation(rotation, q)) held.push_back(vars.value[std::size_t(q)]);
  std::sort(held.begin(), held.end());
  return held;
}

QuadraticSystem held_pose(const QuadraticSystem& cspace, const std::map<int, double>& pose,
                          const std::optional<std::array<int, 9>>& rotation) {
  QuadraticSystem s = cspace;
  s.kernels = nullptr;
  const QuantityVariables vars = quantity_variables(cspace);
  for (const auto& [q, value] : pose) {
    const int v = vars.value[std::size_t(q)];
    if (v < 0)
      throw std::invalid_argument("the pose quantity " + cspace.quantities[std::size_t(q)].name +
                                  " has no coordinate variable");
    if (in_rotation(rotation, q)) continue;
    s.quantities[std::size_t(q)].fixed = true;
    // A value outside the coordinate's range leaves the side empty: no configuration.
    s.initial_box[std::size_t(v)] =
        intersect({rounding::down(value), rounding::up(value)}, cspace.initial_box[std::size_t(v)]);
    // A defining row has coefficient 1 on its coordinate and a right-hand side of 0 (or a
    // constant offset), so the new right-hand side is the pose's value, exact or within an ulp:
    // the configurations found are of that one system, and so all of one pose.
    for (std::vector<LinearRow>* rows : {&s.equations, &s.inequalities})
      for (LinearRow& row : *rows) {
        for (const LinearTerm& t : row.terms)
          if (t.column == v) row.rhs -= t.coefficient * value;
        std::erase_if(row.terms, [&](const LinearTerm& t) { return t.column == v; });
      }
  }
  if (rotation) hold_rotation(cspace, pose, *rotation, s);
  propagate_definitions(s, s.initial_box);
  return s;
}

std::vector<double> random_axes(const QuantityChart& chart, std::mt19937_64& random) {
  std::vector<double> p;
  for (const QuantityChart::Axis& a : chart.axes()) {
    const double lo = a.circle ? -std::numbers::pi : a.cuts.front();
    const double hi = a.circle ? std::numbers::pi : a.cuts.back();
    p.push_back(std::uniform_real_distribution<double>(lo, hi)(random));
  }
  return p;
}

std::vector<Interval> axes_over(const QuantityChart& chart, const QuadraticSystem& cspace,
                                const Box& box) {
  const QuantityVariables vars = quantity_variables(cspace);
  std::vector<Interval> sides;
  for (const QuantityChart::Axis& a : chart.axes()) {
    const auto q = std::size_t(a.quantity);
    sides.push_back(
        a.angle ? atan2_enclosure(box[std::size_t(vars.cosine[q])], box[std::size_t(vars.sine[q])])
                : box[std::size_t(vars.value[q])]);
  }
  return sides;
}

PoseSolutions solve_pose(const QuantityChart& chart, const QuadraticSystem& cspace,
                         const std::map<int, double>& pose, const PoseLayout& layout,
                         const SolverOptions& options, const std::vector<double>& start) {
  if (chart.axes().size() > kMostSearchedAxes)
    return newton_pose(chart, cspace, pose, layout, options, start);
  const QuadraticSystem s = held_pose(cspace, pose, layout.rotation);
  const std::vector<int> held = held_variables(cspace, pose, layout.rotation);

  SolverOptions fine = options;
  fine.sigma = std::min(kSearchSigma, options.sigma);
  fine.threads = 1;
  fine.measured = MeasuredSides::configuration;
  fine.refine_certified = false;
  fine.certified_sigma = 0.0;
  fine.on_checkpoint = {};
  fine.start.clear();
  std::vector<Box> boxes;
  PoseSolutions out;
  out.search = solve(s, fine, [&](const Box& box) { boxes.push_back(box); });

  out.proven = out.search.complete;
  if (!out.search.complete) out.reason = "a limit stopped the search of the pose";
  for (const Group& g : groups_of(s, boxes, held)) {
    out.solutions.push_back({g.region, g.certified, point_in(chart, cspace, pose, g.region)});
    if (!g.certified && out.proven) {
      out.proven = false;
      out.reason = "a group of " + std::to_string(g.members.size()) +
                   " boxes is not proven one configuration (" + g.reason +
                   "): the pose may be near a singularity";
    }
  }
  return out;
}

}  // namespace singc::detail
