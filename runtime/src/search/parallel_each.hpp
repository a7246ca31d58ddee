// Private to the runtime: independent tasks over a fixed list shared by worker threads, as the
// membership tests of `all` and of `aspects` are, and their shared progress reports.
#pragma once

#include <singc/singular_set.hpp>
#include <singc/solver.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace singc::detail {

/// The workers for `count` tasks on at most `threads`: at least one, at most one per task.
inline std::size_t worker_count(std::size_t count, int threads) {
  return static_cast<std::size_t>(std::max(1, std::min<int>(threads, int(count))));
}

/// Runs task(k, w) for k in [0, count) on worker_count(count, threads) workers (w is the
/// worker, from 0; worker 0 is the calling thread), each taking the next k. A task returns
/// whether it finished: one that did not (a stopped search proves nothing) and a set `stop`
/// end that worker's taking. Returns which tasks finished; the first exception of any task
/// is rethrown once every worker has stopped.
template <class Task>
std::vector<char> for_each_task(std::size_t count, int threads, const std::atomic<bool>* stop,
                                const Task& task) {
  std::vector<char> done(count, false);  // char: written by different threads
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto run = [&](std::size_t w) {
    try {
      for (std::size_t k; (k = next++) < count;) {
        if (stop != nullptr && stop->load()) break;
        if (!task(k, w)) break;
        done[k] = true;
      }
    } catch (...) {
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = count;
    }
  };
  std::vector<std::thread> workers;
  for (std::size_t w = 1; w < worker_count(count, threads); ++w) workers.emplace_back(run, w);
  run(0);
  for (auto& t : workers) t.join();
  if (failure) std::rethrow_exception(failure);
  return done;
}

/// The progress of tasks that threads share (membership tests, one search each): whichever
/// task's search reports, at most one report every `interval` seconds reaches `report`,
/// named "VERB K of N" after the task. Its share explored is the stage's: tasks are taken in
/// order, so task k's search at share s puts the stage at about (k + s) / N; the largest so
/// far is reported, since two workers' tasks report out of turn.
class SharedProgress {
 public:
  SharedProgress(const PhaseProgressCallback& report, double interval, std::string verb,
                 std::size_t tasks)
      : report_(report), interval_(interval), verb_(std::move(verb)), tasks_(tasks) {}

  /// The callback for task k's search; empty when nothing is reported.
  ProgressCallback for_task(std::size_t k) {
    if (!report_) return {};
    return [this, k](const SolverStats& so_far, std::size_t open) {
      const std::lock_guard lock(mutex_);
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_).count() < interval_) return;
      last_ = now;
      const double share = (double(k) + so_far.explored.value()) / double(tasks_);
      shown_ = std::max(shown_, share);
      SolverStats stage = so_far;
      stage.explored = ExploredShare::of_partial(shown_);
      report_(verb_ + " " + std::to_string(k + 1) + " of " + std::to_string(tasks_), stage, open);
    };
  }

 private:
  PhaseProgressCallback report_;
  double interval_;
  std::string verb_;
  std::size_t tasks_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  double shown_ = 0.0;  // the largest stage share reported
};

}  // namespace singc::detail
