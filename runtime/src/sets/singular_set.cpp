// The SET `all`: the singular set as the forward and inverse solution boxes, deduplicated by
// containment of their configurations, each labelled with its singularity types by the
// membership test.
#include <singc/singular_set.hpp>

#include "sets/labelling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace singc {
namespace {

bool equal(const Box& a, const Box& b) {
  return is_subset(a, b) && is_subset(b, a);
}

/// Side 0's lower end as a sort key; NaN (never in a solution box) sorts first.
double sort_key(const Box& box) {
  return std::isnan(box[0].lo) ? -std::numeric_limits<double>::infinity() : box[0].lo;
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

std::string progress_stage(const std::string& phase) {
  const auto digits = [](const std::string& text) {
    return !text.empty() &&
           std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const std::size_t of = phase.rfind(" of ");
  if (of == std::string::npos || !digits(phase.substr(of + 4))) return phase;
  const std::size_t task = phase.rfind(' ', of - 1);
  if (task == std::string::npos || !digits(phase.substr(task + 1, of - task - 1))) return phase;
  return phase.substr(0, task);
}

SolverStats SingularityStats::total() const {
  SolverStats sum;
  for (const SolverStats* part : {&forward, &inverse, &membership}) sum.add_counts(*part);
  sum.solution_boxes = labelled;
  sum.explored = ExploredShare::mean_of({forward.explored, inverse.explored, membership.explored});
  sum.seconds = seconds;
  sum.complete = complete;
  return sum;
}

std::vector<std::size_t> maximal_boxes(const std::vector<Box>& boxes) {
  const std::size_t n = boxes.size();
  // Box i is dropped when i < j for some j, where i < j means: i is contained in j, and i is
  // not equal to j or comes after it. That is a strict partial order (transitive: i in j in
  // k gives i in k, and if i equals k all three are equal and k < j < i in input order), so
  // every dropped box lies below a maximal, kept one.
  std::vector<bool> dropped(n, false);
  const bool scan_all = n == 0 || boxes[0].empty();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  double widest = 0.0;  // of side 0
  if (!scan_all) {
    std::stable_sort(order.begin(), order.end(), [&boxes](std::size_t a, std::size_t b) {
      return sort_key(boxes[a]) < sort_key(boxes[b]);
    });
    for (const Box& box : boxes) widest = std::max(widest, box[0].width());
  }
  for (std::size_t i = 0; i < n; ++i) {
    auto first = order.begin(), last = order.end();
    if (!scan_all) {
      // A box j containing box i has lo_j <= lo_i and lo_j = hi_j - width_j >= hi_i - widest;
      // the window is widened to cover the rounding of that difference.
      const Interval side = boxes[i][0];
      double low = side.hi - widest;
      low -= 4.0 * std::numeric_limits<double>::epsilon() * (std::abs(side.hi) + widest);
      if (!std::isfinite(low)) low = -std::numeric_limits<double>::infinity();
      first = std::lower_bound(order.begin(), order.end(), low, [&boxes](std::size_t j, double v) {
        return sort_key(boxes[j]) < v;
      });
      last = std::upper_bound(first, order.end(), sort_key(boxes[i]),
                              [&boxes](double v, std::size_t j) { return v < sort_key(boxes[j]); });
    }
    for (auto it = first; it != last && !dropped[i]; ++it) {
      const std::size_t j = *it;
      if (j == i || !is_subset(boxes[i], boxes[j])) continue;
      dropped[i] = j < i || !equal(boxes[i], boxes[j]);
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i) {
    if (!dropped[i]) kept.push_back(i);
  }
  return kept;
}

namespace {

/// The bucket of side 0's lower end for group_boxes, clamped so that it fits a long long.
long long bucket_of(double lo, double sigma) {
  const double q = std::floor(lo / sigma);
  if (std::isnan(q)) return 0;
  return static_cast<long long>(std::clamp(q, -1e15, 1e15));
}

Box hull_of(const Box& a, const Box& b) {
  Box out = a;
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = hull(a[i], b[i]);
  return out;
}

bool narrower_than(const Box& box, double sigma) {
  for (const Interval& side : box) {
    if (!(side.width() < sigma)) return false;
  }
  return true;
}

}  // namespace

std::vector<BoxGroup> group_boxes(const std::vector<Box>& boxes, double sigma) {
  std::vector<BoxGroup> groups;
  // Groups by the bucket of their hull's side 0 lower end, buckets sigma wide. A group that
  // can take box b has lo_0 in (hi_0(b) - sigma, lo_0(b) + sigma): at most three buckets,
  // searched with one more on each side against rounding. Missing a candidate would only
  // leave two groups where one would do.
  std::map<long long, std::vector<std::size_t>> buckets;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const Box& box = boxes[b];
    std::size_t chosen = groups.size();
    if (box.empty()) {
      if (!groups.empty()) chosen = 0;  // boxes without sides are all the same
    } else {
      const long long first = bucket_of(box[0].hi - sigma, sigma) - 1;
      const long long last = bucket_of(box[0].lo + sigma, sigma) + 1;
      for (auto it = buckets.lower_bound(first); it != buckets.end() && it->first <= last; ++it) {
        for (std::size_t g : it->second) {
          if (g < chosen && narrower_than(hull_of(groups[g].hull, box), sigma)) chosen = g;
        }
      }
    }
    if (chosen == groups.size()) {
      groups.push_back({box, {b}});
      if (!box.empty()) buckets[bucket_of(box[0].lo, sigma)].push_back(chosen);
      continue;
    }
    BoxGroup& group = groups[chosen];
    const long long before = group.hull.empty() ? 0 : bucket_of(group.hull[0].lo, sigma);
    group.hull = hull_of(group.hull, box);
    group.members.push_back(b);
    const long long after = group.hull.empty() ? 0 : bucket_of(group.hull[0].lo, sigma);
    if (after != before && !box.empty()) {
      std::vector<std::size_t>& old = buckets[before];
      old.erase(std::find(old.begin(), old.end(), chosen));
      std::vector<std::size_t>& now = buckets[after];
      now.insert(std::lower_bound(now.begin(), now.end(), chosen), chosen);
    }
  }
  return groups;
}

SolverOptions membership_test_options(const SolverOptions& search) {
  SolverOptions test = search;
  test.progress_interval = 0.0;
  test.threads = 1;
  test.max_boxes = 0;
  test.time_limit = 0.0;
  test.measured = MeasuredSides::primary;
  test.certified_sigma = 0.0;  // an answer rests on a box below sigma
  test.on_checkpoint = {};
  test.start.clear();
  return test;
}

QuadraticSystem configuration_system(const QuadraticSystem& system) {
  QuadraticSystem out;
  out.mechanism = system.mechanism;
  out.set = system.set;
  out.quantities = system.quantities;
  for (int i : system.configuration_variables()) {
    out.variables.push_back(system.variables[static_cast<std::size_t>(i)]);
  }
  out.initial_box = project_configuration(system, system.initial_box);
  out.parameters = system.parameters;
  return out;
}

SingularityStats singular_configurations(const SingularitySystems& systems,
                                         const SolverOptions& options,
                                         const std::function<void(const LabelledBox&)>& on_box,
                                         const PhaseProgressCallback& on_progress,
                                         const QuadraticSystem* workspace) {
  detail::check_all_systems(systems, workspace);
  const Clock::time_point started = Clock::now();
  SingularityStats stats;

  // The candidates: configuration projections of the forward, then the inverse solution boxes.
  detail::Candidates candidates = detail::primary_candidates(
      systems,
      [&options](const QuadraticSystem& system, const SolutionCallback& on_solution,
                 const ProgressCallback& progress) {
        return solve(system, options, on_solution, progress);
      },
      on_progress, stats);

  const detail::LabelPlan plan = detail::plan_labels(std::move(candidates), options.sigma);
  stats.contained = plan.contained;
  stats.merged = plan.merged;
  const detail::Labeller labeller{systems, workspace, membership_test_options(options)};
  const detail::LabelRun run = detail::label_tasks(labeller, plan.tasks, options, on_progress);
  stats.membership = run.membership;
  detail::report_labels(plan.tasks, run, labeller, on_box, stats);
  stats.seconds = seconds_since(started);
  return stats;
}

}  // namespace singc
