// The SET `path` (singc/path.hpp): the ends completed on the chart, the chart paved as for
// `aspects`, and the route between them through free boxes sharing faces (chart_routes.hpp).
#include <singc/path.hpp>

#include "sets/chart_routes.hpp"
#include "sets/path_ends.hpp"
#include "sets/quantity_chart.hpp"

#include <chrono>
#include <stdexcept>

namespace singc {

PathResult find_path(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                     const PathQuery& query, const SolverOptions& options,
                     const PhaseProgressCallback& on_progress) {
  const auto started = std::chrono::steady_clock::now();
  const std::optional<detail::QuantityChart> chart = detail::QuantityChart::of(cspace);
  if (!chart)
    throw std::invalid_argument(
        "path needs a C-space that is a graph over its free quantities (a serial arm's, a planar "
        "R-P-R platform's); this one has loops of another shape");
  PathResult out;
  for (const detail::QuantityChart::Axis& a : chart->axes()) out.measured.push_back(a.quantity);
  const std::vector<double> from = detail::complete_end(*chart, cspace, query.from, "--from");
  const std::vector<double> to = detail::complete_end(*chart, cspace, query.to, "--to");
  out.from = chart->quantities_at(from);
  out.to = chart->quantities_at(to);

  const detail::ChartRoutes routes(*chart, cspace, boundary, options, on_progress);
  out.paved_boxes = routes.tests();
  const auto finish = [&](PathOutcome outcome) {
    out.outcome = outcome;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
  };
  if (!routes.complete()) return finish(PathOutcome::incomplete);

  out.from_sign = routes.sign_at(from);
  out.to_sign = routes.sign_at(to);
  out.from_region = routes.region_of_leaf(routes.free_leaf(from, "--from"));
  out.to_region = routes.region_of_leaf(routes.free_leaf(to, "--to"));
  return finish(routes.route(from, to, query.clearance, out));
}

}  // namespace singc
