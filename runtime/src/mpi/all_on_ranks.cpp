// `all` over the ranks of an MPI job (all_on_ranks.hpp): the plan of hulls travels as numbers
// (each hull's sides, then its found types as 0 or 1), the labels back the same way.
#include "mpi/all_on_ranks.hpp"

#include "sets/labelling.hpp"

#include <chrono>
#include <stdexcept>

namespace singc::detail {
namespace {

/// A plan's tasks as numbers: per task its hull's lo and hi of every side, then its found flags.
std::vector<double> task_numbers(const std::vector<LabelTask>& tasks) {
  std::vector<double> numbers;
  for (const LabelTask& task : tasks) {
    for (const Interval& side : task.hull) {
      numbers.push_back(side.lo);
      numbers.push_back(side.hi);
    }
    for (const bool found : task.found) numbers.push_back(found ? 1.0 : 0.0);
  }
  return numbers;
}

std::vector<LabelTask> tasks_of_numbers(const std::vector<double>& numbers, std::size_t sides) {
  const std::size_t per_task = 2 * sides + singularity_types.size();
  if (numbers.size() % per_task != 0)
    throw std::runtime_error(
        "a plan of hulls of another size: the ranks are not running `all` of "
        "the same mechanism");
  std::vector<LabelTask> tasks(numbers.size() / per_task, LabelTask{Box(sides), {}});
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const double* n = numbers.data() + k * per_task;
    for (std::size_t i = 0; i < sides; ++i) tasks[k].hull[i] = Interval{n[2 * i], n[2 * i + 1]};
    for (std::size_t t = 0; t < singularity_types.size(); ++t)
      tasks[k].found[t] = n[2 * sides + t] != 0.0;
  }
  return tasks;
}

/// A rank's labels as numbers: its test count, then per task whether it was done, its types'
/// flags and the workspace's.
constexpr std::size_t numbers_per_label = 2 + singularity_types.size();

std::vector<double> label_numbers(const LabelRun& run) {
  std::vector<double> numbers{double(run.tests)};
  for (std::size_t k = 0; k < run.labels.size(); ++k) {
    numbers.push_back(run.done[k] ? 1.0 : 0.0);
    for (const bool type : run.labels[k].types) numbers.push_back(type ? 1.0 : 0.0);
    numbers.push_back(run.labels[k].workspace ? 1.0 : 0.0);
  }
  return numbers;
}

/// The tasks of `rank` among `ranks`: every ranks-th, from the rank's own index.
std::size_t tasks_of_rank(std::size_t tasks, int rank, int ranks) {
  const auto r = static_cast<std::size_t>(rank), n = static_cast<std::size_t>(ranks);
  return tasks > r ? (tasks - r + n - 1) / n : 0;
}

/// Rank 0: every rank's labels from the gathered numbers, as one LabelRun in plan order.
LabelRun gathered_labels(const std::vector<double>& numbers, std::size_t tasks, int ranks) {
  LabelRun run;
  run.labels.resize(tasks);
  run.done.assign(tasks, false);
  std::size_t at = 0;
  for (int r = 0; r < ranks; ++r) {
    const std::size_t mine = tasks_of_rank(tasks, r, ranks);
    if (at + 1 + mine * numbers_per_label > numbers.size())
      throw std::runtime_error("fewer labels gathered than tasks given");
    run.tests += static_cast<std::size_t>(numbers[at++]);
    for (std::size_t i = 0; i < mine; ++i, at += numbers_per_label) {
      const std::size_t k = static_cast<std::size_t>(r) + i * static_cast<std::size_t>(ranks);
      run.done[k] = numbers[at] != 0.0;
      for (std::size_t t = 0; t < singularity_types.size(); ++t)
        run.labels[k].types[t] = numbers[at + 1 + t] != 0.0;
      run.labels[k].workspace = numbers[at + 1 + singularity_types.size()] != 0.0;
    }
  }
  return run;
}

}  // namespace

SingularityStats all_on_ranks(MpiJob& job, const SingularitySystems& systems,
                              const SolverOptions& options,
                              const std::function<void(const LabelledBox&)>& on_box,
                              const PhaseProgressCallback& on_progress,
                              const QuadraticSystem* workspace) {
  check_all_systems(systems, workspace);
  const auto started = std::chrono::steady_clock::now();
  const bool rank_0 = job.rank() == 0;
  SingularityStats stats;

  // The primary searches, their solution boxes streamed to rank 0.
  Candidates candidates = primary_candidates(
      systems,
      [&job, &options](const QuadraticSystem& system, const SolutionCallback& on_solution,
                       const ProgressCallback& progress) {
        return job.collect(job.search(system, options, DistributedStart{}, on_solution, progress));
      },
      on_progress, stats);

  // Rank 0 plans the hulls; every rank labels its share.
  LabelPlan plan;
  if (rank_0) plan = plan_labels(std::move(candidates), options.sigma);
  const std::size_t sides = systems[forward_type]->configuration_variables().size();
  const std::vector<LabelTask> tasks = tasks_of_numbers(
      job.broadcast(rank_0 ? task_numbers(plan.tasks) : std::vector<double>{}), sides);
  std::vector<LabelTask> mine;
  for (std::size_t k = static_cast<std::size_t>(job.rank()); k < tasks.size();
       k += static_cast<std::size_t>(job.size()))
    mine.push_back(tasks[k]);
  const Labeller labeller{systems, workspace, membership_test_options(options)};
  LabelRun run = label_tasks(labeller, mine, options, on_progress);
  stats.membership = job.collect(run.membership);
  const std::vector<double> labels = job.gather(label_numbers(run));
  if (!rank_0) {
    stats.membership_tests = run.tests;
    return stats;
  }

  run = gathered_labels(labels, tasks.size(), job.size());
  stats.contained = plan.contained;
  stats.merged = plan.merged;
  report_labels(tasks, run, labeller, on_box, stats);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return stats;
}

}  // namespace singc::detail
