// solver_main(): the whole program of a generated solver. It is the one place that turns
// exceptions into `error:` lines and exit codes.
#include <singc/solver_main.hpp>

#include "cli_options.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace singc {
namespace {

void print_error(const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n') c = ' ';
  }
  std::cerr << "error: " << line << std::endl;
}

void print_progress(const SolverStats& stats, std::size_t open_boxes) {
  char line[160];
  std::snprintf(line, sizeof line,
                "progress: %zu solution boxes, %zu boxes processed, %zu open, %.1f s",
                stats.solution_boxes, stats.boxes_processed, open_boxes, stats.seconds);
  std::cerr << line << std::endl;
}

void print_summary(const std::string& set, const SolverStats& stats) {
  char line[160];
  std::snprintf(line, sizeof line,
                ": %zu solution boxes, %zu boxes processed, %zu LPs solved, %.2f s",
                stats.solution_boxes, stats.boxes_processed, stats.lps_solved, stats.seconds);
  std::cerr << set << line << std::endl;
}

int run(const QuadraticSystem& system, const detail::CliOptions& options) {
  const std::unique_ptr<ResultWriter> writer =
      options.out.empty() ? make_stream_writer(options.format, system, options.info, std::cout)
                          : make_file_writer(options.format, system, options.info, options.out);
  const bool progress = options.progress || isatty(STDERR_FILENO) != 0;
  const SolverStats stats = solve(
      system, options.solver, [&writer](const Box& box) { writer->write_box(box); },
      progress ? ProgressCallback(print_progress) : ProgressCallback());
  writer->finish(stats);
  print_summary(system.set, stats);
  return 0;
}

}  // namespace

int solver_main(int argc, char** argv, const Model& model) {
  try {
    const std::optional<detail::CliOptions> options =
        detail::parse_cli(argc, argv, model, std::cout);
    if (!options) return 0;
    QuadraticSystem system;
    try {
      system = bind(model, *options->system, options->binding);
    } catch (const std::invalid_argument& e) {
      throw detail::UsageError(e.what());  // bad parameter values or fixes are usage errors
    }
    return run(system, *options);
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
