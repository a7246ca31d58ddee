// The pieces both programs of a generated solver share (run_support.hpp).
#include "cli/run_support.hpp"

#include <singc/certify.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace singc::detail {
namespace {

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

}  // namespace

std::string explored_summary(const SolverStats& stats) {
  if (stats.explored.whole()) return "; explored 1";
  char text[60];
  // Never rounded up to 1: a share below it says the result is partial.
  std::snprintf(text, sizeof text, "; explored %.6f",
                std::floor(stats.explored.value() * 1e6) / 1e6);
  return text;
}

std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

extern "C" void request_stop(int /*signal*/) {
  stop_requested().store(true);
}

void print_error(const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n') c = ' ';
  }
  std::cerr << "error: " << line << std::endl;
}

int finished(bool complete) {
  if (complete) return 0;
  std::cerr << "incomplete: the search stopped early (time limit, box limit or signal); the "
               "result holds the boxes found until then"
            << std::endl;
  return 3;
}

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
  std::string certified;
  if (stats.certified_boxes)
    certified = "; " + std::to_string(*stats.certified_boxes) + " of " +
                std::to_string(stats.solution_boxes) + " boxes certified";
  std::string refined;
  if (stats.refined_boxes > 0)
    refined = "; " + std::to_string(stats.refined_boxes) + " boxes refined without LPs (" +
              std::to_string(stats.refined_pieces) + " pieces)";
  std::string coarse;
  if (stats.certified_coarse > 0)
    coarse =
        "; " + std::to_string(stats.certified_coarse) + " certified boxes kept wider than sigma";
  std::cerr << set << line << ranks_summary(stats) << certified << refined << coarse
            << explored_summary(stats) << std::endl;
}

SingularitySystems AllSystems::pointers() const {
  SingularitySystems pointers{};
  for (std::size_t t = 0; t < types.size() && t < pointers.size(); ++t) pointers[t] = &types[t];
  return pointers;
}

AllSystems bind_all_systems(const Model& model, const CliOptions& options) {
  AllSystems all;
  all.types.reserve(singularity_types.size());
  for (const SystemModel* system : options.singularity_systems)
    all.types.push_back(bind_system(model, *system, options));
  if (options.workspace_system != nullptr)
    all.workspace = bind_system(model, *options.workspace_system, options);
  return all;
}

SolverStats all_totals(const SingularityStats& stats) {
  SolverStats total = stats.total();
  const std::vector<std::size_t>& per_rank = stats.forward.boxes_per_rank;
  if (per_rank.empty()) return total;
  total.ranks = stats.forward.ranks;
  total.boxes_per_rank.assign(per_rank.size(), 0);
  for (const SolverStats* phase : {&stats.forward, &stats.inverse, &stats.membership}) {
    total.messages += phase->messages;
    for (std::size_t r = 0; r < phase->boxes_per_rank.size() && r < per_rank.size(); ++r)
      total.boxes_per_rank[r] += phase->boxes_per_rank[r];
  }
  return total;
}

void print_all_summary(const SingularityStats& stats, const SolverStats& totals) {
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
                totals.boxes_processed, totals.lps_solved, stats.seconds);
  std::cerr << line << ranks_summary(totals) << explored_summary(totals) << std::endl;
}

std::unique_ptr<ResultWriter> open_writer(const QuadraticSystem& columns,
                                          const CliOptions& options) {
  return options.out.empty() ? make_stream_writer(options.format, columns, options.info, std::cout)
                             : make_file_writer(options.format, columns, options.info, options.out);
}

void SolutionWriter::operator()(const Box& box) {
  BoxRecord record;
  if (certify_) {
    record.certified = certified_in_set(system_, box);
    if (record.certified) ++certified_;
  }
  writer_.write_box(box, record);
}

std::optional<std::size_t> SolutionWriter::certified() const {
  return certify_ ? std::optional(certified_) : std::nullopt;
}

QuadraticSystem bind_system(const Model& model, const SystemModel& system,
                            const CliOptions& options) {
  try {
    QuadraticSystem bound = bind(model, system, options.binding);
    if (options.generic) {
      bound.kernels = nullptr;
      for (QuadraticSystem& part : bound.alternatives) part.kernels = nullptr;
    }
    return bound;
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

AspectSystems bind_aspect_systems(const Model& model, const CliOptions& options) {
  return {bind_system(model, *options.aspects_cspace, options),
          bind_system(model, *options.aspect_boundary, options)};
}

}  // namespace singc::detail
