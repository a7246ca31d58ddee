// Test helper: configurations of the 3-slider as (yA, yB, xC), checked against result boxes.
#pragma once

#include <array>

#include "run_solver.hpp"

namespace singc::testing {

using SliderPoint = std::array<double, 3>;  // (yA, yB, xC)

/// Whether the point lies in the box, each side widened by `margin`.
inline bool inside(const ResultBox& box, const SliderPoint& p, double margin) {
  const char* names[] = {"yA", "yB", "xC"};
  for (int k = 0; k < 3; ++k) {
    const auto [lo, hi] = box.sides.at(names[k]);
    if (p[k] < lo - margin || p[k] > hi + margin) return false;
  }
  return true;
}

}  // namespace singc::testing
