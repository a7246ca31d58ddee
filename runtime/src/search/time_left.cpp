// The estimate of the time left from the recent rate of the share explored (time_left.hpp).
#include <singc/time_left.hpp>

#include <cmath>

namespace singc {
namespace {

/// The window of the rate: the samples of the last half of the elapsed time.
constexpr double kRecentShare = 0.5;

}  // namespace

bool TimeLeft::add(const std::string& stage, double seconds, double share) {
  const bool began = stage != stage_;
  if (began) {
    stage_ = stage;
    samples_.clear();
  }
  samples_.push_back({seconds, share});
  // Only the window is ever read: drop what has fallen out of it.
  while (samples_.size() > 2 && samples_[1].seconds <= (1.0 - kRecentShare) * seconds)
    samples_.pop_front();
  return began;
}

std::optional<double> TimeLeft::seconds_left() const {
  if (samples_.size() < 2) return std::nullopt;
  const Sample& now = samples_.back();
  if (now.share >= 1.0) return 0.0;
  const Sample& then = samples_.front();
  const double rate = (now.share - then.share) / (now.seconds - then.seconds);
  if (!(rate > 0.0) || !std::isfinite(rate)) return std::nullopt;
  return (1.0 - now.share) / rate;
}

}  // namespace singc
