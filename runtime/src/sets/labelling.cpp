// The labelling of `all` in parts (labelling.hpp): the plan of hulls to label from the primary
// searches' candidates, and the membership tests that label them.
#include "sets/labelling.hpp"

#include "search/parallel_each.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace singc::detail {
namespace {

/// Orders boxes (and their source sets alongside) by source, then side by side.
void sort_candidates(std::vector<Box>& boxes, std::vector<std::size_t>& source) {
  std::vector<std::size_t> order(boxes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (source[a] != source[b]) return source[a] < source[b];
    if (side_by_side_less(boxes[a], boxes[b])) return true;
    if (side_by_side_less(boxes[b], boxes[a])) return false;
    return a < b;
  });
  std::vector<Box> sorted_boxes;
  std::vector<std::size_t> sorted_source;
  for (std::size_t i : order) {
    sorted_boxes.push_back(std::move(boxes[i]));
    sorted_source.push_back(source[i]);
  }
  boxes = std::move(sorted_boxes);
  source = std::move(sorted_source);
}

}  // namespace

void check_all_systems(const SingularitySystems& systems, const QuadraticSystem* workspace) {
  for (std::size_t t = 0; t < systems.size(); ++t) {
    if (systems[t] == nullptr) {
      throw std::invalid_argument("the set 'all' needs the system '" +
                                  std::string(singularity_types[t]) + "'");
    }
  }
  const QuadraticSystem& reference = *systems[forward_type];
  std::vector<const QuadraticSystem*> all(systems.begin(), systems.end());
  if (workspace != nullptr) all.push_back(workspace);
  for (const QuadraticSystem* system : all) {
    if (!same_configuration(*system, reference)) {
      throw std::invalid_argument("the configuration variables of system '" + system->set +
                                  "' differ from those of '" + reference.set + "'");
    }
  }
}

Candidates primary_candidates(const SingularitySystems& systems, const PrimarySearch& search,
                              const PhaseProgressCallback& on_progress, SingularityStats& stats) {
  Candidates candidates;
  for (const std::size_t type : {forward_type, inverse_type}) {
    const QuadraticSystem& system = *systems[type];
    const std::string phase(singularity_types[type]);
    ProgressCallback progress;
    if (on_progress) {
      progress = [&](const SolverStats& so_far, std::size_t open) {
        on_progress(phase, so_far, open);
      };
    }
    const SolverStats solved = search(
        system,
        [&](const Box& box) {
          candidates.boxes.push_back(project_configuration(system, box));
          candidates.source.push_back(type);
        },
        progress);
    (type == forward_type ? stats.forward : stats.inverse) = solved;
    stats.complete = stats.complete && solved.complete;
  }
  return candidates;
}

LabelPlan plan_labels(Candidates candidates, double sigma) {
  // Threads return solution boxes in any order, and grouping is greedy: sort the candidates
  // (forward before inverse, then by their sides) so that the output does not depend on it.
  sort_candidates(candidates.boxes, candidates.source);
  const std::vector<std::size_t> kept = maximal_boxes(candidates.boxes);
  std::vector<Box> kept_boxes;
  for (std::size_t index : kept) kept_boxes.push_back(candidates.boxes[index]);
  // A configuration on a splitting plane lies in two solution boxes of up to sigma each, so
  // groups may grow to twice sigma.
  const std::vector<BoxGroup> groups = group_boxes(kept_boxes, 2.0 * sigma);
  LabelPlan plan;
  plan.contained = candidates.boxes.size() - kept.size();
  plan.merged = kept.size() - groups.size();
  for (const BoxGroup& group : groups) {
    LabelTask task{group.hull, {}};
    for (std::size_t member : group.members) task.found[candidates.source[kept[member]]] = true;
    plan.tasks.push_back(std::move(task));
  }
  return plan;
}

Labels Labeller::operator()(const LabelTask& task, SolverStats& work, std::size_t& tests,
                            const ProgressCallback& progress) const {
  Labels labels;
  // Why the labels are complete and sound, for each type T of singularity_types:
  // - Complete: a configuration of type T is singular (RO and II lie in the forward set, RI
  //   and IO in the inverse set, RPM and IIM in both: method.md section 2), so it lies in a
  //   forward or inverse solution box (solve is complete), hence in a kept box
  //   (maximal_boxes keeps a box containing each candidate), hence in the hull of that box's
  //   group. With its configuration in the hull, the T solution makes the membership test,
  //   which is complete, answer yes, so the hull gets the label T.
  // - Sound: the label T is given only when the membership test found a solution box of T's
  //   system, all primary sides below sigma, whose configuration lies inside the hull (the
  //   search starts from T's box pinned to it and only narrows). The sets the group's boxes
  //   came from need no test: those boxes are solution boxes of their systems inside it.
  for (std::size_t type = 0; type < systems.size(); ++type) {
    labels.types[type] = task.found[type];
    if (labels.types[type]) continue;
    ++tests;
    labels.types[type] =
        has_solution_within(*systems[type], task.hull, test_options, work, progress);
  }
  // Its points need not be singular (a joint at a limit), so no candidate came from it:
  // always a test, complete and sound as the others are.
  if (workspace != nullptr) {
    ++tests;
    labels.workspace = has_solution_within(*workspace, task.hull, test_options, work, progress);
  }
  return labels;
}

LabelledBox labelled_box(const LabelTask& task, const Labels& labels, const Labeller& labeller) {
  LabelledBox box{task.hull, {}};
  for (std::size_t type = 0; type < labels.types.size(); ++type) {
    if (labels.types[type]) box.types.emplace_back(singularity_types[type]);
  }
  if (labels.workspace) box.types.push_back(labeller.workspace->set);
  return box;
}

LabelRun label_tasks(const Labeller& labeller, const std::vector<LabelTask>& tasks,
                     const SolverOptions& options, const PhaseProgressCallback& on_progress) {
  LabelRun run;
  run.labels.resize(tasks.size());
  SharedProgress shared(on_progress, options.progress_interval, "labelling", tasks.size());
  const std::size_t workers = worker_count(tasks.size(), options.threads);
  std::vector<SolverStats> work(workers);
  std::vector<std::size_t> tests(workers, 0);
  // A stopped membership test proves nothing: that worker stops, the rest is not reported.
  run.done =
      for_each_task(tasks.size(), options.threads, options.stop, [&](std::size_t k, std::size_t w) {
        run.labels[k] = labeller(tasks[k], work[w], tests[w], shared.for_task(k));
        return work[w].complete;
      });
  for (std::size_t w = 0; w < workers; ++w) {
    run.membership.add_counts(work[w]);
    run.membership.complete = run.membership.complete && work[w].complete;
    run.tests += tests[w];
  }
  return run;
}

void report_labels(const std::vector<LabelTask>& tasks, const LabelRun& run,
                   const Labeller& labeller, const std::function<void(const LabelledBox&)>& on_box,
                   SingularityStats& stats) {
  stats.membership_tests = run.tests;
  // The labelling's share is the share of groups labelled (its tests search other spaces).
  const auto labelled = std::size_t(std::count(run.done.begin(), run.done.end(), true));
  stats.membership.explored = ExploredShare::of_tasks(labelled, tasks.size());
  // The boxes are reported in group order, whatever the threads.
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    if (!run.done[k]) continue;
    ++stats.labelled;
    on_box(labelled_box(tasks[k], run.labels[k], labeller));
  }
  stats.complete = stats.complete && stats.membership.complete && labelled == tasks.size();
}

}  // namespace singc::detail
