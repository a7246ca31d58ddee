// Private to the runtime: the labelling of `all` in parts, so that one process and the ranks of
// an MPI job run the same steps: the candidates the two primary searches found, the hulls to
// label (LabelTask), and the labels of a share of them.
#pragma once

#include <singc/singular_set.hpp>
#include <singc/solver.hpp>

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace singc::detail {

inline constexpr std::size_t forward_type = 0;
inline constexpr std::size_t inverse_type = 1;

/// One flag per type of singularity_types.
using TypeFlags = std::array<bool, singularity_types.size()>;

/// Throws std::invalid_argument when a system of `all` is missing or the configuration
/// variables of the systems (and the workspace's, if any) disagree.
void check_all_systems(const SingularitySystems& systems, const QuadraticSystem* workspace);

/// The configuration projections of the forward and inverse solution boxes, each with the
/// type of the set it came from, in any order.
struct Candidates {
  std::vector<Box> boxes;
  std::vector<std::size_t> source;
};

/// One primary search of `all` (a process's solve(), or an MPI job's): a system's solution
/// boxes to on_box, its statistics returned.
using PrimarySearch = std::function<SolverStats(
    const QuadraticSystem& system, const SolutionCallback& on_box, const ProgressCallback&)>;

/// The forward, then the inverse search, run by `search`: their candidates, their statistics
/// in stats.forward and stats.inverse (and stats.complete), their progress as phases.
Candidates primary_candidates(const SingularitySystems& systems, const PrimarySearch& search,
                              const PhaseProgressCallback& on_progress, SingularityStats& stats);

/// A hull of candidates to label, and the sets its candidates came from (those labels need no
/// test).
struct LabelTask {
  Box hull;
  TypeFlags found{};
};

/// The hulls to label, in the order of the output.
struct LabelPlan {
  std::vector<LabelTask> tasks;
  std::size_t contained = 0;  ///< candidates dropped as contained in a kept one
  std::size_t merged = 0;     ///< kept candidates merged into the group of an earlier one
};

/// Sorts the candidates (forward before inverse, then side by side, so that the plan does not
/// depend on the order the threads or ranks found them in), keeps the maximal ones and groups
/// them into hulls below 2 sigma (singular_configurations says why each step is sound).
LabelPlan plan_labels(Candidates candidates, double sigma);

/// The labels of a task: its types, and whether it meets the workspace.
struct Labels {
  TypeFlags types{};
  bool workspace = false;
};

/// What labelling a hull takes: the systems, and the membership tests' options.
struct Labeller {
  const SingularitySystems& systems;
  const QuadraticSystem* workspace;  ///< null without joint limits
  SolverOptions test_options;        ///< membership_test_options() of the searches'

  /// The task's labels: its found types, then each other type (and the workspace) whose
  /// membership test says yes. The tests' counts go to `work` and `tests`.
  Labels operator()(const LabelTask& task, SolverStats& work, std::size_t& tests,
                    const ProgressCallback& progress) const;
};

/// The labelled box of a task, the types by name in singularity_types order, then `workspace`.
LabelledBox labelled_box(const LabelTask& task, const Labels& labels, const Labeller& labeller);

/// The labels of `tasks`, by options.threads workers that each take the next task.
struct LabelRun {
  std::vector<Labels> labels;
  std::vector<char> done;  ///< per task: a stopped test leaves its task, and the rest, undone
  SolverStats membership;  ///< the tests' counts; solution_boxes: the yes answers
  std::size_t tests = 0;
};
LabelRun label_tasks(const Labeller& labeller, const std::vector<LabelTask>& tasks,
                     const SolverOptions& options, const PhaseProgressCallback& on_progress);

/// The end of `all`: passes every labelled box of `tasks` (the plan's, all of them labelled
/// in `run`) to on_box in plan order, and completes `stats` (its membership counts already
/// there): the tests, the labelling's share, the boxes labelled and whether all were.
void report_labels(const std::vector<LabelTask>& tasks, const LabelRun& run,
                   const Labeller& labeller, const std::function<void(const LabelledBox&)>& on_box,
                   SingularityStats& stats);

}  // namespace singc::detail
