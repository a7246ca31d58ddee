// The SET `aspects` (singc/aspects.hpp): the C-space and the boundary set searched, each
// C-space box near the boundary tested, the free boxes joined into connected regions.
#include <singc/aspects.hpp>
#include <singc/components.hpp>
#include <singc/result_writer.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "search/parallel_each.hpp"

namespace singc {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The configuration projections of a system's solution boxes, with the search's statistics.
struct Solved {
  std::vector<Box> boxes;
  SolverStats stats;
};

Solved solve_configurations(const QuadraticSystem& system, const SolverOptions& options,
                            const PhaseProgressCallback& on_progress) {
  Solved out;
  ProgressCallback progress;
  if (on_progress) {
    progress = [&](const SolverStats& so_far, std::size_t open) {
      on_progress(system.set, so_far, open);
    };
  }
  out.stats = solve(
      system, options,
      [&](const Box& box) { out.boxes.push_back(project_configuration(system, box)); }, progress);
  // Threads return boxes in any order; sorted, the output and the numbering do not depend on it.
  std::sort(out.boxes.begin(), out.boxes.end(), side_by_side_less);
  return out;
}

bool overlaps(const Box& a, const Box& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].hi < b[i].lo || b[i].hi < a[i].lo) return false;
  return true;
}

/// Whether `box` shares a point with one of `walls` (sorted side by side, so by side 0's lower
/// end): only walls whose side 0 starts within `widest` below the box's can reach it (the
/// window widened against the rounding of hi - lo).
bool meets_any(const std::vector<Box>& walls, double widest, const Box& box) {
  if (box.empty()) return !walls.empty();
  const double low = box[0].lo - widest -
                     4.0 * std::numeric_limits<double>::epsilon() * (std::abs(box[0].lo) + widest);
  const auto first = std::lower_bound(walls.begin(), walls.end(), low,
                                      [](const Box& w, double v) { return w[0].lo < v; });
  for (auto it = first; it != walls.end() && (*it)[0].lo <= box[0].hi; ++it)
    if (overlaps(*it, box)) return true;
  return false;
}

/// Numbers the connected components of the free boxes over their quantity sides.
void number_aspects(const QuadraticSystem& cspace, double sigma, std::vector<AspectBox>& boxes) {
  const ResultColumns columns(configuration_system(cspace), false);
  std::vector<bool> angle;
  for (std::size_t k = 0; k < columns.quantity_columns(); ++k)
    angle.push_back(cspace.quantities[k].kind == QuantityKind::angle);
  std::vector<std::vector<Interval>> sides;
  std::vector<std::size_t> free;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    if (boxes[b].status != AspectStatus::free) continue;
    std::vector<Interval> quantity = columns.intervals(boxes[b].configuration);
    quantity.resize(angle.size());
    sides.push_back(std::move(quantity));
    free.push_back(b);
  }
  const std::vector<int> id = connected_components(sides, angle, component_tolerance(sigma));
  for (std::size_t f = 0; f < free.size(); ++f) boxes[free[f]].aspect = id[f];
}

}  // namespace

std::string aspect_type(AspectStatus status, const std::string& boundary) {
  switch (status) {
    case AspectStatus::free:
      return "aspect";
    case AspectStatus::boundary:
      return boundary;
    case AspectStatus::untested:
      break;
  }
  return "cspace";
}

SolverStats AspectStats::total() const {
  SolverStats sum;
  for (const SolverStats* part : {&cspace, &boundary, &tests}) sum.add_counts(*part);
  sum.solution_boxes = cspace.solution_boxes;
  sum.explored = ExploredShare::mean_of({cspace.explored, boundary.explored, tests.explored});
  sum.seconds = seconds;
  sum.complete = complete;
  return sum;
}

AspectStats aspects(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                    const SolverOptions& options,
                    const std::function<void(const AspectBox&)>& on_box,
                    const PhaseProgressCallback& on_progress) {
  if (!same_configuration(cspace, boundary))
    throw std::invalid_argument("the configuration variables of system '" + boundary.set +
                                "' differ from those of '" + cspace.set + "'");
  const Clock::time_point started = Clock::now();
  AspectStats stats;
  const Solved space = solve_configurations(cspace, options, on_progress);
  const Solved walls = solve_configurations(boundary, options, on_progress);
  stats.cspace = space.stats;
  stats.boundary = walls.stats;
  stats.complete = space.stats.complete && walls.stats.complete;

  std::vector<AspectBox> boxes;
  for (const Box& box : space.boxes) boxes.push_back({box, AspectStatus::untested, -1});
  // Without every boundary box, meeting none proves nothing: the boxes stay untested.
  if (walls.stats.complete) {
    double widest = 0.0;
    for (const Box& w : walls.boxes)
      if (!w.empty()) widest = std::max(widest, w[0].width());
    std::vector<std::size_t> near;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      if (meets_any(walls.boxes, widest, boxes[b].configuration))
        near.push_back(b);
      else
        boxes[b].status = AspectStatus::free;
    }
    const SolverOptions test = membership_test_options(options);
    const std::size_t workers = detail::worker_count(near.size(), options.threads);
    std::vector<SolverStats> work(workers);
    detail::SharedProgress shared(on_progress, options.progress_interval, "testing", near.size());
    const std::vector<char> done = detail::for_each_task(
        near.size(), options.threads, options.stop, [&](std::size_t k, std::size_t w) {
          const ProgressCallback progress = shared.for_task(k);
          AspectBox& box = boxes[near[k]];
          const bool meets =
              has_solution_within(boundary, box.configuration, test, work[w], progress);
          if (!work[w].complete) return false;
          box.status = meets ? AspectStatus::boundary : AspectStatus::free;
          return true;
        });
    for (const SolverStats& w : work) stats.tests.add_counts(w);
    stats.tests_run = std::size_t(std::count(done.begin(), done.end(), true));
    stats.tests.explored = ExploredShare::of_tasks(stats.tests_run, near.size());
    stats.complete = stats.complete && stats.tests_run == near.size();
  }
  number_aspects(cspace, options.sigma, boxes);
  for (const AspectBox& box : boxes) {
    if (box.status == AspectStatus::free) ++stats.free_boxes;
    stats.aspects = std::max(stats.aspects, std::size_t(box.aspect + 1));
    on_box(box);
  }
  stats.seconds = seconds_since(started);
  return stats;
}

}  // namespace singc
