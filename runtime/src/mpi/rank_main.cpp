// The program of one rank of an MPI job: every rank parses the same command line and binds
// the same system, the search runs on every rank, and rank 0 alone writes the result.
#include "cli/checkpointed_run.hpp"
#include "cli/progress_report.hpp"
#include "cli/run_support.hpp"
#include "mpi/all_on_ranks.hpp"
#include "mpi/mpi_job.hpp"

#include <iostream>
#include <optional>
#include <sstream>
#include <string>

namespace singc::detail {
namespace {

// Mistakes found before the search are agreed on by all ranks and reported once; a failure
// during it ends the whole job (MpiJob::abort).

/// How a rank's setup went, ordered so that the worst wins MpiJob::agree.
enum Severity : int { ready = 0, helped = 1, failed = 2, misused = 3 };

int exit_code(int severity) {
  return severity == failed ? 1 : severity == misused ? 2 : 0;
}

/// What a rank holds before the search: its options and system, and on rank 0 the checkpoint
/// it resumes and the writer (both opened first, so that a bad --resume or an unwritable
/// --out fails before hours of work).
struct RankSetup {
  int severity = ready;
  std::string error;  ///< what went wrong, for the `error:` line
  detail::CliOptions options;
  std::optional<QuadraticSystem> system;  ///< one set's
  std::optional<detail::AllSystems> all;  ///< `all`'s
  std::optional<detail::CheckpointedRun> checkpoints;
  std::unique_ptr<ResultWriter> writer;

  /// The system whose variables the ranks must share: the set's, or `all`'s forward one.
  const QuadraticSystem& searched() const { return system ? *system : all->types.front(); }
};

/// What runs under mpirun: one set or `all`; without --threads, each node's cores shared among
/// its ranks rather than all of them taken by each.
void fit_options_to_job(detail::CliOptions& options, const detail::MpiJob& job) {
  if (options.aspects_cspace != nullptr)
    throw detail::UsageError(std::string("the set '") +
                             (options.clearance ? "clearance"
                              : options.path    ? "path"
                                                : "aspects") +
                             "' does not run under mpirun; run it as one process, which uses "
                             "every core of its machine");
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
    if (setup.options.system == nullptr) {
      setup.all = detail::bind_all_systems(model, setup.options);
      if (job.rank() == 0)
        setup.writer = open_writer(configuration_system(setup.searched()), setup.options);
    } else {
      setup.system = bind_system(model, *setup.options.system, setup.options);
      if (job.rank() == 0) {
        setup.checkpoints.emplace(model.name, setup.options, *setup.system);
        setup.writer = open_writer(*setup.system, setup.options);
      }
    }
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
  for (const SystemVariable& variable : setup.searched().variables) text += " " + variable.name;
  for (double x : {o.solver.sigma, o.solver.rho, o.binding.epsilon, o.solver.time_limit,
                   o.solver.certified_sigma})
    text += " " + format_number(x);
  text += " max-boxes=" + std::to_string(o.solver.max_boxes) + (o.generic ? " generic" : "");
  // Whether a stop waits for a last checkpoint, and how often rank 0 orders them.
  if (!o.checkpoint.empty()) text += " checkpoints=" + format_number(o.solver.checkpoint_interval);
  for (double p : o.binding.parameters) text += " " + format_number(p);
  for (const auto& [quantity, value] : o.binding.fixes)
    text += " " + std::to_string(quantity) + "=" + format_number(value);
  return text;
}

/// A rank's exit code (3 for an incomplete result), once rank 0 has written the result: mpirun
/// ends every rank as soon as one exits with another code than 0, which must not cut rank 0's
/// writing short.
int after_rank_0(detail::MpiJob& job, bool complete) {
  job.barrier();
  return complete ? 0 : 3;
}

/// Every rank searches; rank 0 writes every rank's boxes as they come, the checkpoints and
/// the summed summary.
int search_on_ranks(detail::MpiJob& job, RankSetup& setup) {
  detail::CliOptions& options = setup.options;
  const detail::RunStops stops(options.solver);
  const bool rank_0 = job.rank() == 0;
  // Rank 0 reports for the job: every rank's counts and share explored.
  detail::ProgressReport report(rank_0 ? options.progress : detail::ProgressMode::none, std::cerr);
  std::optional<detail::SolutionWriter> write;
  detail::DistributedStart start;
  std::size_t resumed_solutions = 0;
  if (rank_0) {
    write.emplace(*setup.writer, *setup.system, options.info.certify);
    resumed_solutions = setup.checkpoints->replay([&write](const Box& box) { (*write)(box); });
    start.resumed = !options.resume.empty();
    start.open = setup.checkpoints->take_open();
  }
  // Every rank knows there are checkpoints (a stop then waits for the last); rank 0 writes.
  if (!options.checkpoint.empty()) {
    options.solver.on_checkpoint = [&setup](const std::vector<OpenBox>& open) {
      if (setup.checkpoints) setup.checkpoints->save(open);
    };
  }
  SolverStats mine = job.search(
      *setup.system, options.solver, start,
      [&](const Box& box) {
        (*write)(box);
        setup.checkpoints->found(box);
      },
      report.for_search());
  add_resource_usage(mine, options.solver.threads);
  SolverStats stats = job.collect(mine);
  if (!rank_0) return after_rank_0(job, stats.complete);
  stats.solution_boxes += resumed_solutions;
  stats.certified_boxes = write->certified();
  setup.writer->finish(stats);
  report.finish("", stats);
  print_summary(setup.system->set, stats);
  setup.checkpoints->finish(stats.complete);
  return after_rank_0(job, finished(stats.complete) == 0);
}

/// `all` on every rank; rank 0 writes the labelled boxes and the job's summary.
int all_on_ranks(detail::MpiJob& job, RankSetup& setup) {
  detail::CliOptions& options = setup.options;
  const detail::RunStops stops(options.solver);
  const bool rank_0 = job.rank() == 0;
  detail::ProgressReport report(rank_0 ? options.progress : detail::ProgressMode::none, std::cerr);
  const SingularityStats stats = detail::all_on_ranks(
      job, setup.all->pointers(), options.solver,
      [&setup](const LabelledBox& box) { setup.writer->write_box(box.configuration, box.types); },
      report.for_phases(), setup.all->workspace_or_null());
  // The job's CPU time and its largest rank's peak memory (collective).
  SolverStats usage;
  add_resource_usage(usage, options.solver.threads);
  const SolverStats job_usage = job.collect(usage);
  if (!rank_0) return after_rank_0(job, stats.complete);
  SolverStats total = detail::all_totals(stats);
  total.threads = options.solver.threads;
  total.cpu_seconds = job_usage.cpu_seconds;
  total.peak_memory_mb = job_usage.peak_memory_mb;
  setup.writer->finish(total);
  report.end_line();
  detail::print_all_summary(stats, total);
  return after_rank_0(job, finished(stats.complete) == 0);
}

/// Names a rank other than 0 in an error: rank 0's errors are those of every rank.
std::string where(const detail::MpiJob& job) {
  if (job.rank() == 0) return {};
  return "rank " + std::to_string(job.rank()) + " of " + std::to_string(job.size()) + ": ";
}

}  // namespace

int run_job(MpiJob& job, int argc, char** argv, const Model& model) {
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
    return setup.all ? all_on_ranks(job, setup) : search_on_ranks(job, setup);
  } catch (const std::exception& e) {
    job.abort(e.what());
  }
}

}  // namespace singc::detail
