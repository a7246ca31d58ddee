// The parallel search: each worker runs depth-first on its own stack, with its own LPs; a
// shared pool balances the work. Boxes are independent, so every box is processed exactly as
// in the sequential search and the solution set is the same.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "search/branch.hpp"
#include "search/local_search.hpp"

namespace singc::detail {
namespace {

using Clock = std::chrono::steady_clock;

/// The boxes no worker holds, and the bookkeeping that tells when the search is over: when
/// every worker waits for a box and the pool is empty, no box is left anywhere (unless boxes
/// may still come from elsewhere: then finish() says when). A checkpoint works the same way:
/// workers hand all their boxes back and wait, and the last to arrive passes the pool, then
/// every open box, to the checkpoint callback.
class BoxPool {
 public:
  BoxPool(std::vector<OpenBox> start, int workers, CheckpointCallback on_checkpoint,
          bool ends_when_idle)
      : pool_(std::move(start)),
        workers_(workers),
        on_checkpoint_(std::move(on_checkpoint)),
        ends_when_idle_(ends_when_idle) {}

  /// The next box to process; none once the search is over (or was aborted).
  std::optional<OpenBox> take() {
    std::unique_lock lock(mutex_);
    ++waiting_;
    update_hunger();
    if (waiting_ == workers_ && pausing_) checkpoint();
    if (waiting_ == workers_ && pool_.empty() && ends_when_idle_) end_locked();
    if (held_) parked_.notify_all();
    changed_.wait(lock, [this] { return over_ || (!pool_.empty() && !pausing_ && !held_); });
    if (over_) return std::nullopt;
    --waiting_;
    OpenBox box = std::move(pool_.back());
    pool_.pop_back();
    update_hunger();
    return box;
  }

  /// True while the pool is empty and some worker waits, or another rank wants a box: a busy
  /// worker should give.
  bool hungry() const { return hungry_.load(std::memory_order_relaxed); }

  /// True once the search is over; a worker still holding boxes drops them (it ended early).
  bool over() const { return over_flag_.load(std::memory_order_relaxed); }

  void give(OpenBox box) {
    std::lock_guard lock(mutex_);
    if (over_) return;  // the search ended early: its open boxes are abandoned
    pool_.push_back(std::move(box));
    update_hunger();
    changed_.notify_one();
  }

  void add(std::vector<OpenBox> boxes) {
    std::lock_guard lock(mutex_);
    if (over_) return;
    for (OpenBox& box : boxes) pool_.push_back(std::move(box));
    update_hunger();
    changed_.notify_all();
  }

  bool idle() {
    std::lock_guard lock(mutex_);
    return waiting_ == workers_ && pool_.empty();
  }

  bool ended_early() {
    std::lock_guard lock(mutex_);
    return early_;
  }

  void want_spare(bool wanted) {
    std::lock_guard lock(mutex_);
    spare_wanted_ = wanted;
    update_hunger();
  }

  /// Half the pool, rounded up, from its oldest end; nothing while a worker waits here.
  std::vector<OpenBox> take_spare() {
    std::lock_guard lock(mutex_);
    if (waiting_ > 0 || pool_.empty() || over_) return {};
    const auto count = static_cast<std::ptrdiff_t>((pool_.size() + 1) / 2);
    std::vector<OpenBox> spare(std::make_move_iterator(pool_.begin()),
                               std::make_move_iterator(pool_.begin() + count));
    pool_.erase(pool_.begin(), pool_.begin() + count);
    update_hunger();
    return spare;
  }

  /// Asks the workers to hand their boxes back for a checkpoint; with `last`, the search ends
  /// after it (a limit was reached).
  void request_checkpoint(bool last) {
    std::lock_guard lock(mutex_);
    if (!on_checkpoint_) {
      if (last) abort_locked();
      return;
    }
    pausing_ = true;
    pausing_flag_.store(true, std::memory_order_relaxed);
    last_ = last_ || last;
  }

  /// Parks every worker, its boxes handed back to the pool, until release(); returns once all
  /// of them wait (at once when the search is over).
  void hold() {
    std::unique_lock lock(mutex_);
    held_ = true;
    pausing_flag_.store(true, std::memory_order_relaxed);
    parked_.wait(lock, [this] { return over_ || waiting_ == workers_; });
  }

  /// A copy of the pool: while held, every open box of the search.
  std::vector<OpenBox> pooled() {
    std::lock_guard lock(mutex_);
    return pool_;
  }

  void release() {
    std::lock_guard lock(mutex_);
    held_ = false;
    pausing_flag_.store(pausing_, std::memory_order_relaxed);
    changed_.notify_all();
  }

  /// Whether a worker should give all its boxes back and take() (a checkpoint is pending).
  bool pausing() const { return pausing_flag_.load(std::memory_order_relaxed); }

  /// Ends the search early (a worker failed, a limit): every take() returns nothing.
  void abort() {
    std::lock_guard lock(mutex_);
    abort_locked();
  }

  /// Ends the search: every take() returns nothing.
  void finish() {
    std::lock_guard lock(mutex_);
    end_locked();
  }

  std::size_t size() {
    std::lock_guard lock(mutex_);
    return pool_.size();
  }

 private:
  void update_hunger() {
    hungry_.store((waiting_ > 0 || spare_wanted_) && pool_.empty(), std::memory_order_relaxed);
  }

  void end_locked() {
    over_ = true;
    over_flag_.store(true, std::memory_order_relaxed);
    changed_.notify_all();
  }

  void abort_locked() {
    if (!over_) early_ = true;
    pool_.clear();
    end_locked();
  }

  /// Every worker waits and every open box is in the pool.
  void checkpoint() {
    on_checkpoint_(pool_);
    pausing_ = false;
    pausing_flag_.store(held_, std::memory_order_relaxed);
    if (last_) abort_locked();
    changed_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  std::condition_variable parked_;  // hold() waits on it for the workers
  std::vector<OpenBox> pool_;
  int workers_;
  CheckpointCallback on_checkpoint_;
  bool ends_when_idle_;
  int waiting_ = 0;
  bool over_ = false;
  bool early_ = false;  // over before the search was done: boxes were dropped
  bool pausing_ = false;
  bool held_ = false;  // hold() parks the workers until release()
  bool last_ = false;
  bool spare_wanted_ = false;
  std::atomic<bool> hungry_{false};        // mirrors the condition of update_hunger(), unlocked
  std::atomic<bool> pausing_flag_{false};  // mirrors pausing_ || held_, read unlocked
  std::atomic<bool> over_flag_{false};     // mirrors over_, read unlocked
};

/// What the workers share besides the pool: the callbacks (called one at a time), the
/// totals, and the first failure.
class Shared {
 public:
  Shared(SolutionCallback on_solution, ProgressCallback on_progress, const SolverOptions& options,
         ExploredShare explored_before)
      : on_solution_(std::move(on_solution)),
        on_progress_(std::move(on_progress)),
        interval_(options.progress_interval),
        checkpoint_interval_(options.on_checkpoint ? options.checkpoint_interval : -1.0) {
    totals_.explored = std::move(explored_before);
  }

  /// Gives `boxes` to on_solution under one lock, and empties it. A refinement's pieces come
  /// in batches: the 3-slider's C-space at 1e-4 (196800 boxes) took 0.92 s on 2 threads with
  /// a lock for each piece as it was found, 0.34 s in batches of 64.
  void solutions(std::vector<Box>& boxes) {
    if (boxes.empty()) return;
    std::lock_guard lock(mutex_);
    for (const Box& box : boxes) on_solution_(box);
    boxes.clear();
  }

  /// Adds a worker's counts to the totals (and reports progress or asks for a checkpoint when
  /// it is time).
  void merge(SolverStats& local, BoxPool& pool) {
    std::lock_guard lock(mutex_);
    totals_.add_counts(local);
    local = SolverStats{};
    if (checkpoint_interval_ >= 0.0 && seconds(last_checkpoint_) >= checkpoint_interval_) {
      last_checkpoint_ = Clock::now();
      pool.request_checkpoint(false);
    }
    if (on_progress_ && seconds(last_progress_) >= interval_) {
      last_progress_ = Clock::now();
      totals_.seconds = seconds(started_);
      on_progress_(totals_, pool.size());
    }
  }

  /// The totals so far (merged every few boxes).
  SolverStats so_far() {
    std::lock_guard lock(mutex_);
    return totals_;
  }

  /// Whether the search must stop early (SolverOptions' limits); then it is incomplete.
  bool limit_reached(const SolverOptions& options) {
    std::lock_guard lock(mutex_);
    if (detail::limit_reached(options, totals_.boxes_processed, started_)) totals_.complete = false;
    return !totals_.complete;
  }

  void fail(std::exception_ptr error) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = error;
  }

  void rethrow_failure() {
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
  }

  /// The totals, once every worker has merged its counts.
  SolverStats finish() {
    rethrow_failure();
    totals_.seconds = seconds(started_);
    return totals_;
  }

 private:
  static double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  }

  std::mutex mutex_;
  SolutionCallback on_solution_;
  ProgressCallback on_progress_;
  double interval_;
  double checkpoint_interval_;  // negative: no checkpoints
  SolverStats totals_;
  std::exception_ptr error_;
  Clock::time_point started_ = Clock::now();
  Clock::time_point last_progress_ = started_;
  Clock::time_point last_checkpoint_ = started_;
};

/// One worker: depth-first on its own stack, giving its oldest (largest) pending box to the
/// pool whenever another worker, or another rank, waits.
void work(const QuadraticSystem& system, const SolverOptions& options, BoxPool& pool,
          Shared& shared) {
  const std::vector<int> measured = measured_sides(system, options);
  SolverStats local;
  std::vector<OpenBox> stack;
  // A step's solution boxes, given in batches: at most kBatch of a refinement's wait, and
  // none outlives the step that found them (a checkpoint between steps has every solution
  // found so far).
  constexpr std::size_t kBatch = 64;
  std::vector<Box> found;
  const SolutionCallback on_refined = [&shared, &found](const Box& box) {
    found.push_back(box);
    if (found.size() >= kBatch) shared.solutions(found);
  };
  constexpr std::size_t merge_every = 16;  // also how often the time and box limits are checked
  while (std::optional<OpenBox> start = pool.take()) {
    stack.push_back(std::move(*start));
    while (!stack.empty()) {
      // The limits are checked every merge_every boxes, a stop request (a signal) at every
      // box: under mpirun a signal is followed by SIGKILL within about a second.
      const bool stop_requested = options.stop && options.stop->load(std::memory_order_relaxed);
      if ((stop_requested || local.boxes_processed == 0) && shared.limit_reached(options)) {
        // The boxes left go to a last checkpoint; without checkpoints the search just ends.
        pool.request_checkpoint(true);
        if (!pool.pausing()) break;
      }
      if (pool.over()) break;  // another worker failed: the search has ended
      if (pool.pausing()) {
        for (OpenBox& box : stack) pool.give(std::move(box));
        stack.clear();
        break;
      }
      OpenBox next = std::move(stack.back());
      stack.pop_back();
      Step step = branch(system, std::move(next), options, measured, local, on_refined);
      if (step.outcome == Step::Outcome::solution) {
        found.push_back(std::move(step.box.box));
      } else if (step.outcome == Step::Outcome::split) {
        stack.push_back(std::move(step.upper));
        stack.push_back(std::move(step.box));
      } else if (step.outcome == Step::Outcome::refined) {
        for (OpenBox& box : step.left) stack.push_back(std::move(box));
      }
      shared.solutions(found);
      if (stack.size() > 1 && pool.hungry()) {
        pool.give(std::move(stack.front()));
        stack.erase(stack.begin());
      }
      if (local.boxes_processed >= merge_every) shared.merge(local, pool);
    }
    stack.clear();  // boxes left by an early end are abandoned
  }
  shared.merge(local, pool);
}

}  // namespace

struct LocalSearch::State {
  State(const QuadraticSystem& system, const SolverOptions& options, std::vector<OpenBox> start,
        SolutionCallback on_solution, ProgressCallback on_progress, Ending ending)
      : system(system),
        options(options),
        ending(ending),
        shared(std::move(on_solution), std::move(on_progress), options, explored_before(start)),
        pool(std::move(start), options.threads, options.on_checkpoint,
             ending == Ending::when_idle) {}

  void join() {
    for (std::thread& worker : workers) {
      if (worker.joinable()) worker.join();
    }
  }

  const QuadraticSystem& system;
  const SolverOptions options;
  const Ending ending;
  Shared shared;  // first: it counts the start boxes before the pool takes them
  BoxPool pool;
  std::vector<std::thread> workers;  // last: they use everything above
};

LocalSearch::LocalSearch(const QuadraticSystem& system, const SolverOptions& options,
                         std::vector<OpenBox> start, SolutionCallback on_solution,
                         ProgressCallback on_progress, Ending ending)
    : state_(std::make_unique<State>(system, options, std::move(start), std::move(on_solution),
                                     std::move(on_progress), ending)) {
  State& s = *state_;
  for (int t = 0; t < s.options.threads; ++t) {
    s.workers.emplace_back([&s] {
      try {
        work(s.system, s.options, s.pool, s.shared);
      } catch (...) {
        s.shared.fail(std::current_exception());
        s.pool.abort();
      }
    });
  }
}

LocalSearch::~LocalSearch() {
  state_->pool.finish();
  state_->join();
}

void LocalSearch::add(std::vector<OpenBox> boxes) {
  state_->pool.add(std::move(boxes));
}

bool LocalSearch::idle() const {
  return state_->pool.idle();
}

bool LocalSearch::ended_early() const {
  return state_->pool.ended_early();
}

void LocalSearch::rethrow_failure() const {
  state_->shared.rethrow_failure();
}

void LocalSearch::want_spare(bool wanted) {
  state_->pool.want_spare(wanted);
}

std::vector<OpenBox> LocalSearch::take_spare() {
  return state_->pool.take_spare();
}

void LocalSearch::pause() {
  state_->pool.hold();
}

std::vector<OpenBox> LocalSearch::open_boxes() const {
  return state_->pool.pooled();
}

void LocalSearch::resume() {
  state_->pool.release();
}

SolverStats LocalSearch::so_far() const {
  return state_->shared.so_far();
}

SolverStats LocalSearch::finish() {
  if (state_->ending == Ending::on_finish) state_->pool.finish();
  state_->join();
  return state_->shared.finish();
}

SolverStats solve_in_parallel(const QuadraticSystem& system, const SolverOptions& options,
                              const SolutionCallback& on_solution,
                              const ProgressCallback& on_progress) {
  LocalSearch search(system, options, start_boxes(system, options), on_solution, on_progress,
                     LocalSearch::Ending::when_idle);
  return search.finish();
}

}  // namespace singc::detail
