// solver_main(): the whole program of a generated solver, as one process or, under mpirun,
// as a rank of an MPI job (rank_main.cpp). It is the one place that turns exceptions into
// `error:` lines and exit codes.
#include <singc/aspects.hpp>
#include <singc/certify.hpp>
#include <singc/singular_set.hpp>
#include <singc/solver_main.hpp>

#include <optional>

#include "cli/allocator.hpp"
#include "cli/checkpointed_run.hpp"
#include "cli/clearance_run.hpp"
#include "cli/cli_options.hpp"
#include "cli/cuspidal_run.hpp"
#include "cli/path_run.hpp"
#include "cli/progress_report.hpp"
#include "cli/run_support.hpp"
#include "mpi/mpi_job.hpp"

#include <cstdio>
#include <iostream>

namespace singc {
namespace {

using detail::add_resource_usage;
using detail::bind_system;
using detail::finished;
using detail::open_writer;
using detail::print_error;
using detail::print_summary;

int run_set(const Model& model, const detail::CliOptions& cli) {
  detail::CliOptions options = cli;
  const QuadraticSystem system = bind_system(model, *options.system, options);
  detail::CheckpointedRun checkpoints(model.name, options, system);
  const std::unique_ptr<ResultWriter> writer = open_writer(system, options);
  detail::SolutionWriter write(*writer, system, options.info.certify);
  const std::size_t resumed_solutions =
      checkpoints.replay([&write](const Box& box) { write(box); });
  if (checkpoints.checkpointing()) {
    options.solver.on_checkpoint = [&checkpoints](const std::vector<OpenBox>& open) {
      checkpoints.save(open);
    };
  }
  options.solver.start = checkpoints.take_open();
  detail::ProgressReport report(options.progress, std::cerr);
  SolverStats stats;
  if (checkpoints.finished_before()) {
    stats.explored = ExploredShare::leaving({});
  } else {
    stats = solve(
        system, options.solver,
        [&](const Box& box) {
          write(box);
          checkpoints.found(box);
        },
        report.for_search());
  }
  stats.solution_boxes += resumed_solutions;
  stats.certified_boxes = write.certified();
  add_resource_usage(stats, options.solver.threads);
  writer->finish(stats);
  report.finish("", stats);
  print_summary(system.set, stats);
  checkpoints.finish(stats.complete);
  return finished(stats.complete);
}

int run_all(const Model& model, const detail::CliOptions& options) {
  const detail::AllSystems systems = detail::bind_all_systems(model, options);
  // Boxes are reported over the configuration variables, which every system shares.
  const QuadraticSystem columns = configuration_system(systems.types.front());
  const std::unique_ptr<ResultWriter> writer = open_writer(columns, options);
  detail::ProgressReport report(options.progress, std::cerr);
  const SingularityStats stats = singular_configurations(
      systems.pointers(), options.solver,
      [&writer](const LabelledBox& box) { writer->write_box(box.configuration, box.types); },
      report.for_phases(), systems.workspace_or_null());
  SolverStats total = detail::all_totals(stats);
  add_resource_usage(total, options.solver.threads);
  writer->finish(total);
  report.end_line();
  detail::print_all_summary(stats, total);
  return finished(stats.complete);
}

void print_aspects_summary(const AspectStats& stats, const std::string& boundary) {
  char line[400];
  const SolverStats total = stats.total();
  if (stats.paved_boxes > 0) {
    std::snprintf(line, sizeof line,
                  "aspects: %zu aspects of %s singularities, %zu of %zu boxes free; the paving "
                  "of the free quantities: %zu boxes tested, %zu membership tests; %.2f s",
                  stats.aspects, boundary.c_str(), stats.free_boxes, stats.cspace.solution_boxes,
                  stats.paved_boxes, stats.tests_run, total.seconds);
  } else {
    std::snprintf(
        line, sizeof line,
        "aspects: %zu aspects of %s singularities, %zu of %zu C-space boxes free, %zu of them "
        "charted into the regions; the searches: %zu boxes processed, %zu LPs solved; %zu "
        "tests: %zu boxes processed, %zu LPs solved; %.2f s",
        stats.aspects, boundary.c_str(), stats.free_boxes, stats.cspace.solution_boxes,
        stats.charted, stats.cspace.boxes_processed + stats.boundary.boxes_processed,
        stats.cspace.lps_solved + stats.boundary.lps_solved, stats.tests_run,
        stats.tests.boxes_processed, stats.tests.lps_solved, total.seconds);
  }
  std::cerr << line << detail::explored_summary(total) << std::endl;
  if (stats.may_join.empty()) return;
  std::cerr << "aspects: " << stats.may_join.size()
            << " pairs of regions touch where no common configuration was proven, and may be "
               "one:";
  const std::size_t shown = std::min<std::size_t>(stats.may_join.size(), 10);
  for (std::size_t k = 0; k < shown; ++k)
    std::cerr << " " << stats.may_join[k].first << "-" << stats.may_join[k].second;
  std::cerr << (shown < stats.may_join.size() ? " ..." : "") << std::endl;
}

int run_aspects(const Model& model, const detail::CliOptions& options) {
  // References, not structured bindings: Debian's clang (the sanitized build) does not let a
  // lambda capture those.
  const detail::AspectSystems systems = detail::bind_aspect_systems(model, options);
  const QuadraticSystem& cspace = systems.cspace;
  const QuadraticSystem& boundary = systems.boundary;
  const std::unique_ptr<ResultWriter> writer = open_writer(configuration_system(cspace), options);
  std::vector<ComponentSummary> regions;
  const ResultColumns columns(configuration_system(cspace), false);
  detail::ProgressReport report(options.progress, std::cerr);
  const AspectStats stats = aspects(
      cspace, boundary, options.solver,
      [&](const AspectBox& box) {
        writer->write_box(box.configuration, {{aspect_type(box.status, boundary.set)}, box.aspect});
        if (box.aspect < 0) return;
        std::vector<Interval> sides = columns.intervals(box.configuration);
        sides.resize(columns.quantity_columns());
        add_to_component(regions, box.aspect, sides, {"aspect"});
      },
      report.for_phases());
  writer->write_components(regions);
  SolverStats total = stats.total();
  add_resource_usage(total, options.solver.threads);
  writer->finish(total);
  report.end_line();
  print_aspects_summary(stats, boundary.set);
  return finished(stats.complete);
}

}  // namespace

int solver_main(int argc, char** argv, const Model& model) {
  detail::configure_allocator();
  try {
    if (const std::unique_ptr<detail::MpiJob> job = detail::join_mpi_job(argc, argv))
      return detail::run_job(*job, argc, argv, model);
    const std::optional<detail::CliOptions> options =
        detail::parse_cli(argc, argv, model, std::cout);
    if (!options) return 0;
    detail::CliOptions run = *options;
    const detail::RunStops stops(run.solver);
    if (run.clearance) return detail::run_clearance(model, run);
    if (run.path) return detail::run_path(model, run);
    if (run.ik) return detail::run_ik(model, run);
    if (run.cuspidal) return detail::run_cuspidal(model, run);
    if (run.aspects_cspace != nullptr) return run_aspects(model, run);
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
