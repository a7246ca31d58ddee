// Trigonometric enclosures: cos/sin over an angle range (for bounds) and atan2 over a
// (cos, sin) box (for reporting angles).
#include <singc/angle.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace singc {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2.0 * std::numbers::pi;
// glibc's cos, sin and atan2 are within an ulp or two; this absolute slack covers that for
// values of magnitude <= 4 with room to spare.
constexpr double trig_slack = 1e-15;

/// Whether [lo, hi] may contain phase + 2 k pi for some integer k. Errs towards true (the
/// test range is widened), which only loosens the enclosure.
bool may_contain(double lo, double hi, double phase) {
  const double slack = 1e-12 * (1.0 + std::abs(lo) + std::abs(hi));
  const double k_lo = std::ceil((lo - slack - phase) / two_pi);
  const double k_hi = std::floor((hi + slack - phase) / two_pi);
  return k_lo <= k_hi;
}

/// Encloses cos(t - shift) over the angle; shift 0 gives cos, shift pi/2 gives sin.
Interval shifted_cos(Interval angle, double shift) {
  if (!(angle.hi - angle.lo < two_pi)) return {-1.0, 1.0};
  const double a = std::cos(angle.lo - shift);
  const double b = std::cos(angle.hi - shift);
  // The shifted endpoints round by an ulp of t, which moves cos by as much.
  const double slack = trig_slack * (2.0 + std::abs(angle.lo) + std::abs(angle.hi));
  // The maximum 1 is at t = shift + 2 k pi, the minimum -1 at t = shift + pi + 2 k pi.
  const double hi = may_contain(angle.lo, angle.hi, shift) ? 1.0 : std::max(a, b) + slack;
  const double lo = may_contain(angle.lo, angle.hi, shift + pi) ? -1.0 : std::min(a, b) - slack;
  return {std::max(lo, -1.0), std::min(hi, 1.0)};
}

}  // namespace

Interval cos_enclosure(Interval angle) {
  return shifted_cos(angle, 0.0);
}

Interval sin_enclosure(Interval angle) {
  return shifted_cos(angle, 0.5 * pi);
}

Interval atan2_enclosure(Interval cosine, Interval sine) {
  if (cosine.contains(0.0) && sine.contains(0.0)) return {-pi, pi};
  // Adding +0.0 turns -0.0 into +0.0, so that atan2(-0.0, c < 0) cannot give -pi.
  const std::array<double, 2> cs = {cosine.lo + 0.0, cosine.hi + 0.0};
  const std::array<double, 2> ss = {sine.lo + 0.0, sine.hi + 0.0};
  // A box that avoids the origin lies in a half-plane, so the extreme angles are at corners.
  // Crossing the negative x axis, atan2 jumps from pi to -pi: measure in (0, 2 pi) instead.
  const bool crosses_cut = cosine.hi < 0.0 && sine.lo < 0.0 && sine.hi >= 0.0;
  double lo = INFINITY, hi = -INFINITY;
  for (double c : cs) {
    for (double s : ss) {
      double t = std::atan2(s, c);
      if (crosses_cut && t < 0.0) t += two_pi;
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
  }
  lo -= trig_slack * (1.0 + std::abs(lo));
  hi += trig_slack * (1.0 + std::abs(hi));
  // Keep lo in (-pi, pi]: a widened lo at or below -pi names the same angles shifted by 2 pi.
  if (lo <= -pi) {
    lo += two_pi;
    hi += two_pi;
  }
  return {lo, hi};
}

}  // namespace singc
