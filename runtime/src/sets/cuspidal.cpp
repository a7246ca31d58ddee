// The SETs `ik` and `cuspidal` (singc/cuspidal.hpp): the aspects paved once (chart_routes.hpp),
// each pose's configurations proven (pose_solutions.hpp) and located in them, and a witness's
// two configurations joined by a path through their aspect; on a chart of too many axes to
// pave (a 6R arm's), joined by a segment proven free (free_segment.hpp) instead.
#include <singc/cuspidal.hpp>
#include <singc/result_writer.hpp>

#include "sets/chart_routes.hpp"
#include "sets/free_segment.hpp"
#include "sets/pose_solutions.hpp"
#include "sets/quantity_chart.hpp"
#include "system/eigen_dense.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

namespace singc {
namespace {

using detail::QuantityChart;

QuantityChart chart_of(const QuadraticSystem& cspace, const std::string& set) {
  std::optional<QuantityChart> chart = QuantityChart::of(cspace);
  if (!chart)
    throw std::invalid_argument(set +
                                " needs a C-space that is a graph over its free quantities (a "
                                "serial arm's); this one has loops of another shape");
  return std::move(*chart);
}

std::string names_of(const QuadraticSystem& s, const std::vector<int>& quantities) {
  std::string out;
  for (const int q : quantities)
    out += (out.empty() ? "" : ", ") + s.quantities[std::size_t(q)].name;
  return out;
}

const char* const kFrameEntries[] = {"r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"};
const char* const kFrameOrigin[] = {"x", "y", "z"};

/// The last link (in quantity order) whose whole frame is among the quantities, passive
/// coordinates that follow from the free ones (`singc --frames variables`): a serial arm's tool
/// is its last link.
std::optional<detail::PoseLayout> frame_pose(const QuantityChart& chart,
                                             const QuadraticSystem& cspace) {
  std::map<std::string, int> index;
  for (std::size_t q = 0; q < cspace.quantities.size(); ++q) {
    const SystemQuantity& quantity = cspace.quantities[q];
    if (quantity.kind == QuantityKind::coordinate && quantity.role == Role::passive &&
        !quantity.fixed && chart.axis_of(int(q)) < 0)
      index[quantity.name] = int(q);
  }
  std::optional<detail::PoseLayout> best;
  int last = -1;
  for (const auto& [name, q] : index) {
    if (name.size() < 5 || name.compare(name.size() - 4, 4, ".r11") != 0) continue;
    const std::string link = name.substr(0, name.size() - 4);
    detail::PoseLayout layout;
    std::array<int, 9> rotation{};
    bool whole = true;
    for (std::size_t e = 0; e < 9 && whole; ++e) {
      const auto found = index.find(link + "." + kFrameEntries[e]);
      whole = found != index.end();
      if (whole) rotation[e] = found->second, layout.quantities.push_back(found->second);
    }
    for (const char* axis : kFrameOrigin) {
      const auto found = index.find(link + "." + axis);
      whole = whole && found != index.end();
      if (whole) layout.quantities.push_back(found->second);
    }
    if (!whole) continue;
    std::sort(layout.quantities.begin(), layout.quantities.end());
    layout.rotation = rotation;
    if (layout.quantities.back() > last) last = layout.quantities.back(), best = std::move(layout);
  }
  return best;
}

detail::PoseLayout pose_layout_of(const QuantityChart& chart, const QuadraticSystem& cspace) {
  detail::PoseLayout layout;
  for (std::size_t q = 0; q < cspace.quantities.size(); ++q) {
    const SystemQuantity& quantity = cspace.quantities[q];
    if (quantity.role != Role::output || quantity.fixed || chart.axis_of(int(q)) >= 0) continue;
    if (quantity.kind != QuantityKind::coordinate)
      throw std::invalid_argument("the output " + quantity.name +
                                  " is an angle: a pose is the tip's coordinates (output "
                                  "velocity(LINK.P)) or its link's frame (output twist(LINK), "
                                  "singc --frames variables)");
    layout.quantities.push_back(int(q));
  }
  std::vector<int> axes;
  for (const QuantityChart::Axis& a : chart.axes()) axes.push_back(a.quantity);
  const std::string moves = "the C-space moves over " + std::to_string(axes.size()) +
                            " free quantities (" + names_of(cspace, axes) + ")";
  if (layout.quantities.empty()) {
    if (std::optional<detail::PoseLayout> frame = frame_pose(chart, cspace)) {
      if (axes.size() != 6)
        throw std::invalid_argument("a pose must fix the configuration to isolated points: " +
                                    moves + " and a link's frame fixes 6");
      return std::move(*frame);
    }
    throw std::invalid_argument(
        "a pose must fix the configuration to isolated points: " + moves +
        " and has no output coordinates (output velocity(LINK.P)) and no link frame (output "
        "twist(LINK) with singc --frames variables)");
  }
  if (layout.quantities.size() != axes.size())
    throw std::invalid_argument("a pose must fix the configuration to isolated points: " + moves +
                                " and its output coordinates are " +
                                std::to_string(layout.quantities.size()) + " (" +
                                names_of(cspace, layout.quantities) + ")");
  return layout;
}

/// Throws when a frame pose's rotation entries are not a rotation (to 1e-6): R^T R = I and
/// det R = 1.
void check_rotation(const detail::PoseLayout& layout, const QuadraticSystem& cspace,
                    const std::map<int, double>& pose) {
  if (!layout.rotation) return;
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = pose.at((*layout.rotation)[std::size_t(3 * i + j)]);
  const double worst = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = r.determinant();
  const std::string link = cspace.quantities[std::size_t((*layout.rotation)[0])].name;
  if (worst > 1e-6 || det < 0)
    throw std::invalid_argument("the pose's " + link.substr(0, link.size() - 4) +
                                ".r11 ... r33 are not a rotation (R^T R differs from I by " +
                                std::to_string(worst) + ", det R = " + std::to_string(det) + ")");
}

/// How configurations are located: in the aspects paved at options.sigma (routes), or, on a
/// chart too wide to search (detail::kMostSearchedAxes), by the sign of det M over their boxes
/// alone (tester): a 6R arm's six axes at sigma 0.5 would be 13^6 boxes.
struct Locator {
  std::optional<detail::ChartRoutes> routes;
  std::optional<detail::BoundaryOverChart> tester;

  Locator(const QuantityChart& chart, const QuadraticSystem& cspace,
          const QuadraticSystem& boundary, const SolverOptions& options,
          const PhaseProgressCallback& on_progress) {
    if (chart.axes().size() <= detail::kMostSearchedAxes)
      routes.emplace(chart, cspace, boundary, options, on_progress);
    else
      tester.emplace(chart, cspace, boundary, options);
  }
  bool paved() const { return routes.has_value(); }
  std::size_t tests() const { return routes ? routes->tests() : 0; }
  bool complete() const { return routes ? routes->complete() : true; }
  int region_near(const std::vector<Interval>& sides) {
    return routes ? routes->region_near(sides) : -1;
  }
  int sign_over(const std::vector<Interval>& sides) const {
    return routes ? routes->sign_over(sides) : tester->determinant_sign(sides);
  }
};

/// The pose's solutions located in the aspects.
IkResult located(const detail::PoseSolutions& found, Locator& routes, const QuantityChart& chart,
                 const QuadraticSystem& cspace) {
  IkResult out;
  out.proven = found.proven;
  out.reason = found.reason;
  out.search = found.search;
  for (const detail::PoseSolution& p : found.solutions) {
    IkSolution s;
    s.configuration = chart.quantities_at(p.axes);
    s.box = p.box;
    s.certified = p.certified;
    const std::vector<Interval> sides = detail::axes_over(chart, cspace, p.box);
    s.aspect = p.certified ? routes.region_near(sides) : -1;
    s.sign = routes.sign_over(sides);
    out.solutions.push_back(std::move(s));
  }
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A point of the axes drawn uniformly in their ranges, on the C-space.
std::vector<double> random_point(const QuantityChart& chart, std::mt19937_64& random) {
  for (int attempt = 0; attempt < 10000; ++attempt) {
    std::vector<double> p = detail::random_axes(chart, random);
    if (chart.on_cspace(p)) return p;
  }
  throw std::invalid_argument(
      "no configuration found in 10000 random draws of the free "
      "quantities: the joint limits leave almost none");
}

/// The pairs of solutions that may share an aspect, by index: in one aspect of the paving, or
/// without one, both certified with one proven sign of det M.
std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs(const IkResult& ik, bool paved) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t a = 0; a < ik.solutions.size(); ++a)
    for (std::size_t b = a + 1; b < ik.solutions.size(); ++b) {
      const IkSolution &p = ik.solutions[a], &q = ik.solutions[b];
      const bool shared = paved ? p.aspect >= 0 && p.aspect == q.aspect
                                : p.certified && q.certified && p.sign != 0 && p.sign == q.sign;
      if (shared) pairs.emplace_back(a, b);
    }
  return pairs;
}

/// The path of a segment proven free, its waypoints completed to every quantity.
void segment_path(const detail::FreeSegment& segment, const QuantityChart& chart,
                  PathResult& path) {
  for (const std::vector<double>& w : segment.waypoints) {
    if (!path.waypoints.empty()) {
      const std::vector<double>& last = path.waypoints.back();
      double step = 0.0;
      for (std::size_t k = 0; k < w.size(); ++k) {
        const double d = w[k] - last[std::size_t(chart.axes()[k].quantity)];
        step += d * d;
      }
      path.length += std::sqrt(step);
    }
    std::vector<double> q = chart.quantities_at(w);
    for (std::size_t k = 0; k < w.size(); ++k) q[std::size_t(chart.axes()[k].quantity)] = w[k];
    path.waypoints.push_back(std::move(q));
  }
  path.boxes_crossed = segment.boxes;
}

/// The path between two configurations of one aspect: through the aspect's free leaves, false
/// when an end lies in none (located only by a finer paving, region_near), so no path is
/// written; without a paving, a segment proven free, false when none is.
bool witness_path(const IkSolution& a, const IkSolution& b, const QuantityChart& chart,
                  const Locator& locator, PathResult& path) {
  std::vector<double> from, to;
  for (const QuantityChart::Axis& axis : chart.axes()) {
    from.push_back(a.configuration[std::size_t(axis.quantity)]);
    to.push_back(b.configuration[std::size_t(axis.quantity)]);
    path.measured.push_back(axis.quantity);
  }
  path.from = a.configuration;
  path.to = b.configuration;
  path.from_region = path.to_region = a.aspect;
  path.from_sign = a.sign;
  path.to_sign = b.sign;
  if (!locator.paved()) {
    const std::optional<detail::FreeSegment> segment =
        detail::free_segment(*locator.tester, chart, from, to, a.sign);
    if (segment) {
      segment_path(*segment, chart, path);
      path.outcome = PathOutcome::found;
      return true;
    }
    path = PathResult{};
    return false;
  }
  try {
    path.outcome = locator.routes->route(from, to, 0.0, path);
  } catch (const std::invalid_argument&) {
    path.outcome = PathOutcome::apart;
  }
  if (path.outcome == PathOutcome::found) return true;
  path = PathResult{};
  return false;
}

}  // namespace

std::vector<int> pose_quantities(const QuadraticSystem& cspace) {
  return pose_layout_of(chart_of(cspace, "a pose"), cspace).quantities;
}

IkResult inverse_kinematics(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                            const std::map<int, double>& pose, const SolverOptions& options,
                            const PhaseProgressCallback& on_progress) {
  const auto started = std::chrono::steady_clock::now();
  const QuantityChart chart = chart_of(cspace, "ik");
  const detail::PoseLayout layout = pose_layout_of(chart, cspace);
  const std::vector<int>& quantities = layout.quantities;
  for (const auto& [q, value] : pose)
    if (std::find(quantities.begin(), quantities.end(), q) == quantities.end())
      throw std::invalid_argument(
          cspace.quantities[std::size_t(q)].name +
          " is not a pose quantity (the pose: " + names_of(cspace, quantities) + ")");
  for (const int q : quantities)
    if (pose.count(q) == 0)
      throw std::invalid_argument("the pose needs a value of each of " +
                                  names_of(cspace, quantities) + "; " +
                                  cspace.quantities[std::size_t(q)].name + " is missing");
  check_rotation(layout, cspace, pose);

  Locator routes(chart, cspace, boundary, options, on_progress);
  IkResult out;
  out.paved_boxes = routes.tests();
  out.complete = routes.complete();
  if (out.complete) {
    const std::size_t paved = out.paved_boxes;
    out = located(detail::solve_pose(chart, cspace, pose, layout, options), routes, chart, cspace);
    out.paved_boxes = paved;
  }
  out.seconds = seconds_since(started);
  return out;
}

CuspidalResult find_cuspidal(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                             const CuspidalQuery& query, const SolverOptions& options,
                             const PhaseProgressCallback& on_progress) {
  const auto started = std::chrono::steady_clock::now();
  const QuantityChart chart = chart_of(cspace, "cuspidal");
  const detail::PoseLayout layout = pose_layout_of(chart, cspace);
  const std::vector<int>& quantities = layout.quantities;
  Locator routes(chart, cspace, boundary, options, on_progress);
  CuspidalResult out;
  out.paved_boxes = routes.tests();
  out.complete = routes.complete();
  std::mt19937_64 random(query.seed);
  SolverStats searched;
  auto reported = std::chrono::steady_clock::now();
  for (std::size_t k = 0; out.complete && k < query.poses; ++k) {
    // One deadline for the whole run: each pose's search starts its own clock.
    const bool late = options.time_limit > 0 && seconds_since(started) > options.time_limit;
    if (late || (options.stop != nullptr && options.stop->load())) {
      out.complete = false;
      break;
    }
    const std::vector<double> axes = random_point(chart, random);
    const std::vector<double> drawn = chart.quantities_at(axes);
    std::map<int, double> pose;
    for (const int q : quantities) pose[q] = drawn[std::size_t(q)];
    const IkResult ik = located(detail::solve_pose(chart, cspace, pose, layout, options, axes),
                                routes, chart, cspace);
    searched.add_counts(ik.search);
    if (on_progress && seconds_since(reported) >= options.progress_interval) {
      on_progress("poses " + std::to_string(k + 1) + " of " + std::to_string(query.poses), searched,
                  0);
      reported = std::chrono::steady_clock::now();
    }
    bool witness = false;
    // Without a paving the configurations are Newton's, never proven all; two certified ones
    // joined by a free segment are a witness all the same.
    const bool usable = ik.proven || !routes.paved();
    const auto pairs = usable ? candidate_pairs(ik, routes.paved())
                              : std::vector<std::pair<std::size_t, std::size_t>>{};
    for (const auto& pair : pairs)
      witness = witness || witness_path(ik.solutions[pair.first], ik.solutions[pair.second], chart,
                                        routes, out.path);
    if (witness) {
      out.path.paved_boxes = out.paved_boxes;
      out.cuspidal = true;
      out.pose = pose;
      out.configurations = {out.path.from, out.path.to};
      out.aspect = out.path.from_region;
      break;
    }
    PoseTried tried{pose, {}, {}, ik.proven};
    for (const IkSolution& s : ik.solutions) {
      tried.configurations.push_back(s.configuration);
      tried.aspects.push_back(s.aspect);
    }
    out.tried.push_back(std::move(tried));
    const bool all_certified = std::all_of(ik.solutions.begin(), ik.solutions.end(),
                                           [](const IkSolution& x) { return x.certified; });
    out.unproven += (routes.paved() ? ik.proven : all_certified) ? 0 : 1;
  }
  out.seconds = seconds_since(started);
  out.path.seconds = out.seconds;
  return out;
}

CuspPoints find_cusp_points(const QuadraticSystem& cusp, const SolverOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const ResultColumns columns(cusp, false);
  CuspPoints out;
  out.complete = solve(cusp, options, [&](const Box& box) {
                   out.boxes.push_back(columns.intervals(box));
                 }).complete;
  // The threads find the boxes in any order.
  std::sort(out.boxes.begin(), out.boxes.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(
        a.begin(), a.end(), b.begin(), b.end(),
        [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
  });
  out.seconds = seconds_since(started);
  return out;
}

}  // namespace singc
