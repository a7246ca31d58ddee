// Private to the runtime: the search of a set that is a union of systems
// (QuadraticSystem::alternatives), one search per system, whoever runs each (solve()'s threads
// or an MPI job's ranks).
#pragma once

#include <singc/solver.hpp>

#include <functional>

namespace singc::detail {

/// One search of one system of a union: its solution boxes to on_box, its statistics returned.
using PartSearch =
    std::function<SolverStats(const QuadraticSystem& part, const SolverOptions&,
                              const SolutionCallback& on_box, const ProgressCallback&)>;

/// Before each system's search: whether to search it, given whether this process would stop
/// here (a limit reached, the stop flag, an earlier search incomplete). The ranks of an MPI job
/// agree on it, so that each distributed search is entered by all of them or by none.
using GoOn = std::function<bool(bool stop_here)>;

/// The set of `set` searched as `search` searches one system: `set`'s own system, then each of
/// its alternatives, every box reported over `set`'s variables (in_set_layout). The statistics
/// are the searches' sums, the share explored their mean; the time and box limits are the
/// whole run's, and once a search stops early the others are skipped (by `go_on`'s decision
/// when given). Throws std::invalid_argument for options.start or options.on_checkpoint: a
/// checkpoint holds one search's open boxes.
SolverStats search_union(const QuadraticSystem& set, const SolverOptions& options,
                         const SolutionCallback& on_solution, const ProgressCallback& on_progress,
                         const PartSearch& search, const GoOn& go_on = {});

/// A box of `part` (an alternative of `set`) as a box of `set`: its configuration sides, and
/// `set`'s initial sides for the other variables (a gimbal lock's box has no kernel vector of
/// the set's system: every kernel vector of the full form's is there).
Box in_set_layout(const QuadraticSystem& set, const QuadraticSystem& part, const Box& box);

}  // namespace singc::detail
