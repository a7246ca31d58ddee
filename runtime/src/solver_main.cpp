// solver_main(): the whole program of a generated solver, as one process or as a rank of an
// MPI job. It is the one place that turns exceptions into `error:` lines and exit codes.
#include <singc/singular_set.hpp>
#include <singc/solver_main.hpp>

#include <sys/resource.h>

#include "checkpoint.hpp"
#include "cli_options.hpp"
#include "mpi_job.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <sstream>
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

/// What an MPI run adds to the summary: its ranks, messages, and how the boxes spread.
std::string ranks_summary(const SolverStats& stats) {
  if (stats.boxes_per_rank.empty()) return {};
  const auto [fewest, most] =
      std::minmax_element(stats.boxes_per_rank.begin(), stats.boxes_per_rank.end());
  const double per_box =
      stats.boxes_processed == 0 ? 0.0 : double(stats.messages) / double(stats.boxes_processed);
  char line[200];
  std::snprintf(line, sizeof line,
                "; %d ranks, %zu MPI messages (%.3f per box processed), %zu to %zu boxes "
                "processed per rank",
                stats.ranks, stats.messages, per_box, *fewest, *most);
  return line;
}

void print_summary(const std::string& set, const SolverStats& stats) {
  char line[240];
  std::snprintf(line, sizeof line,
                ": %zu solution boxes, %zu boxes processed, %zu LPs solved, %.2f s (%.2f s CPU, "
                "%d threads, %.0f MB peak)",
                stats.solution_boxes, stats.boxes_processed, stats.lps_solved, stats.seconds,
                stats.cpu_seconds, stats.threads, stats.peak_memory_mb);
  std::cerr << set << line << ranks_summary(stats) << std::endl;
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

// Under mpirun every rank parses the same command line and binds the same system; rank 0
// alone writes the result. Mistakes found before the search are agreed on by all ranks and
// reported once; a failure during it ends the whole job (MpiJob::abort).

/// How a rank's setup went, ordered so that the worst wins MpiJob::agree.
enum Severity : int { ready = 0, helped = 1, failed = 2, misused = 3 };

int exit_code(int severity) {
  return severity == failed ? 1 : severity == misused ? 2 : 0;
}

/// What a rank holds before the search: its options and system, and on rank 0 the writer
/// (opened first, so that an unwritable --out fails before hours of work).
struct RankSetup {
  int severity = ready;
  std::string error;  ///< what went wrong, for the `error:` line
  detail::CliOptions options;
  std::optional<QuadraticSystem> system;
  std::unique_ptr<ResultWriter> writer;
};

/// What runs under mpirun: one set; no checkpoints (a snapshot of every rank's boxes and of
/// those in flight is not built yet); without --threads, each node's cores shared among its
/// ranks rather than all of them taken by each.
void fit_options_to_job(detail::CliOptions& options, const detail::MpiJob& job) {
  if (options.system == nullptr)
    throw detail::UsageError(
        "the set 'all' does not run under mpirun; run it as one process, which uses every "
        "core of its machine");
  if (!options.checkpoint.empty() || !options.resume.empty())
    throw detail::UsageError(
        "--checkpoint and --resume do not run under mpirun; run them as one process");
  if (!options.threads_given) options.solver.threads = job.default_threads();
}

RankSetup set_up_rank(const detail::MpiJob& job, int argc, char** argv, const Model& model) {
  RankSetup setup;
  try {
    std::ostringstream elsewhere;  // --help is printed once, by rank 0
    std::optional<detail::CliOptions> options =
        detail::parse_cli(argc, argv, model, job.rank() == 0 ? std::cout : elsewhere);
    if (!options) {
      setup.severity = helped;
      return setup;
    }
    setup.options = std::move(*options);
    fit_options_to_job(setup.options, job);
    setup.system = bind_system(model, *setup.options.system, setup.options);
    if (job.rank() == 0) setup.writer = open_writer(*setup.system, setup.options);
  } catch (const detail::UsageError& e) {
    setup.severity = misused;
    setup.error = e.what();
  } catch (const std::exception& e) {
    setup.severity = failed;
    setup.error = e.what();
  }
  return setup;
}

/// What the ranks must share for their boxes to mix: the system's variables and what shapes
/// the search. Empty for a rank that is not ready.
std::string search_fingerprint(const RankSetup& setup) {
  if (setup.severity != ready) return {};
  const detail::CliOptions& o = setup.options;
  std::string text = o.info.mechanism + " " + o.info.set;
  for (const SystemVariable& variable : setup.system->variables) text += " " + variable.name;
  for (double x : {o.solver.sigma, o.solver.rho, o.binding.epsilon, o.solver.time_limit})
    text += " " + format_number(x);
  text += " max-boxes=" + std::to_string(o.solver.max_boxes) + (o.generic ? " generic" : "");
  for (double p : o.binding.parameters) text += " " + format_number(p);
  for (const auto& [quantity, value] : o.binding.fixes)
    text += " " + std::to_string(quantity) + "=" + format_number(value);
  return text;
}

/// Every rank searches; rank 0 writes every rank's boxes and the summed summary.
int search_on_ranks(detail::MpiJob& job, RankSetup& setup) {
  detail::CliOptions& options = setup.options;
  const StopSignals signals;
  const Deadline deadline(options.solver.time_limit);
  options.solver.time_limit = 0.0;  // the deadline covers the whole run instead
  options.solver.stop = &stop_requested();
  ProgressCallback progress;
  if (job.rank() == 0 && progress_wanted(options)) {
    progress = [](const SolverStats& stats, std::size_t open) {
      print_progress("rank 0", stats, open);
    };
  }
  detail::RankResult mine = job.search(*setup.system, options.solver, progress);
  add_resource_usage(mine.stats, options.solver.threads);
  const SolverStats stats = job.collect(std::move(mine), setup.system->variables.size(),
                                        [&setup](const Box& box) { setup.writer->write_box(box); });
  if (job.rank() != 0) return stats.complete ? 0 : 3;
  setup.writer->finish(stats);
  print_summary(setup.system->set, stats);
  return finished(stats.complete);
}

/// Names a rank other than 0 in an error: rank 0's errors are those of every rank.
std::string where(const detail::MpiJob& job) {
  if (job.rank() == 0) return {};
  return "rank " + std::to_string(job.rank()) + " of " + std::to_string(job.size()) + ": ";
}

int run_job(detail::MpiJob& job, int argc, char** argv, const Model& model) {
  RankSetup setup = set_up_rank(job, argc, argv, model);
  if (!job.same_as_rank_0(search_fingerprint(setup)) && setup.severity == ready) {
    setup.severity = misused;
    setup.error =
        "this rank's search differs from rank 0's (its command line or its solver); every rank "
        "must run the same";
  }
  const detail::JobOutcome outcome = job.agree(setup.severity);
  if (outcome.severity != ready) {
    if (outcome.rank == job.rank() && !setup.error.empty()) print_error(where(job) + setup.error);
    return exit_code(outcome.severity);
  }
  try {
    return search_on_ranks(job, setup);
  } catch (const std::exception& e) {
    job.abort(e.what());
  }
}

}  // namespace

int solver_main(int argc, char** argv, const Model& model) {
  try {
    if (const std::unique_ptr<detail::MpiJob> job = detail::join_mpi_job(argc, argv))
      return run_job(*job, argc, argv, model);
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
