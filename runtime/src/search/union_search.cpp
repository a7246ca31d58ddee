// The search of a set that is a union of systems (union_search.hpp).
#include "search/union_search.hpp"

#include <chrono>
#include <stdexcept>

namespace singc::detail {

Box in_set_layout(const QuadraticSystem& set, const QuadraticSystem& part, const Box& box) {
  Box out = set.initial_box;
  const std::vector<int> into = set.configuration_variables();
  const std::vector<int> from = part.configuration_variables();
  if (into.size() != from.size())
    throw std::invalid_argument("the alternative '" + part.set + "' of the set '" + set.set +
                                "' has other configuration variables");
  // A set's system proven empty at bind() has empty sides: the lock's box holds any value there.
  for (Interval& side : out)
    if (side.is_empty()) side = Interval::entire();
  for (std::size_t k = 0; k < into.size(); ++k)
    out[std::size_t(into[k])] = box[std::size_t(from[k])];
  return out;
}

SolverStats search_union(const QuadraticSystem& set, const SolverOptions& options,
                         const SolutionCallback& on_solution, const ProgressCallback& on_progress,
                         const PartSearch& search, const GoOn& go_on) {
  if (!options.start.empty() || options.on_checkpoint)
    throw std::invalid_argument("the set '" + set.set +
                                "' is a union of systems, and a checkpoint holds one search");
  const auto began = std::chrono::steady_clock::now();
  const auto seconds = [&began] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  };
  SolverStats total;
  std::vector<ExploredShare> shares;
  std::vector<const QuadraticSystem*> parts{&set};
  for (const QuadraticSystem& part : set.alternatives) parts.push_back(&part);
  for (const QuadraticSystem* part : parts) {
    SolverOptions left = options;
    const double elapsed = seconds();
    const bool out_of_time = options.time_limit > 0 && elapsed >= options.time_limit;
    const bool out_of_boxes = options.max_boxes > 0 && total.boxes_processed >= options.max_boxes;
    const bool stopped = options.stop != nullptr && options.stop->load();
    // A search that stopped early leaves the union incomplete: the rest is not worth searching.
    const bool stop_here = out_of_time || out_of_boxes || stopped || !total.complete;
    if (go_on ? !go_on(stop_here) : stop_here) {
      total.complete = false;
      shares.emplace_back();
      continue;
    }
    if (options.time_limit > 0) left.time_limit = options.time_limit - elapsed;
    if (options.max_boxes > 0) left.max_boxes = options.max_boxes - total.boxes_processed;
    ProgressCallback progress;
    if (on_progress) {
      progress = [&on_progress, &total, &shares, &parts, &seconds](const SolverStats& so_far,
                                                                   std::size_t open) {
        SolverStats sum = total;
        sum.add_counts(so_far);
        sum.seconds = seconds();
        std::vector<ExploredShare> so_far_shares = shares;
        so_far_shares.push_back(so_far.explored);
        so_far_shares.resize(parts.size());
        sum.explored = ExploredShare::mean_of(so_far_shares);
        on_progress(sum, open);
      };
    }
    const SolverStats found =
        part == &set
            ? search(set, left, on_solution, progress)
            : search(
                  *part, left, [&](const Box& box) { on_solution(in_set_layout(set, *part, box)); },
                  progress);
    total.add_counts(found);
    total.messages += found.messages;
    total.complete = total.complete && found.complete;
    shares.push_back(found.explored);
  }
  total.explored = ExploredShare::mean_of(shares);
  total.seconds = seconds();
  return total;
}

}  // namespace singc::detail
