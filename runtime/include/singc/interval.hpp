// Closed intervals of doubles with outward rounding: every operation returns an interval that
// contains the exact result, so bounds derived with it never exclude a true solution.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace singc {

/// A closed interval [lo, hi]. An empty interval has lo > hi (see Interval::empty()).
struct Interval {
  double lo = 0.0;
  double hi = 0.0;

  constexpr Interval() = default;
  constexpr Interval(double point) : lo(point), hi(point) {}  // NOLINT: points convert freely
  constexpr Interval(double low, double high) : lo(low), hi(high) {}

  static Interval empty() { return {1.0, -1.0}; }
  static Interval entire() {
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }

  bool is_empty() const { return !(lo <= hi); }
  double width() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
  bool contains(double v) const { return lo <= v && v <= hi; }
};

namespace rounding {
/// One ulp towards +inf / -inf: enough to cover the half-ulp error of a rounded-to-nearest op.
/// As std::nextafter, by stepping the bit pattern: the library call took 6% of a solver's time.
inline double up(double v) {
  if (!(v < std::numeric_limits<double>::infinity())) return v;  // +inf and NaN stay
  if (v == 0.0) return std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<std::uint64_t>(v);
  return std::bit_cast<double>(v > 0.0 ? bits + 1 : bits - 1);
}
inline double down(double v) {
  return -up(-v);
}
}  // namespace rounding

inline Interval operator+(Interval a, Interval b) {
  return {rounding::down(a.lo + b.lo), rounding::up(a.hi + b.hi)};
}
inline Interval operator-(Interval a) {
  return {-a.hi, -a.lo};
}
inline Interval operator-(Interval a, Interval b) {
  return {rounding::down(a.lo - b.hi), rounding::up(a.hi - b.lo)};
}
inline Interval operator*(Interval a, Interval b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  double lo = p[0], hi = p[0];
  for (double v : p) {
    // 0 * inf is NaN; such a product can be anything, so widen to the whole line.
    if (std::isnan(v)) return Interval::entire();
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {rounding::down(lo), rounding::up(hi)};
}
inline Interval& operator+=(Interval& a, Interval b) {
  return a = a + b;
}
inline Interval& operator-=(Interval& a, Interval b) {
  return a = a - b;
}
inline Interval& operator*=(Interval& a, Interval b) {
  return a = a * b;
}

/// x^2, tighter than x*x when x straddles zero.
inline Interval sqr(Interval a) {
  const double l = a.lo * a.lo, h = a.hi * a.hi;
  // A square is never negative, so rounding its lower bound down stops at 0.
  if (a.lo >= 0) return {std::max(0.0, rounding::down(l)), rounding::up(h)};
  if (a.hi <= 0) return {std::max(0.0, rounding::down(h)), rounding::up(l)};
  return {0.0, rounding::up(std::max(l, h))};
}

inline Interval hull(Interval a, Interval b) {
  if (a.is_empty()) return b;
  if (b.is_empty()) return a;
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}
inline Interval intersect(Interval a, Interval b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

}  // namespace singc
