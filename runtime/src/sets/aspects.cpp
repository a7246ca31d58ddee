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
#include "sets/chart_paving.hpp"
#include "sets/charted_regions.hpp"
#include "sets/kernel_matrix.hpp"
#include "sets/quantity_chart.hpp"

#include <mutex>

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

/// The test of a box of the chart's axes: the boundary system's box over it, its kernel
/// matrix's rank proven full, or (a boundary of another shape) the membership test at sigma.
class ChartTester {
 public:
  ChartTester(const detail::QuantityChart& chart, const QuadraticSystem& cspace,
              const QuadraticSystem& boundary, const SolverOptions& options)
      : chart_(chart),
        cspace_(cspace),
        boundary_(boundary),
        kernel_(detail::KernelMatrix::of(boundary)),
        test_options_(membership_test_options(options)),
        cspace_configuration_(cspace.configuration_variables()),
        boundary_configuration_(boundary.configuration_variables()) {
    if (kernel_) kernel_->move_with(kernel_axes(), fixed_variables());
  }

  detail::ChartVerdict operator()(const std::vector<Interval>& sides, bool finest) {
    Box box;
    if (!chart_.enclose(sides, box)) return detail::ChartVerdict::outside;
    Box walls = walls_over(box);
    // Interval evaluation alone proves many boxes free (a system without solutions, 0 = 1).
    if (!propagate_definitions(boundary_, walls) || !interval_prune(boundary_, walls))
      return detail::ChartVerdict::free;
    if (kernel_) {
      std::vector<double> radius;
      std::vector<Interval> middle;
      for (const Interval& side : sides) {
        middle.emplace_back(side.mid());
        radius.push_back(rounding::up(std::max(side.hi - side.mid(), side.mid() - side.lo)));
      }
      const std::optional<Box> centre = boundary_box(middle);
      const bool regular = centre ? kernel_->full_rank_over(walls, &*centre, &radius)
                                  : kernel_->full_rank_over(walls);
      return regular ? detail::ChartVerdict::free : detail::ChartVerdict::undecided;
    }
    if (!finest) return detail::ChartVerdict::undecided;
    SolverStats work;
    const bool meets =
        has_solution_within(boundary_, project_configuration(cspace_, box), test_options_, work);
    const std::lock_guard lock(mutex_);
    tests_.add_counts(work);
    ++tests_run_;
    return meets ? detail::ChartVerdict::undecided : detail::ChartVerdict::free;
  }

  /// The configuration sides over a box of the axes (a leaf's, for the results).
  Box configuration(const std::vector<Interval>& sides) const {
    Box box;
    chart_.enclose(sides, box);
    return project_configuration(cspace_, box);
  }

  const SolverStats& tests() const { return tests_; }
  std::size_t tests_run() const { return tests_run_; }

 private:
  /// The boundary system's box with the configuration sides of a C-space box.
  Box walls_over(const Box& box) const {
    Box walls = boundary_.initial_box;
    for (std::size_t i = 0; i < cspace_configuration_.size(); ++i) {
      Interval& side = walls[std::size_t(boundary_configuration_[i])];
      side = intersect(side, box[std::size_t(cspace_configuration_[i])]);
    }
    return walls;
  }

  /// The boundary system's box over `sides` of the axes, its definitions propagated.
  std::optional<Box> boundary_box(const std::vector<Interval>& sides) const {
    Box box;
    if (!chart_.enclose(sides, box)) return std::nullopt;
    Box walls = walls_over(box);
    if (!propagate_definitions(boundary_, walls)) return std::nullopt;
    return walls;
  }

  /// The chart's axes as boundary variables.
  std::vector<detail::KernelMatrix::Axis> kernel_axes() const {
    std::vector<detail::KernelMatrix::Axis> axes(chart_.axes().size());
    for (std::size_t a = 0; a < axes.size(); ++a)
      for (std::size_t v = 0; v < boundary_.variables.size(); ++v) {
        const SystemVariable& var = boundary_.variables[v];
        if (var.quantity != chart_.axes()[a].quantity) continue;
        if (var.kind == VariableKind::cosine) axes[a].cosine = int(v);
        if (var.kind == VariableKind::sine) axes[a].sine = int(v);
        if (var.kind == VariableKind::coordinate) axes[a].value = int(v);
      }
    return axes;
  }

  /// Which boundary variables are a fixed quantity's, constant over the chart.
  std::vector<bool> fixed_variables() const {
    std::vector<bool> fixed(boundary_.variables.size(), false);
    for (std::size_t v = 0; v < fixed.size(); ++v) {
      const SystemVariable& var = boundary_.variables[v];
      fixed[v] = is_configuration(var.kind) && var.quantity >= 0 &&
                 boundary_.quantities[std::size_t(var.quantity)].fixed;
    }
    return fixed;
  }

  const detail::QuantityChart& chart_;
  const QuadraticSystem& cspace_;
  const QuadraticSystem& boundary_;
  std::optional<detail::KernelMatrix> kernel_;
  const SolverOptions test_options_;
  const std::vector<int> cspace_configuration_, boundary_configuration_;
  std::mutex mutex_;  // the membership tests' counts, from the paving's workers
  SolverStats tests_;
  std::size_t tests_run_ = 0;
};

AspectStats chart_aspects(const detail::QuantityChart& chart, const QuadraticSystem& cspace,
                          const QuadraticSystem& boundary, const SolverOptions& options,
                          const std::function<void(const AspectBox&)>& on_box,
                          const PhaseProgressCallback& on_progress) {
  const Clock::time_point started = Clock::now();
  ChartTester tester(chart, cspace, boundary, options);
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
    on_box({tester.configuration(leaf.sides), leaf.status, leaf.region});
  }
  stats.seconds = seconds_since(started);
  return stats;
}

/// Numbers the regions of the free boxes (charted_regions.hpp): a free box without a chart
/// becomes `unjoined`, in no region.
void join_regions(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                  const std::vector<Box>& full, const std::vector<Box>& walls,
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
  const Solved space = solve_configurations(cspace, options, on_progress);
  const Solved walls = solve_configurations(boundary, options, on_progress);
  stats.cspace = space.stats;
  stats.boundary = walls.stats;
  stats.complete = space.stats.complete && walls.stats.complete;

  std::vector<AspectBox> boxes;
  for (const Box& box : space.boxes) boxes.push_back({box, AspectStatus::untested, -1});
  // Without every boundary box, meeting none proves nothing: the boxes stay untested.
  if (walls.stats.complete) {
    std::vector<std::size_t> near;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      if (detail::meets_any(walls.boxes, boxes[b].configuration))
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
  join_regions(cspace, boundary, space.full, walls.boxes, options, boxes, stats);
  for (const AspectBox& box : boxes) {
    if (box.status == AspectStatus::free || box.status == AspectStatus::unjoined)
      ++stats.free_boxes;
    on_box(box);
  }
  stats.seconds = seconds_since(started);
  return stats;
}

}  // namespace singc
