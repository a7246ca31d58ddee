// The progress reports of a solver run (progress_report.hpp).
#include "cli/progress_report.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

#include <nlohmann/json.hpp>

namespace singc::detail {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

ProgressReport::ProgressReport(ProgressMode mode, std::ostream& out) : mode_(mode), out_(out) {}

ProgressReport::~ProgressReport() {
  end_line();
}

void ProgressReport::finish(const std::string& phase, const SolverStats& stats) {
  // The last line's rate is the whole run's (under MPI the reports before counted rank 0's
  // boxes only, the final stats every rank's).
  last_seconds_ = 0.0;
  last_boxes_ = 0;
  report(phase, stats, 0);
  end_line();
}

ProgressCallback ProgressReport::for_search(const std::string& phase) {
  if (mode_ == ProgressMode::none) return {};
  return [this, phase](const SolverStats& stats, std::size_t open) { report(phase, stats, open); };
}

PhaseProgressCallback ProgressReport::for_phases() {
  if (mode_ == ProgressMode::none) return {};
  return [this](const std::string& phase, const SolverStats& stats, std::size_t open) {
    report(phase, stats, open);
  };
}

void ProgressReport::end_line() {
  if (!line_open_) return;
  out_ << "\n" << std::flush;
  line_open_ = false;
}

void ProgressReport::report(const std::string& phase, const SolverStats& stats,
                            std::size_t open_boxes) {
  if (mode_ == ProgressMode::none) return;
  const double share = stats.explored.value();
  if (time_left_.add(progress_stage(phase), stats.seconds, share)) {
    // A new search: its own line, its own estimate and rate.
    end_line();
    last_seconds_ = 0.0;
    last_boxes_ = 0;
  }
  const std::optional<double> left = time_left_.seconds_left();
  const double elapsed = stats.seconds - last_seconds_;
  const double rate = elapsed > 0.0 ? double(stats.boxes_processed - last_boxes_) / elapsed : 0.0;
  last_seconds_ = stats.seconds;
  last_boxes_ = stats.boxes_processed;
  if (mode_ == ProgressMode::bar) draw_bar(phase, stats, share, left, rate);
  if (mode_ == ProgressMode::lines) write_line(phase, stats, open_boxes, share, left, rate);
  if (mode_ == ProgressMode::json) write_json(phase, stats, open_boxes, share, left, rate);
}

void ProgressReport::draw_bar(const std::string& phase, const SolverStats& stats, double share,
                              std::optional<double> left, double rate) {
  const int filled = static_cast<int>(std::floor(share * kBarWidth));
  std::string bar(static_cast<std::size_t>(kBarWidth), ' ');
  for (int k = 0; k < filled; ++k) bar[static_cast<std::size_t>(k)] = '=';
  if (filled < kBarWidth) bar[static_cast<std::size_t>(filled)] = '>';
  char line[300];
  std::snprintf(line, sizeof line,
                "%s%s[%s] %5.1f %%  %zu solution boxes  %.0f boxes/s  %s  %s left", phase.c_str(),
                phase.empty() ? "" : " ", bar.c_str(), 100.0 * share, stats.solution_boxes, rate,
                clock_text(stats.seconds).c_str(), clock_text(left).c_str());
  // Back to the line's start, the new text, and the rest of the old line erased.
  out_ << "\r" << line << "\x1b[K" << std::flush;
  line_open_ = true;
}

void ProgressReport::write_line(const std::string& phase, const SolverStats& stats,
                                std::size_t open, double share, std::optional<double> left,
                                double rate) {
  char line[300];
  std::snprintf(line, sizeof line,
                "progress: %s%s%.1f %% explored, %zu solution boxes, %zu boxes processed, %zu "
                "open, %.0f boxes/s, %.1f s, %s left",
                phase.c_str(), phase.empty() ? "" : ": ", 100.0 * share, stats.solution_boxes,
                stats.boxes_processed, open, rate, stats.seconds, clock_text(left).c_str());
  out_ << line << std::endl;
}

void ProgressReport::write_json(const std::string& phase, const SolverStats& stats,
                                std::size_t open, double share, std::optional<double> left,
                                double rate) {
  nlohmann::json line = {{"phase", phase},
                         {"seconds", stats.seconds},
                         {"explored", share},
                         {"solution_boxes", stats.solution_boxes},
                         {"boxes_processed", stats.boxes_processed},
                         {"open", open},
                         {"boxes_per_second", rate},
                         {"seconds_left", nullptr}};
  if (left) line["seconds_left"] = *left;
  out_ << line.dump() << std::endl;
}

std::string clock_text(std::optional<double> seconds) {
  if (!seconds || !std::isfinite(*seconds) || *seconds < 0.0) return "-";
  const auto whole = static_cast<long long>(std::llround(*seconds));
  char text[40];
  if (whole >= 3600)
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", whole / 3600, whole / 60 % 60,
                  whole % 60);
  else
    std::snprintf(text, sizeof text, "%lld:%02lld", whole / 60, whole % 60);
  return text;
}

}  // namespace singc::detail
