// Test helpers: the zeros of a function of one variable, found independently of singc by sign
// changes on a fine grid and bisection, and whether a function of two changes sign near a box.
#pragma once

#include <utility>
#include <vector>

namespace singc::testing {

/// The zeros of f on [lo, hi] where it changes sign, to rounding (n grid steps).
template <class F>
std::vector<double> zeros(F f, double lo, double hi, int n = 20000) {
  std::vector<double> out;
  double a = lo, fa = f(a);
  for (int k = 1; k <= n; ++k) {
    const double b = lo + (hi - lo) * k / n, fb = f(b);
    if (fa * fb < 0) {
      double l = a, h = b, fl = fa;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (l + h), fm = f(mid);
        if (fl * fm <= 0) {
          h = mid;
        } else {
          l = mid;
          fl = fm;
        }
      }
      out.push_back(0.5 * (l + h));
    }
    a = b;
    fa = fb;
  }
  return out;
}

/// Whether f(a, b) takes both signs (or 0) on the box [a.first, a.second] x [b.first,
/// b.second] grown by `margin` on every side, sampled on a 9 x 9 grid: a box of a curve where f
/// vanishes is within `margin` of a zero.
template <class F>
bool takes_both_signs(F f, std::pair<double, double> a, std::pair<double, double> b,
                      double margin) {
  bool positive = false, negative = false;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) {
      const double v = f(a.first - margin + (a.second - a.first + 2 * margin) * i / 8,
                         b.first - margin + (b.second - b.first + 2 * margin) * j / 8);
      positive = positive || v >= 0;
      negative = negative || v <= 0;
    }
  return positive && negative;
}

}  // namespace singc::testing
