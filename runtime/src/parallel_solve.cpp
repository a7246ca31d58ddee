// The parallel search: each worker runs depth-first on its own stack, with its own LPs; a
// shared pool balances the work. Boxes are independent, so every box is processed exactly as
// in the sequential search and the solution set is the same.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "branch.hpp"

namespace singc::detail {
namespace {

using Clock = std::chrono::steady_clock;

/// The boxes no worker holds, and the bookkeeping that tells when the search is over: when
/// every worker waits for a box and the pool is empty, no box is left anywhere. A checkpoint
/// works the same way: workers hand all their boxes back and wait, and the last to arrive
/// passes the pool, then every open box, to the checkpoint callback.
class BoxPool {
 public:
  BoxPool(std::vector<Box> start, int workers, CheckpointCallback on_checkpoint)
      : pool_(std::move(start)), workers_(workers), on_checkpoint_(std::move(on_checkpoint)) {}

  /// The next box to process; none once the search is over (or was aborted).
  std::optional<Box> take() {
    std::unique_lock lock(mutex_);
    ++waiting_;
    update_hunger();
    if (waiting_ == workers_ && pausing_) checkpoint();
    if (waiting_ == workers_ && pool_.empty()) {
      over_ = true;
      changed_.notify_all();
    }
    changed_.wait(lock, [this] { return over_ || (!pool_.empty() && !pausing_); });
    if (pool_.empty()) return std::nullopt;
    --waiting_;
    Box box = std::move(pool_.back());
    pool_.pop_back();
    update_hunger();
    return box;
  }

  /// True while some worker waits and nothing is in the pool: a busy worker should give.
  bool hungry() const { return hungry_.load(std::memory_order_relaxed); }

  void give(Box box) {
    std::lock_guard lock(mutex_);
    pool_.push_back(std::move(box));
    update_hunger();
    changed_.notify_one();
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

  /// Whether a worker should give all its boxes back and take() (a checkpoint is pending).
  bool pausing() const { return pausing_flag_.load(std::memory_order_relaxed); }

  /// Ends the search early (a worker failed): every take() returns nothing.
  void abort() {
    std::lock_guard lock(mutex_);
    abort_locked();
  }

  std::size_t size() {
    std::lock_guard lock(mutex_);
    return pool_.size();
  }

 private:
  void update_hunger() { hungry_.store(waiting_ > 0 && pool_.empty(), std::memory_order_relaxed); }

  void abort_locked() {
    over_ = true;
    pool_.clear();
    changed_.notify_all();
  }

  /// Every worker waits and every open box is in the pool.
  void checkpoint() {
    on_checkpoint_(pool_);
    pausing_ = false;
    pausing_flag_.store(false, std::memory_order_relaxed);
    if (last_) abort_locked();
    changed_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Box> pool_;
  int workers_;
  CheckpointCallback on_checkpoint_;
  int waiting_ = 0;
  bool over_ = false;
  bool pausing_ = false;
  bool last_ = false;
  std::atomic<bool> hungry_{false};        // mirrors waiting_ > 0 && pool_.empty(), read unlocked
  std::atomic<bool> pausing_flag_{false};  // mirrors pausing_, read unlocked
};

void add(SolverStats& into, const SolverStats& part) {
  into.solution_boxes += part.solution_boxes;
  into.boxes_processed += part.boxes_processed;
  into.empty_boxes += part.empty_boxes;
  into.splits += part.splits;
  into.lps_solved += part.lps_solved;
}

/// What the workers share besides the pool: the callbacks (called one at a time), the
/// totals, and the first failure.
class Shared {
 public:
  Shared(const SolutionCallback& on_solution, const ProgressCallback& on_progress,
         const SolverOptions& options)
      : on_solution_(on_solution),
        on_progress_(on_progress),
        interval_(options.progress_interval),
        checkpoint_interval_(options.on_checkpoint ? options.checkpoint_interval : -1.0) {}

  void solution(const Box& box) {
    std::lock_guard lock(mutex_);
    on_solution_(box);
  }

  /// Adds a worker's counts to the totals (and reports progress or asks for a checkpoint when
  /// it is time).
  void merge(SolverStats& local, BoxPool& pool) {
    std::lock_guard lock(mutex_);
    add(totals_, local);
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

  SolverStats finish() {
    if (error_) std::rethrow_exception(error_);
    totals_.seconds = seconds(started_);
    return totals_;
  }

 private:
  static double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  }

  std::mutex mutex_;
  const SolutionCallback& on_solution_;
  const ProgressCallback& on_progress_;
  double interval_;
  double checkpoint_interval_;  // negative: no checkpoints
  SolverStats totals_;
  std::exception_ptr error_;
  Clock::time_point started_ = Clock::now();
  Clock::time_point last_progress_ = started_;
  Clock::time_point last_checkpoint_ = started_;
};

/// One worker: depth-first on its own stack, giving its oldest (largest) pending box to the
/// pool whenever another worker waits.
void work(const QuadraticSystem& system, const SolverOptions& options, BoxPool& pool,
          Shared& shared) {
  const std::vector<int> measured = measured_sides(system, options);
  SolverStats local;
  std::vector<Box> stack;
  constexpr std::size_t merge_every = 16;  // also how often the limits are checked
  while (std::optional<Box> start = pool.take()) {
    stack.push_back(std::move(*start));
    while (!stack.empty()) {
      if (local.boxes_processed == 0 && shared.limit_reached(options)) {
        // The boxes left go to a last checkpoint; without checkpoints the search just ends.
        pool.request_checkpoint(true);
        if (!pool.pausing()) break;
      }
      if (pool.pausing()) {
        for (Box& box : stack) pool.give(std::move(box));
        stack.clear();
        break;
      }
      Box next = std::move(stack.back());
      stack.pop_back();
      Step step = branch(system, std::move(next), options, measured, local);
      if (step.outcome == Step::Outcome::solution) {
        shared.solution(step.box);
      } else if (step.outcome == Step::Outcome::split) {
        stack.push_back(std::move(step.upper));
        stack.push_back(std::move(step.box));
      }
      if (stack.size() > 1 && pool.hungry()) {
        pool.give(std::move(stack.front()));
        stack.erase(stack.begin());
      }
      if (local.boxes_processed >= merge_every) shared.merge(local, pool);
    }
  }
  shared.merge(local, pool);
}

}  // namespace

SolverStats solve_in_parallel(const QuadraticSystem& system, const SolverOptions& options,
                              const SolutionCallback& on_solution,
                              const ProgressCallback& on_progress) {
  BoxPool pool(start_boxes(system, options), options.threads, options.on_checkpoint);
  Shared shared(on_solution, on_progress, options);
  std::vector<std::thread> workers;
  for (int t = 0; t < options.threads; ++t) {
    workers.emplace_back([&] {
      try {
        work(system, options, pool, shared);
      } catch (...) {
        shared.fail(std::current_exception());
        pool.abort();
      }
    });
  }
  for (auto& w : workers) w.join();
  return shared.finish();
}

}  // namespace singc::detail
