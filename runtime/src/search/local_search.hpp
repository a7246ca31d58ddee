// The threaded search of one process as an object: workers run depth-first around a shared
// pool, and a distributed run can feed it boxes from other ranks and take its spare ones.
#pragma once

#include <singc/solver.hpp>

#include <memory>
#include <vector>

namespace singc::detail {

class LocalSearch {
 public:
  /// When the search is over. A process on its own is done when every worker waits on an
  /// empty pool; one rank of many cannot know that alone (boxes may come from other ranks),
  /// so its search waits for finish().
  enum class Ending { when_idle, on_finish };

  /// Starts options.threads workers on `start`, the rest of whose search space (if there is any
  /// start box) counts as explored. Callbacks are called one at a time, from the
  /// workers; options.on_checkpoint works only with Ending::when_idle.
  LocalSearch(const QuadraticSystem& system, const SolverOptions& options,
              std::vector<OpenBox> start, SolutionCallback on_solution,
              ProgressCallback on_progress, Ending ending);
  /// Ends the search if it is still running and waits for the workers.
  ~LocalSearch();
  LocalSearch(const LocalSearch&) = delete;
  LocalSearch& operator=(const LocalSearch&) = delete;

  /// Hands boxes (of another rank) to the workers. Once the search has ended early they are
  /// dropped, as the boxes its workers held were: the result is incomplete either way.
  void add(std::vector<OpenBox> boxes);
  /// True when every worker waits and no box is pooled: nothing changes here but by add().
  bool idle() const;
  /// True once a limit, the stop flag or a failure ended the search before its end.
  bool ended_early() const;
  /// Rethrows the first failure of a worker, if there was one.
  void rethrow_failure() const;
  /// While `wanted`, busy workers pool their oldest pending box (the root of the largest
  /// subtree they hold) for take_spare, as they do for an idle worker of their own.
  void want_spare(bool wanted);
  /// Up to half the pooled boxes, oldest first, for another rank; none while a worker of this
  /// search waits for one (local work comes first).
  std::vector<OpenBox> take_spare();
  /// Parks every worker, its boxes handed back, until resume(): meanwhile the search's open
  /// boxes are open_boxes() (add() still adds to them) and no solution is reported, a
  /// consistent state for a distributed checkpoint. Returns once every worker is parked.
  void pause();
  /// Every open box of a paused search (a copy).
  std::vector<OpenBox> open_boxes() const;
  void resume();
  /// The counts and the share explored so far, merged every few boxes per worker.
  SolverStats so_far() const;
  /// Waits for the end (Ending::when_idle) or ends the search (Ending::on_finish), joins the
  /// workers and returns the totals; rethrows a worker's failure.
  SolverStats finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace singc::detail
