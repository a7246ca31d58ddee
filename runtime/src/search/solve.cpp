// shrink(), solve() and the membership test: the branch-and-prune loop over an explicit
// depth-first stack, run either to exhaustion or to the first solution box.
#include <singc/solver.hpp>

#include "certify/refine.hpp"
#include "search/branch.hpp"
#include "search/union_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace singc {

namespace {

/// The sides a shrink pass of a box not yet solution-sized leaves alone
/// (SolverOptions::shrink_every_side): a measured side already narrower than sigma, and any
/// other primary side narrower than sigma scaled to it (sigma times its initial width over the
/// widest measured initial width: a kernel component in [-1, 1] beside coordinates of
/// hundreds). On the 2-DOF manipulator at sigma 0.01 (1 thread): RI 2.13 -> 1.96 s, RO 2.67 ->
/// 2.42, II 3.42 -> 3.13, IO 3.21 -> 2.92, the boxes within 1 %; sigma itself beat half and
/// twice it. Solution-sized boxes kept narrow sides too took a tenth less again, but left a
/// point's box up to sigma wide (the RPM points, the aspects' joins).
std::vector<bool> sides_below_sigma(const QuadraticSystem& system, const Box& box,
                                    const std::vector<int>& primary,
                                    const std::vector<int>& measured, double sigma) {
  std::vector<bool> kept(box.size(), false), is_measured(box.size(), false);
  double widest_initial = 0;
  for (const int v : measured) {
    const auto k = static_cast<std::size_t>(v);
    is_measured[k] = true;
    kept[k] = box[k].width() < sigma;
    widest_initial = std::max(widest_initial, system.initial_box[k].width());
  }
  if (!(widest_initial > 0) || !std::isfinite(widest_initial)) return kept;
  for (const int v : primary) {
    const auto k = static_cast<std::size_t>(v);
    const double initial = system.initial_box[k].width();
    if (!is_measured[k] && std::isfinite(initial))
      kept[k] = box[k].width() < sigma * initial / widest_initial;
  }
  return kept;
}

}  // namespace

std::optional<Box> shrink(const QuadraticSystem& system, Box box, const SolverOptions& options,
                          SolverStats& stats) {
  const auto contract = [&system, &options](Box& b) {
    return (!options.propagation || propagate_constraints(system, b)) && interval_prune(system, b);
  };
  if (!contract(box)) return std::nullopt;
  const std::vector<int> primary = system.primary_variables();
  const std::vector<int> measured = detail::measured_sides(system, options);
  double width = max_primary_width(box, primary);
  for (int pass = 0; pass < options.max_shrink_passes; ++pass) {
    const bool whole =
        options.shrink_every_side || max_primary_width(box, measured) < options.sigma;
    const std::vector<bool> kept =
        whole ? std::vector<bool>{}
              : sides_below_sigma(system, box, primary, measured, options.sigma);
    if (!lp_shrink_pass(system, box, stats, kept) || !contract(box)) return std::nullopt;
    const double next = max_primary_width(box, primary);
    const bool significant = next < width && next <= options.rho * width;
    width = next;
    if (!significant) break;
  }
  // The cuts of the last pass were those of the box it started from. Over the final, narrower
  // sides they are tighter, and a solution box is not shrunk again: a spurious one that rho
  // 0.9 would have shrunk to nothing is mostly caught by this one LP (planar_2dof RI at sigma
  // 0.01: 4 of 13722 boxes, for 3 % of the time).
  const bool solution_sized = max_primary_width(box, measured) < options.sigma;
  if (solution_sized && !lp_relaxation_feasible(system, box, stats)) return std::nullopt;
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

/// Boxes wider than this many sigma are split on their side widest as a share of its initial
/// width, narrower ones on their widest side (which sigma measures). On the 2-DOF manipulator,
/// whose x and y span 12 and its cosines 2, this took 9 to 12 % fewer LPs on RI, RO, II and IO
/// at sigma 0.01, for the same boxes within 3 %. The rule above 16 sigma gave 6 to 7 % more
/// boxes; at every width (docs/performance.md, "tried"), 31 % more on RO and II.
constexpr double kShareSplitAbove = 64.0;

/// The side to bisect: `widest` (of `width`) among `measured`, or above kShareSplitAbove sigma
/// the one widest as a share of its side in the system's initial box, among those at least
/// sigma wide (an unbounded initial side first).
int split_side(const QuadraticSystem& system, const Box& box, const std::vector<int>& measured,
               int widest, double width, double sigma) {
  if (!(width > kShareSplitAbove * sigma)) return widest;
  int split = widest;
  double best = -1.0;
  for (const int i : measured) {
    const auto k = static_cast<std::size_t>(i);
    const double w = box[k].width(), initial = system.initial_box[k].width();
    // A side below sigma is never split: a pinned one (a --fix, a held pose) is a few ulps
    // wide from the start, the whole of its initial side, and would be split forever.
    if (!(w >= sigma)) continue;
    const double share = initial > 0 && std::isfinite(initial) ? w / initial : HUGE_VAL;
    if (share > best) {
      best = share;
      split = i;
    }
  }
  return split;
}

/// The kernel vector's component to split when the box may hold both v and -v (every
/// component's side holds 0): the sign row c.v >= 0 cannot cut such a box, nor can a
/// certificate prove its two solutions, so splitting the configuration alone would search it
/// down to sigma. -1 when some component keeps one sign, or the system has none.
int sign_split(const QuadraticSystem& system, const Box& box) {
  int widest = -1;
  for (std::size_t v = 0; v < system.variables.size(); ++v) {
    if (system.variables[v].kind != VariableKind::unit) continue;
    if (!(box[v].lo < 0 && box[v].hi > 0)) return -1;
    if (widest < 0 || box[v].width() > box[std::size_t(widest)].width()) widest = int(v);
  }
  return widest;
}

/// Boxes up to this many sigma wide split by sign_split. Wider ones, refined from 32 sigma,
/// split their kernel vector so long before their configuration that on the 2-DOF
/// manipulator's RI sliced at EF = 2 (sigma 0.1) boxes the LPs could not prune were left a
/// quarter radian from any solution (14 boxes, 6 with this bound).
constexpr double kSignSplitBelow = 16.0;

/// Branch-and-prune from the boxes `start`, adding to `stats` (whose seconds count from
/// `stats.seconds` on entry). `on_solution` returns false to stop the search; then the result is
/// true.
template <typename OnSolution>
bool depth_first(const QuadraticSystem& system, std::vector<OpenBox> start,
                 const SolverOptions& options, SolverStats& stats, const OnSolution& on_solution,
                 const ProgressCallback& on_progress) {
  const Clock::time_point started = Clock::now();
  const double seconds_before = stats.seconds;
  Clock::time_point last_progress = started;
  const std::vector<int> measured = detail::measured_sides(system, options);
  bool stopped = false;
  // A refinement's pieces after the one that stops the search are not given.
  const SolutionCallback on_refined = [&stopped, &on_solution](const Box& box) {
    if (!stopped) stopped = !on_solution(box);
  };
  // Depth-first: the stack holds at most one pending sibling per level of splitting.
  std::vector<OpenBox> stack = std::move(start);
  auto last_checkpoint = Clock::now();
  while (!stack.empty() && !stopped) {
    if (detail::limit_reached(options, stats.boxes_processed, started)) {
      stats.complete = false;
      if (options.on_checkpoint) options.on_checkpoint(stack);
      break;
    }
    if (options.on_checkpoint && seconds_since(last_checkpoint) >= options.checkpoint_interval) {
      options.on_checkpoint(stack);
      last_checkpoint = Clock::now();
    }
    OpenBox next = std::move(stack.back());
    stack.pop_back();
    detail::Step step =
        detail::branch(system, std::move(next), options, measured, stats, on_refined);
    if (step.outcome == detail::Step::Outcome::solution) {
      stopped = !on_solution(step.box.box);
    } else if (step.outcome == detail::Step::Outcome::split) {
      stack.push_back(std::move(step.upper));
      stack.push_back(std::move(step.box));  // the lower half is processed first
    } else if (step.outcome == detail::Step::Outcome::refined) {
      for (OpenBox& box : step.left) stack.push_back(std::move(box));
    }
    if (on_progress && seconds_since(last_progress) >= options.progress_interval) {
      last_progress = Clock::now();
      stats.seconds = seconds_before + seconds_since(started);
      on_progress(stats, stack.size());
    }
  }
  stats.seconds = seconds_before + seconds_since(started);
  return stopped;
}

}  // namespace

bool detail::limit_reached(const SolverOptions& options, std::size_t boxes_processed,
                           Clock::time_point started) {
  if (options.stop && options.stop->load(std::memory_order_relaxed)) return true;
  if (options.max_boxes > 0 && boxes_processed >= options.max_boxes) return true;
  return options.time_limit > 0.0 && seconds_since(started) >= options.time_limit;
}

std::vector<OpenBox> detail::start_boxes(const QuadraticSystem& system,
                                         const SolverOptions& options) {
  return options.start.empty() ? std::vector<OpenBox>{{system.initial_box, 0}} : options.start;
}

ExploredShare detail::explored_before(const std::vector<OpenBox>& start) {
  if (start.empty()) return {};
  std::vector<int> depths;
  depths.reserve(start.size());
  for (const OpenBox& open : start) depths.push_back(open.depth);
  return ExploredShare::leaving(depths);
}

std::vector<int> detail::measured_sides(const QuadraticSystem& system,
                                        const SolverOptions& options) {
  std::vector<int> sides;
  if (options.measured == MeasuredSides::configuration) sides = system.configuration_variables();
  return sides.empty() ? system.primary_variables() : sides;
}

std::optional<detail::Step> detail::refine(const QuadraticSystem& system, const OpenBox& box,
                                           const SolverOptions& options,
                                           const std::vector<int>& measured, SolverStats& stats,
                                           const SolutionCallback& on_solution) {
  std::optional<Linearisation> lin;
  // The refinement needs a solution for every parameter value and no solution outside the
  // image, not uniqueness: slopes prove more of the wider boxes (docs/performance.md).
  if (!certify_with(system, box.box, lin, true).certified) return std::nullopt;
  Refinement refinement = refine_certified(system, box, *lin, options.sigma,
                                           options.certified_sigma, measured, on_solution);
  ++stats.refined_boxes;
  stats.refined_pieces += refinement.pieces;
  stats.solution_boxes += refinement.solutions;
  stats.certified_coarse += refinement.kept_coarse;
  stats.explored.add(refinement.explored);
  Step step{Step::Outcome::refined, {}, {}, {}};
  // The stack pops from the back: the pieces in reverse, so that the lower ones come first.
  step.left.assign(std::make_move_iterator(refinement.left.rbegin()),
                   std::make_move_iterator(refinement.left.rend()));
  return step;
}

detail::Step detail::branch(const QuadraticSystem& system, OpenBox box,
                            const SolverOptions& options, const std::vector<int>& measured,
                            SolverStats& stats, const SolutionCallback& on_refined) {
  std::optional<Box> shrunk = shrink(system, std::move(box.box), options, stats);
  ++stats.boxes_processed;
  if (!shrunk) {
    ++stats.empty_boxes;
    stats.explored.close(box.depth);
    return {Step::Outcome::empty, {}, {}, {}};
  }
  const int side = largest_primary_side(*shrunk, measured);
  const double width = side < 0 ? 0.0 : (*shrunk)[static_cast<std::size_t>(side)].width();
  if (side < 0 || width < options.sigma) {
    ++stats.solution_boxes;
    stats.explored.close(box.depth);
    return {Step::Outcome::solution, {std::move(*shrunk), box.depth}, {}, {}};
  }
  // A proven smooth sheet is kept as it is: splitting it would only pave the same sheet finer.
  if (kept_whole(system, *shrunk, width, options.certified_sigma)) {
    ++stats.solution_boxes;
    ++stats.certified_coarse;
    stats.explored.close(box.depth);
    return {Step::Outcome::solution, {std::move(*shrunk), box.depth}, {}, {}};
  }
  int split = -1;
  if (options.refine_certified && width <= options.refine_from * options.sigma) {
    if (std::optional<Step> refined =
            refine(system, {*shrunk, box.depth}, options, measured, stats, on_refined))
      return std::move(*refined);
    if (width <= kSignSplitBelow * options.sigma) split = sign_split(system, *shrunk);
  }
  if (split < 0) split = split_side(system, *shrunk, measured, side, width, options.sigma);
  Box upper = bisect(*shrunk, split, system);
  ++stats.splits;
  return {Step::Outcome::split,
          {std::move(*shrunk), box.depth + 1},
          {std::move(upper), box.depth + 1},
          {}};
}

namespace {

/// solve() of one system, its alternatives aside.
SolverStats solve_system(const QuadraticSystem& system, const SolverOptions& options,
                         const SolutionCallback& on_solution, const ProgressCallback& on_progress) {
  if (options.threads > 1)
    return detail::solve_in_parallel(system, options, on_solution, on_progress);
  SolverStats stats;
  std::vector<OpenBox> start = detail::start_boxes(system, options);
  stats.explored = detail::explored_before(start);
  depth_first(
      system, std::move(start), options, stats,
      [&on_solution](const Box& box) {
        on_solution(box);
        return true;
      },
      on_progress);
  return stats;
}

}  // namespace

SolverStats solve(const QuadraticSystem& system, const SolverOptions& options,
                  const SolutionCallback& on_solution, const ProgressCallback& on_progress) {
  if (system.alternatives.empty()) return solve_system(system, options, on_solution, on_progress);
  return detail::search_union(system, options, on_solution, on_progress, solve_system);
}

std::optional<Box> first_solution_box(const QuadraticSystem& system, Box box,
                                      const SolverOptions& options, SolverStats& stats,
                                      const ProgressCallback& on_progress) {
  std::optional<Box> found;
  SolverOptions membership = options;
  membership.on_checkpoint = nullptr;  // a membership test is short, and part of a larger run
  std::vector<OpenBox> start;
  start.push_back({std::move(box), 0});
  depth_first(
      system, std::move(start), membership, stats,
      [&found](const Box& solution) {
        found = solution;
        return false;
      },
      on_progress);
  return found;
}

bool has_solution_within(const QuadraticSystem& system, const Box& configuration,
                         const SolverOptions& options, SolverStats& stats,
                         const ProgressCallback& on_progress) {
  Box box = over_configuration(system, configuration);
  // A union's configuration is in it when it is in one of its systems.
  for (const QuadraticSystem& part : system.alternatives)
    if (has_solution_within(part, configuration, options, stats, on_progress)) return true;
  // No point of the system's box has this configuration.
  if (std::any_of(box.begin(), box.end(), [](const Interval& side) { return side.is_empty(); }))
    return false;
  return first_solution_box(system, std::move(box), options, stats, on_progress).has_value();
}

Box over_configuration(const QuadraticSystem& system, const Box& configuration) {
  const std::vector<int> indices = system.configuration_variables();
  if (indices.size() != configuration.size()) {
    throw std::invalid_argument("a configuration box of " + std::to_string(configuration.size()) +
                                " sides for system '" + system.set + "', which has " +
                                std::to_string(indices.size()) + " configuration variables");
  }
  Box box = system.initial_box;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    Interval& side = box[static_cast<std::size_t>(indices[k])];
    side = intersect(side, configuration[k]);
  }
  return box;
}

Box project_configuration(const QuadraticSystem& system, const Box& box) {
  Box configuration;
  for (int i : system.configuration_variables()) {
    configuration.push_back(box[static_cast<std::size_t>(i)]);
  }
  return configuration;
}

}  // namespace singc
