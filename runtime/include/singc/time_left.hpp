// The time a search still needs, estimated from the share of it explored so far
// (explored_share.hpp): for progress reports, the solvers' and Python's.
#pragma once

#include <deque>
#include <optional>
#include <string>

namespace singc {

/// The share grows unevenly (empty regions close fast, a set's neighbourhood slowly), so the
/// rate is taken over the recent half of the elapsed time: of the estimators that
/// bench/progress_estimates.py compares on the examples, it predicted the end best
/// (docs/progress.md has the measured errors).
class TimeLeft {
 public:
  /// A sample of `stage` (a run's searches one after another, as progress_stage names them):
  /// `share` explored after `seconds`. A new stage starts its own estimate; returns whether
  /// this sample began one.
  bool add(const std::string& stage, double seconds, double share);
  /// A sample of a run of one search.
  void add(double seconds, double share) { add(stage_, seconds, share); }
  /// The seconds left after the last sample; nothing before the share has grown.
  std::optional<double> seconds_left() const;

 private:
  struct Sample {
    double seconds, share;
  };
  std::string stage_;
  std::deque<Sample> samples_;
};

}  // namespace singc
