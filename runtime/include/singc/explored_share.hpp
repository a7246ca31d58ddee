// How much of a search is done: every box is a node of the bisection tree, a box at depth k
// is 2^-k of the search space, and the boxes closed so far (proved empty or output) add up
// to the share done. Kept exactly, as counts per depth, so that it never underflows, threads
// and ranks can add theirs, and a complete search ends at exactly 1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace singc {

class ExploredShare {
 public:
  /// Nothing explored yet.
  ExploredShare() = default;

  /// The share already explored when `open_depths` are the depths of every box left of a
  /// search (a resumed one): one minus their shares.
  static ExploredShare leaving(const std::vector<int>& open_depths);

  /// The exact share of a fraction in [0, 1] (every double is a sum of powers of two): for
  /// combining the shares of a run's stages.
  static ExploredShare of_fraction(double fraction);

  /// The share of a fraction known to be partial (a run that is not over): kept strictly
  /// below 1 when rounding brought it there.
  static ExploredShare of_partial(double fraction);

  /// The share of `done` tasks of `tasks` (a stage of independent tasks, like `all`'s
  /// labelling): whole when all are done (or there are none), otherwise strictly below 1.
  static ExploredShare of_tasks(std::size_t done, std::size_t tasks);

  /// The mean share of a run's stages (searches of different spaces, one after another):
  /// whole when each is, otherwise strictly below 1.
  static ExploredShare mean_of(const std::vector<ExploredShare>& stages);

  /// A box of that depth is closed: its 2^-depth is done.
  void close(int depth);

  /// Adds another part of the same search (a worker's, a rank's).
  void add(const ExploredShare& other);

  /// The share in [0, 1]; strictly below 1 unless whole(), however deep the open boxes.
  double value() const;

  /// Whether exactly the whole search space is explored.
  bool whole() const;

  /// The counts per depth (closed boxes, less a resumed search's open ones), to send.
  const std::vector<std::int64_t>& counts() const { return counts_; }
  static ExploredShare of_counts(std::vector<std::int64_t> counts);

 private:
  void count(int depth, std::int64_t boxes);
  /// The same share with counts 0 or 1 below depth 0 (carries moved up), depth 0 any.
  std::vector<std::int64_t> normalised() const;
  /// Whether normalised counts are exactly 1.
  static bool whole(const std::vector<std::int64_t>& bits);

  std::vector<std::int64_t> counts_;  // counts_[k]: boxes of depth k
};

}  // namespace singc
