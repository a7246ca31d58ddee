// solver_main(): the whole program of a generated solver. It is the one place that turns
// exceptions into `error:` lines and exit codes.
#include <singc/singular_set.hpp>
#include <singc/solver_main.hpp>

#include <sys/resource.h>

#include "checkpoint.hpp"
#include "cli_options.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <thread>

namespace singc {
namespace {

void print_error(const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n') c = ' ';
  }
  std::cerr << "error: " << line << std::endl;
}

void print_progress(const std::string& phase, const SolverStats& stats, std::size_t open_boxes) {
  char line[200];
  std::snprintf(line, sizeof line,
                "progress: %s%s%zu solution boxes, %zu boxes processed, %zu open, %.1f s",
                phase.c_str(), phase.empty() ? "" : ": ", stats.solution_boxes,
                stats.boxes_processed, open_boxes, stats.seconds);
  std::cerr << line << std::endl;
}

/// SIGINT and SIGTERM ask the search to stop. A signal handler can only reach a global; this
/// function-local flag is that one global, created before any handler is installed.
std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

extern "C" void request_stop(int /*signal*/) {
  stop_requested().store(true);
}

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

/// The exit code of a finished run: 0, or 3 (with a line on stderr) when it stopped early.
int finished(bool complete) {
  if (complete) return 0;
  std::cerr << "incomplete: the search stopped early (time limit, box limit or signal); the "
               "result holds the boxes found until then"
            << std::endl;
  return 3;
}

/// The process's CPU time and peak memory, and the thread count, for the reports.
void add_resource_usage(SolverStats& stats, int threads) {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  stats.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  stats.peak_memory_mb = double(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  stats.threads = threads;
}

void print_summary(const std::string& set, const SolverStats& stats) {
  char line[240];
  std::snprintf(line, sizeof line,
                ": %zu solution boxes, %zu boxes processed, %zu LPs solved, %.2f s (%.2f s CPU, "
                "%d threads, %.0f MB peak)",
                stats.solution_boxes, stats.boxes_processed, stats.lps_solved, stats.seconds,
                stats.cpu_seconds, stats.threads, stats.peak_memory_mb);
  std::cerr << set << line << std::endl;
}

void print_all_summary(const SingularityStats& stats) {
  char line[400];
  std::snprintf(line, sizeof line,
                "all: %zu boxes from %zu forward and %zu inverse solution boxes (%zu dropped as "
                "contained, %zu merged), %zu boxes processed, %zu LPs solved; labelling: %zu "
                "membership tests, %zu boxes processed, %zu LPs solved; %zu boxes processed, "
                "%zu LPs solved in all, %.2f s",
                stats.labelled, stats.forward.solution_boxes, stats.inverse.solution_boxes,
                stats.contained, stats.merged,
                stats.forward.boxes_processed + stats.inverse.boxes_processed,
                stats.forward.lps_solved + stats.inverse.lps_solved, stats.membership_tests,
                stats.membership.boxes_processed, stats.membership.lps_solved,
                stats.total().boxes_processed, stats.total().lps_solved, stats.seconds);
  std::cerr << line << std::endl;
}

std::unique_ptr<ResultWriter> open_writer(const QuadraticSystem& columns,
                                          const detail::CliOptions& options) {
  return options.out.empty() ? make_stream_writer(options.format, columns, options.info, std::cout)
                             : make_file_writer(options.format, columns, options.info, options.out);
}

bool progress_wanted(const detail::CliOptions& options) {
  return options.progress || isatty(STDERR_FILENO) != 0;
}

/// Bad parameter values or fixes are usage errors. With --generic the system forgets its
/// generated kernels, so every evaluation goes through its tables.
QuadraticSystem bind_system(const Model& model, const SystemModel& system,
                            const detail::CliOptions& options) {
  try {
    QuadraticSystem bound = bind(model, system, options.binding);
    if (options.generic) bound.kernels = nullptr;
    return bound;
  } catch (const std::invalid_argument& e) {
    throw detail::UsageError(e.what());
  }
}

/// The checkpoint of this run, without its boxes: what a resumed run must match.
detail::Checkpoint checkpoint_header(const Model& model, const detail::CliOptions& options) {
  detail::Checkpoint c;
  c.mechanism = model.name;
  c.set = options.info.set;
  c.sigma = options.solver.sigma;
  c.rho = options.solver.rho;
  c.epsilon = options.binding.epsilon;
  c.parameters = options.binding.parameters;
  c.fixes.assign(options.binding.fixes.begin(), options.binding.fixes.end());
  return c;
}

/// The boxes of an earlier run to continue (--resume), checked against this run's options.
detail::Checkpoint resumed(const detail::Checkpoint& header, const std::string& path) {
  detail::Checkpoint saved;
  try {
    saved = detail::read_checkpoint(path);
  } catch (const std::invalid_argument& e) {
    throw detail::UsageError(std::string("--resume: ") + e.what());
  }
  if (const std::string why = detail::checkpoint_mismatch(saved, header); !why.empty())
    throw detail::UsageError("--resume " + path + ": the checkpoint is of another run (" + why +
                             "); resume it with the options that made it");
  return saved;
}

int run_set(const Model& model, const detail::CliOptions& cli) {
  detail::CliOptions options = cli;
  const QuadraticSystem system = bind_system(model, *options.system, options);
  detail::Checkpoint state = checkpoint_header(model, options);
  if (!options.resume.empty()) state = resumed(state, options.resume);
  const std::unique_ptr<ResultWriter> writer = open_writer(system, options);
  for (const Box& box : state.solutions) writer->write_box(box);
  const std::size_t resumed_solutions = state.solutions.size();
  const bool checkpointing = !options.checkpoint.empty();
  if (checkpointing) {
    options.solver.on_checkpoint = [&state, &options](const std::vector<Box>& open) {
      state.open = open;
      detail::write_checkpoint(options.checkpoint, state);
    };
  }
  const bool finished_before = !options.resume.empty() && state.open.empty();
  options.solver.start = std::move(state.open);
  ProgressCallback progress;
  if (progress_wanted(options)) {
    progress = [](const SolverStats& stats, std::size_t open) { print_progress("", stats, open); };
  }
  SolverStats stats;
  if (!finished_before) {
    stats = solve(
        system, options.solver,
        [&](const Box& box) {
          writer->write_box(box);
          if (checkpointing) state.solutions.push_back(box);
        },
        progress);
  }
  stats.solution_boxes += resumed_solutions;
  add_resource_usage(stats, options.solver.threads);
  writer->finish(stats);
  print_summary(system.set, stats);
  if (checkpointing && stats.complete) {
    std::remove(options.checkpoint.c_str());  // the result is whole: nothing left to resume
  } else if (checkpointing) {
    std::cerr << "checkpoint: the open boxes are saved in " << options.checkpoint
              << "; continue with --resume " << options.checkpoint << std::endl;
  }
  return finished(stats.complete);
}

int run_all(const Model& model, const detail::CliOptions& options) {
  std::vector<QuadraticSystem> systems;
  systems.reserve(singularity_types.size());
  SingularitySystems pointers{};
  for (std::size_t t = 0; t < singularity_types.size(); ++t) {
    systems.push_back(bind_system(model, *options.singularity_systems[t], options));
    pointers[t] = &systems.back();
  }
  // Boxes are reported over the configuration variables, which every system shares.
  const QuadraticSystem columns = configuration_system(systems.front());
  const std::unique_ptr<ResultWriter> writer = open_writer(columns, options);
  const SingularityStats stats = singular_configurations(
      pointers, options.solver,
      [&writer](const LabelledBox& box) { writer->write_box(box.configuration, box.types); },
      progress_wanted(options) ? PhaseProgressCallback(print_progress) : PhaseProgressCallback());
  SolverStats total = stats.total();
  add_resource_usage(total, options.solver.threads);
  writer->finish(total);
  print_all_summary(stats);
  return finished(stats.complete);
}

}  // namespace

int solver_main(int argc, char** argv, const Model& model) {
  try {
    const std::optional<detail::CliOptions> options =
        detail::parse_cli(argc, argv, model, std::cout);
    if (!options) return 0;
    detail::CliOptions run = *options;
    const StopSignals signals;
    const Deadline deadline(run.solver.time_limit);
    run.solver.time_limit = 0.0;  // the deadline covers the whole run instead
    run.solver.stop = &stop_requested();
    return run.system != nullptr ? run_set(model, run) : run_all(model, run);
  } catch (const detail::UsageError& e) {
    print_error(e.what());
    return 2;
  } catch (const std::exception& e) {
    print_error(e.what());
    return 1;
  } catch (...) {
    print_error("unexpected failure");
    return 1;
  }
}

}  // namespace singc
