// Connected components of a set's boxes: the pieces of a singularity set, found by joining
// boxes that touch, as union-find over a sweep along one side (near-linear for boxes of
// similar size, which is what a search at one sigma gives).
#pragma once

#include <singc/interval.hpp>

#include <vector>

namespace singc {

/// Component ids 0, 1, ... in the order of each component's first box. Two boxes are in one
/// component when a chain of boxes joins them, each touching the next: on every side their
/// intervals, each widened by `tolerance`, overlap. An angle side (angle[k]) is on the circle,
/// as results report angles (lo in (-pi, pi], hi up to lo + 2 pi): [3.1, 3.2] touches
/// [-3.15, -3.0]. Every box has one interval per side, angle.size() sides.
/// The tolerance of a run's components at `sigma`: sigma / 1000. Boxes around one connected
/// piece of a set share its points (a piece crossing a split plane has a point in a solution
/// box on each side), so it only absorbs rounding, and pieces farther apart stay apart.
inline double component_tolerance(double sigma) {
  return sigma * 1e-3;
}

std::vector<int> connected_components(const std::vector<std::vector<Interval>>& boxes,
                                      const std::vector<bool>& angle, double tolerance);

}  // namespace singc
