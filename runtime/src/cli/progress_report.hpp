// Private to the runtime: how a solver shows a long run's progress on stderr: a bar redrawn
// in place on a terminal, plain lines, or one JSON object per line, each with the share of the
// search explored and an estimate of the time left.
#pragma once

#include "cli/cli_options.hpp"

#include <singc/singular_set.hpp>
#include <singc/solver.hpp>
#include <singc/time_left.hpp>

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>

namespace singc::detail {

/// Reports the progress of one run's searches (the phases of `all` and `aspects` each start
/// their own estimate). Not thread-safe: the searches call their callbacks one at a time.
class ProgressReport {
 public:
  ProgressReport(ProgressMode mode, std::ostream& out);
  /// Ends a bar's line, so that what follows starts on its own.
  ~ProgressReport();
  ProgressReport(const ProgressReport&) = delete;
  ProgressReport& operator=(const ProgressReport&) = delete;

  /// Reports the search of `phase` (empty for a run of one set) at `stats`.
  void report(const std::string& phase, const SolverStats& stats, std::size_t open_boxes);
  /// A last report of a finished search (its final share), and the end of a bar's line.
  void finish(const std::string& phase, const SolverStats& stats);
  /// Ends a bar's line; the next report starts a new one.
  void end_line();

  /// The callbacks of a search of `phase`, and of the phases of a run: empty when nothing is
  /// reported, so that the search does not gather reports for nothing.
  ProgressCallback for_search(const std::string& phase = "");
  PhaseProgressCallback for_phases();

 private:
  void draw_bar(const std::string& phase, const SolverStats& stats, double share,
                std::optional<double> left, double rate);
  void write_line(const std::string& phase, const SolverStats& stats, std::size_t open,
                  double share, std::optional<double> left, double rate);
  void write_json(const std::string& phase, const SolverStats& stats, std::size_t open,
                  double share, std::optional<double> left, double rate);

  ProgressMode mode_;
  std::ostream& out_;
  TimeLeft time_left_;  // of the stage (progress_stage) of the last report
  double last_seconds_ = 0.0;
  std::size_t last_boxes_ = 0;
  bool line_open_ = false;  // a bar is drawn and its line not ended
};

/// "1:02:03", "2:03", or "-" for nothing.
std::string clock_text(std::optional<double> seconds);

}  // namespace singc::detail
