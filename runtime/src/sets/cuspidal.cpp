// The SETs `ik` and `cuspidal` (singc/cuspidal.hpp): the aspects paved once (chart_routes.hpp),
// each pose's configurations proven (pose_solutions.hpp) and located in them, and a witness's
// two configurations joined by a path through their aspect.
#include <singc/cuspidal.hpp>

#include "sets/chart_routes.hpp"
#include "sets/pose_solutions.hpp"
#include "sets/quantity_chart.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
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

std::vector<int> pose_quantities_of(const QuantityChart& chart, const QuadraticSystem& cspace) {
  std::vector<int> pose;
  for (std::size_t q = 0; q < cspace.quantities.size(); ++q) {
    const SystemQuantity& quantity = cspace.quantities[q];
    if (quantity.role != Role::output || quantity.fixed || chart.axis_of(int(q)) >= 0) continue;
    if (quantity.kind != QuantityKind::coordinate)
      throw std::invalid_argument("the output " + quantity.name +
                                  " is an angle: a pose is the tip's coordinates for now "
                                  "(output velocity(LINK.P))");
    pose.push_back(int(q));
  }
  if (pose.size() != chart.axes().size()) {
    std::vector<int> axes;
    for (const QuantityChart::Axis& a : chart.axes()) axes.push_back(a.quantity);
    throw std::invalid_argument(
        "a pose must fix the configuration to isolated points: the C-space moves over " +
        std::to_string(axes.size()) + " free quantities (" + names_of(cspace, axes) + ") and " +
        (pose.empty() ? std::string("has no output coordinates (output velocity(LINK.P))")
                      : "its output coordinates are " + std::to_string(pose.size()) + " (" +
                            names_of(cspace, pose) + ")"));
  }
  return pose;
}

/// The pose's solutions located in the aspects.
IkResult located(const detail::PoseSolutions& found, detail::ChartRoutes& routes,
                 const QuantityChart& chart, const QuadraticSystem& cspace) {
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
    std::vector<double> p;
    for (const QuantityChart::Axis& a : chart.axes()) {
      const double lo = a.circle ? -std::numbers::pi : a.cuts.front();
      const double hi = a.circle ? std::numbers::pi : a.cuts.back();
      p.push_back(std::uniform_real_distribution<double>(lo, hi)(random));
    }
    if (chart.on_cspace(p)) return p;
  }
  throw std::invalid_argument(
      "no configuration found in 10000 random draws of the free "
      "quantities: the joint limits leave almost none");
}

/// The pairs of solutions in one aspect, by index.
std::vector<std::pair<std::size_t, std::size_t>> shared_aspects(const IkResult& ik) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t a = 0; a < ik.solutions.size(); ++a)
    for (std::size_t b = a + 1; b < ik.solutions.size(); ++b)
      if (ik.solutions[a].aspect >= 0 && ik.solutions[a].aspect == ik.solutions[b].aspect)
        pairs.emplace_back(a, b);
  return pairs;
}

/// The path between two configurations of one aspect through its free leaves: false when an
/// end lies in none (located only by a finer paving, region_near), so no path is written.
bool witness_path(const IkSolution& a, const IkSolution& b, const QuantityChart& chart,
                  const detail::ChartRoutes& routes, PathResult& path) {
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
  try {
    path.outcome = routes.route(from, to, 0.0, path);
  } catch (const std::invalid_argument&) {
    path.outcome = PathOutcome::apart;
  }
  if (path.outcome == PathOutcome::found) return true;
  path = PathResult{};
  return false;
}

}  // namespace

std::vector<int> pose_quantities(const QuadraticSystem& cspace) {
  return pose_quantities_of(chart_of(cspace, "a pose"), cspace);
}

IkResult inverse_kinematics(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                            const std::map<int, double>& pose, const SolverOptions& options,
                            const PhaseProgressCallback& on_progress) {
  const auto started = std::chrono::steady_clock::now();
  const QuantityChart chart = chart_of(cspace, "ik");
  const std::vector<int> quantities = pose_quantities_of(chart, cspace);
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

  detail::ChartRoutes routes(chart, cspace, boundary, options, on_progress);
  IkResult out;
  out.paved_boxes = routes.tests();
  out.complete = routes.complete();
  if (out.complete) {
    const std::size_t paved = out.paved_boxes;
    out = located(detail::solve_pose(chart, cspace, pose, options), routes, chart, cspace);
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
  const std::vector<int> quantities = pose_quantities_of(chart, cspace);
  detail::ChartRoutes routes(chart, cspace, boundary, options, on_progress);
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
    const std::vector<double> drawn = chart.quantities_at(random_point(chart, random));
    std::map<int, double> pose;
    for (const int q : quantities) pose[q] = drawn[std::size_t(q)];
    const IkResult ik =
        located(detail::solve_pose(chart, cspace, pose, options), routes, chart, cspace);
    searched.add_counts(ik.search);
    if (on_progress && seconds_since(reported) >= options.progress_interval) {
      on_progress("poses " + std::to_string(k + 1) + " of " + std::to_string(query.poses), searched,
                  0);
      reported = std::chrono::steady_clock::now();
    }
    bool witness = false;
    for (const auto& pair : ik.proven ? shared_aspects(ik) : decltype(shared_aspects(ik)){})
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
    out.unproven += ik.proven ? 0 : 1;
  }
  out.seconds = seconds_since(started);
  out.path.seconds = out.seconds;
  return out;
}

}  // namespace singc
