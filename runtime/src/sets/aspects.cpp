// The SET `aspects` (singc/aspects.hpp): on a chart (a serial arm's C-space) the adaptive
// paving of its free quantities; otherwise the C-space and the boundary set searched, each
// C-space box near the boundary tested, the free boxes charted and joined into regions.
#include <singc/aspects.hpp>
#include <singc/components.hpp>
#include <singc/result_writer.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "search/parallel_each.hpp"
#include "sets/boundary_over_chart.hpp"
#include "sets/chart_paving.hpp"
#include "sets/charted_regions.hpp"
#include "sets/kernel_matrix.hpp"
#include "sets/quantity_chart.hpp"

namespace singc {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The configuration projections of a system's solution boxes, with the search's statistics.
struct Solved {
  std::vector<Box> boxes;
  std::vector<Box> full;  ///< the boxes themselves, in the same order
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
  std::vector<std::pair<Box, Box>> found;
  out.stats = solve(
      system, options,
      [&](const Box& box) { found.emplace_back(project_configuration(system, box), box); },
      progress);
  // Threads return boxes in any order; sorted, the output and the numbering do not depend on it.
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return side_by_side_less(a.first, b.first); });
  for (auto& [configuration, box] : found) {
    out.boxes.push_back(std::move(configuration));
    out.full.push_back(std::move(box));
  }
  return out;
}

AspectStats chart_aspects(const detail::QuantityChart& chart, const QuadraticSystem& cspace,
                          const QuadraticSystem& boundary, const SolverOptions& options,
                          const std::function<void(const AspectBox&)>& on_box,
                          const PhaseProgressCallback& on_progress) {
  const Clock::time_point started = Clock::now();
  detail::BoundaryOverChart tester(chart, cspace, boundary, options);
  const detail::ChartPaving paving = detail::pave_chart(
      chart, [&](const std::vector<Interval>& sides, bool finest) { return tester(sides, finest); },
      options, on_progress);
  AspectStats stats;
  stats.paved_boxes = paving.tests;
  stats.cspace.boxes_processed = paving.tests;
  stats.cspace.solution_boxes = paving.leaves.size();
  stats.cspace.explored = paving.explored;
  stats.cspace.complete = paving.complete;
  stats.boundary.explored = ExploredShare::of_fraction(1.0);
  stats.tests = tester.tests();
  stats.tests_run = tester.tests_run();
  stats.tests.explored = ExploredShare::of_fraction(1.0);
  stats.complete = paving.complete;
  stats.aspects = paving.regions;
  for (const detail::ChartLeaf& leaf : paving.leaves) {
    if (leaf.status == AspectStatus::free) ++stats.free_boxes, ++stats.charted;
    if (leaf.status == AspectStatus::unjoined) ++stats.free_boxes;
    on_box({tester.configuration(leaf.sides), leaf.status, leaf.region});
  }
  stats.seconds = seconds_since(started);
  return stats;
}

/// Numbers the regions of the free boxes (charted_regions.hpp): a free box without a chart
/// becomes `unjoined`, in no region.
void join_regions(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                  const std::vector<Box>& full, const detail::Walls& walls,
                  const SolverOptions& options, std::vector<AspectBox>& boxes, AspectStats& stats) {
  std::vector<std::size_t> free;
  std::vector<Box> free_boxes;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    if (boxes[b].status != AspectStatus::free) continue;
    free.push_back(b);
    free_boxes.push_back(full[b]);
  }
  const std::optional<detail::KernelMatrix> kernel = detail::KernelMatrix::of(boundary);
  const detail::FreeRegions regions =
      detail::join_free_boxes(cspace, boundary, free_boxes, walls, kernel ? &*kernel : nullptr,
                              options, component_tolerance(options.sigma));
  for (std::size_t f = 0; f < free.size(); ++f) {
    AspectBox& box = boxes[free[f]];
    box.aspect = regions.region[f];
    if (box.aspect < 0) box.status = AspectStatus::unjoined;
  }
  stats.tests.add_counts(regions.tests);
  stats.aspects = regions.regions;
  stats.charted = regions.charted;
  stats.may_join = regions.may_join;
  stats.complete = stats.complete && regions.complete;
}

}  // namespace

std::string aspect_type(AspectStatus status, const std::string& boundary) {
  switch (status) {
    case AspectStatus::free:
      return "aspect";
    case AspectStatus::boundary:
      return boundary;
    case AspectStatus::unjoined:
      return "free";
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
  if (const std::optional<detail::QuantityChart> chart = detail::QuantityChart::of(cspace))
    return chart_aspects(*chart, cspace, boundary, options, on_box, on_progress);
  const Clock::time_point started = Clock::now();
  AspectStats stats;
  // The boxes, the tests and the regions are made by the plain search, without the refinement
  // and the propagation: over the refinement's pieces fewer joins are proven (the 3-slider at
  // sigma 0.02: 24 regions in 14 groups instead of 16 in 8, one per arc; with sides left
  // unshrunk below sigma, 22 groups); with the propagation
  // two free boxes of the crank-rocker at sigma 0.05 are left without a chart, and the
  // 3-slider's free boxes beside its crossings (proven free, 2.5e-13 from them) let the
  // "may be one" hints join regions of two arcs.
  SolverOptions plain = options;
  plain.refine_certified = false;
  plain.propagation = false;
  plain.shrink_every_side = true;
  const Solved space = solve_configurations(cspace, plain, on_progress);
  const Solved walls = solve_configurations(boundary, plain, on_progress);
  stats.cspace = space.stats;
  stats.boundary = walls.stats;
  stats.complete = space.stats.complete && walls.stats.complete;

  std::vector<AspectBox> boxes;
  for (const Box& box : space.boxes) boxes.push_back({box, AspectStatus::untested, -1});
  const detail::Walls boundary_boxes(walls.boxes);
  // Without every boundary box, meeting none proves nothing: the boxes stay untested.
  if (walls.stats.complete) {
    std::vector<std::size_t> near;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      if (boundary_boxes.meet(boxes[b].configuration))
        near.push_back(b);
      else
        boxes[b].status = AspectStatus::free;
    }
    const SolverOptions test = membership_test_options(plain);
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
  join_regions(cspace, boundary, space.full, boundary_boxes, plain, boxes, stats);
  for (const AspectBox& box : boxes) {
    if (box.status == AspectStatus::free || box.status == AspectStatus::unjoined)
      ++stats.free_boxes;
    on_box(box);
  }
  stats.seconds = seconds_since(started);
  return stats;
}

}  // namespace singc
