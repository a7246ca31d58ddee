// The crank-rocker's dead-centre configurations, derived by hand (see four_bar_test.cpp):
// crank and coupler aligned, extended (|AC| = a + b = 4) and folded (|AC| = b - a = 2), in both
// assembly modes. Crank a = 1, coupler b = 3, rocker c = 2, ground d = 3.
#pragma once

#include <cmath>
#include <complex>
#include <vector>

namespace singc::testing {

using Vec = std::complex<double>;
struct Configuration {
  double tA, tB, tD;
};

/// C from |AC| = r and |DC| = c, both assembly modes.
inline std::vector<Vec> joint_C(double r) {
  const double d = 3, c = 2;
  const double x = (r * r - c * c + d * d) / (2 * d);
  const double y = std::sqrt(r * r - x * x);
  return {{x, y}, {x, -y}};
}

inline std::vector<Configuration> dead_centres() {
  std::vector<Configuration> out;
  const Vec D(3, 0);
  for (const Vec C : joint_C(4.0)) {  // extended: B on AC, crank and coupler along AC
    const double t = std::arg(C);
    out.push_back({t, t, std::arg(C - D)});
  }
  for (const Vec C : joint_C(2.0)) {  // folded: the crank points away from C
    out.push_back({std::arg(-C), std::arg(C), std::arg(C - D)});
  }
  return out;
}

}  // namespace singc::testing
