// What the two programs of a generated solver share, the plain process (solver_main.cpp)
// and the rank of an MPI job (rank_main.cpp): error and summary lines, exit codes, the stops
// of a run, the result writer.
#pragma once

#include "cli/cli_options.hpp"

#include <singc/result_writer.hpp>
#include <singc/singular_set.hpp>
#include <singc/solver.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace singc::detail {

class MpiJob;

/// `error: MESSAGE` on stderr, on one line.
void print_error(const std::string& message);
/// "; explored 1" for a complete search, "; explored 0.417312" (rounded down) for a partial
/// one: the end of each summary line.
std::string explored_summary(const SolverStats& stats);
/// The summary line of a set's search on stderr.
void print_summary(const std::string& set, const SolverStats& stats);
/// The exit code of a finished run: 0, or 3 (with a line on stderr) when it stopped early.
int finished(bool complete);
/// The process's CPU time and peak memory, and the thread count, for the reports.
void add_resource_usage(SolverStats& stats, int threads);
/// The writer of --out (standard output without it), in --format.
std::unique_ptr<ResultWriter> open_writer(const QuadraticSystem& columns,
                                          const CliOptions& options);
/// Writes a search's solution boxes, each with its certificate when asked (--certify), and
/// counts the certified ones.
class SolutionWriter {
 public:
  SolutionWriter(ResultWriter& writer, const QuadraticSystem& system, bool certify)
      : writer_(writer), system_(system), certify_(certify) {}
  void operator()(const Box& box);
  /// The count of certified boxes, or nothing without --certify.
  std::optional<std::size_t> certified() const;

 private:
  ResultWriter& writer_;
  const QuadraticSystem& system_;
  bool certify_;
  std::size_t certified_ = 0;
};

/// The systems of `all`, bound: every type's, in singularity_types order, and the workspace's
/// when the model has joint limits.
struct AllSystems {
  std::vector<QuadraticSystem> types;
  std::optional<QuadraticSystem> workspace;

  SingularitySystems pointers() const;
  const QuadraticSystem* workspace_or_null() const { return workspace ? &*workspace : nullptr; }
};
AllSystems bind_all_systems(const Model& model, const CliOptions& options);

/// SingularityStats::total() with, after an MPI run, the job's ranks, messages and boxes
/// processed per rank over its three phases: the summary of `all` for the result file.
SolverStats all_totals(const SingularityStats& stats);
/// The summary line of `all` on stderr; `totals` are all_totals() with the resource usage.
void print_all_summary(const SingularityStats& stats, const SolverStats& totals);

/// bind() with bad parameter values or fixes as usage errors. With --generic the system
/// forgets its generated kernels, so every evaluation goes through its tables.
QuadraticSystem bind_system(const Model& model, const SystemModel& system,
                            const CliOptions& options);

/// The C-space and the boundary set of `aspects`, `path` and `clearance`, bound.
struct AspectSystems {
  QuadraticSystem cspace, boundary;
};
AspectSystems bind_aspect_systems(const Model& model, const CliOptions& options);

/// The program of one rank of an MPI job (rank_main.cpp): its exit code.
int run_job(MpiJob& job, int argc, char** argv, const Model& model);

/// SIGINT and SIGTERM ask the search to stop. A signal handler can only reach a global; this
/// function-local flag is that one global, created before any handler is installed.
std::atomic<bool>& stop_requested();
/// The handler of both signals: sets the flag.
extern "C" void request_stop(int signal);

/// Installs the stop handlers for its lifetime and restores the previous ones afterwards.
class StopSignals {
 public:
  StopSignals() {
    stop_requested().store(false);
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

/// Sets the stop flag once `seconds` have passed, unless destroyed first: one deadline for
/// the whole run, across the phases of `all`.
class Deadline {
 public:
  explicit Deadline(double seconds) {
    if (seconds <= 0.0) return;
    timer_ = std::thread([this, seconds] {
      std::unique_lock lock(mutex_);
      if (!cancelled_.wait_for(lock, std::chrono::duration<double>(seconds),
                               [this] { return cancel_; })) {
        stop_requested().store(true);
      }
    });
  }
  ~Deadline() {
    {
      std::lock_guard lock(mutex_);
      cancel_ = true;
    }
    cancelled_.notify_all();
    if (timer_.joinable()) timer_.join();
  }
  Deadline(const Deadline&) = delete;
  Deadline& operator=(const Deadline&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable cancelled_;
  bool cancel_ = false;
  std::thread timer_;
};

/// The stops of a whole run, for the object's lifetime: SIGINT, SIGTERM and --time-limit all
/// set the one stop flag, which `options.stop` then points at. The deadline covers the whole
/// run (every phase of `all`), so the searches' own time limit is cleared.
class RunStops {
 public:
  explicit RunStops(SolverOptions& options) : deadline_(hand_over(options)) {}

 private:
  static double hand_over(SolverOptions& options) {
    const double seconds = options.time_limit;
    options.time_limit = 0.0;
    options.stop = &stop_requested();
    return seconds;
  }
  StopSignals signals_;  // first: it clears the flag before the deadline can set it
  Deadline deadline_;
};

}  // namespace singc::detail
