// One step of branch-and-prune, shared by the sequential and the parallel search: a box is
// shrunk, then found empty, kept as a solution, or split in two.
#pragma once

#include <singc/solver.hpp>

#include <chrono>
#include <optional>
#include <vector>

namespace singc::detail {

struct Step {
  enum class Outcome { empty, solution, split, refined } outcome;
  OpenBox box;    ///< the solution, or the lower half of a split (process it first)
  OpenBox upper;  ///< the upper half of a split
  /// Of a refined box: the pieces left to search (lower ones last); its solution boxes went to
  /// branch()'s on_refined.
  std::vector<OpenBox> left;
};

/// Whether one of options' early stops applies: time_limit (seconds since `started`),
/// max_boxes (against `boxes_processed`) or the stop flag.
bool limit_reached(const SolverOptions& options, std::size_t boxes_processed,
                   std::chrono::steady_clock::time_point started);

/// The sides that sigma measures and that splitting halves (options.measured); every primary
/// variable for a system without configuration variables.
std::vector<int> measured_sides(const QuadraticSystem& system, const SolverOptions& options);

/// Where a search starts: options.start (a resumed search's open boxes), or the system's
/// initial box.
std::vector<OpenBox> start_boxes(const QuadraticSystem& system, const SolverOptions& options);

/// What a search that starts from `start` has explored before: all but those boxes (nothing
/// when there are none, as on a rank that waits for its first boxes).
ExploredShare explored_before(const std::vector<OpenBox>& start);

/// With options.refine_certified: the refinement of a shrunk box that certify() proves
/// (refine.hpp), its solution boxes given to `on_solution` and its counts added to `stats`;
/// nothing when it is not certified.
std::optional<Step> refine(const QuadraticSystem& system, const OpenBox& box,
                           const SolverOptions& options, const std::vector<int>& measured,
                           SolverStats& stats, const SolutionCallback& on_solution);

/// Shrinks `box` and classifies it, closing its share in stats.explored when it is empty or a
/// solution; `measured` is measured_sides(system). A refined box's solutions go to `on_refined`
/// as they are found; a single solution box is the step's.
Step branch(const QuadraticSystem& system, OpenBox box, const SolverOptions& options,
            const std::vector<int>& measured, SolverStats& stats,
            const SolutionCallback& on_refined);

/// The parallel search of solve() for options.threads > 1: workers share a pool of boxes;
/// one that runs out takes from it, and busy ones give their oldest pending box to it while
/// some worker waits. The set of solution boxes is the sequential one; only their order
/// differs.
SolverStats solve_in_parallel(const QuadraticSystem& system, const SolverOptions& options,
                              const SolutionCallback& on_solution,
                              const ProgressCallback& on_progress);

}  // namespace singc::detail
