// shrink() and solve(): the branch-and-prune loop over an explicit depth-first stack.
#include <singc/solver.hpp>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace singc {

std::optional<Box> shrink(const QuadraticSystem& system, Box box, const SolverOptions& options,
                          SolverStats& stats) {
  if (!interval_prune(system, box)) return std::nullopt;
  const std::vector<int> primary = system.primary_variables();
  double width = max_primary_width(box, primary);
  for (int pass = 0; pass < options.max_shrink_passes; ++pass) {
    if (!lp_shrink_pass(system, box, stats) || !interval_prune(system, box)) return std::nullopt;
    const double next = max_primary_width(box, primary);
    const bool significant = next < width && next <= options.rho * width;
    width = next;
    if (!significant) break;
  }
  return box;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Splits `box` at the midpoint of side `side` into `lower` (kept in box) and the returned half.
Box bisect(Box& box, int side, const QuadraticSystem& system) {
  Interval& s = box[static_cast<std::size_t>(side)];
  if (!std::isfinite(s.lo) || !std::isfinite(s.hi)) {
    throw std::runtime_error("cannot split the unbounded side of variable '" +
                             system.variables[static_cast<std::size_t>(side)].name + "'");
  }
  Box upper = box;
  const double mid = s.mid();
  s.hi = mid;
  upper[static_cast<std::size_t>(side)].lo = mid;
  return upper;
}

}  // namespace

SolverStats solve(const QuadraticSystem& system, const SolverOptions& options,
                  const SolutionCallback& on_solution, const ProgressCallback& on_progress) {
  const Clock::time_point start = Clock::now();
  Clock::time_point last_progress = start;
  const std::vector<int> primary = system.primary_variables();
  SolverStats stats;
  // Depth-first: the stack holds at most one pending sibling per level of splitting.
  std::vector<Box> stack{system.initial_box};
  while (!stack.empty()) {
    std::optional<Box> box = shrink(system, std::move(stack.back()), options, stats);
    stack.pop_back();
    ++stats.boxes_processed;
    if (!box) {
      ++stats.empty_boxes;
    } else if (const int side = largest_primary_side(*box, primary);
               side < 0 || (*box)[static_cast<std::size_t>(side)].width() < options.sigma) {
      ++stats.solution_boxes;
      on_solution(*box);
    } else {
      Box upper = bisect(*box, side, system);
      stack.push_back(std::move(upper));
      stack.push_back(std::move(*box));  // the lower half is processed first
      ++stats.splits;
    }
    if (on_progress && seconds_since(last_progress) >= options.progress_interval) {
      last_progress = Clock::now();
      stats.seconds = seconds_since(start);
      on_progress(stats, stack.size());
    }
  }
  stats.seconds = seconds_since(start);
  return stats;
}

}  // namespace singc
