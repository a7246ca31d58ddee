// Test helper: the zeros of a function of one variable, found independently of singc by sign
// changes on a fine grid and bisection.
#pragma once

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

}  // namespace singc::testing
