// Private to the runtime: the configurations of one pose of a chart's C-space (its tip's
// coordinates held), searched by branch-and-prune and proven as isolated points, for `ik` and
// `cuspidal`.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include "sets/quantity_chart.hpp"

#include <map>
#include <string>
#include <vector>

namespace singc::detail {

/// The C-space with the pose held: each pose quantity's variable leaves every row, its value
/// moved to the right-hand sides, and keeps a side of two ulps around the value. It is in no
/// row then, so the certificate takes exactly these variables as its parameters and proves
/// isolated configurations of the other ones. Without generated kernels (their rows are the
/// C-space's).
QuadraticSystem held_pose(const QuadraticSystem& cspace, const std::map<int, double>& pose);

struct PoseSolution {
  /// One side per variable: the certificate's region, or the hull of the search's boxes.
  Box box;
  bool certified = false;
  /// The solution's point on the chart's axes: Newton's, inside the box.
  std::vector<double> axes;
};

struct PoseSolutions {
  std::vector<PoseSolution> solutions;
  /// Every solution, each once: the search complete, each of its boxes in a certified box,
  /// the certified boxes pairwise apart.
  bool proven = false;
  std::string reason;  ///< why not proven
  SolverStats search;
};

/// Every configuration of `cspace` (charted by `chart`) whose pose quantities have the values
/// of `pose`: the search at a fine sigma (options' limits and stop flag kept, one thread), its
/// boxes grouped where they touch, each group's hull certified, groups whose certified boxes
/// meet joined and certified again.
PoseSolutions solve_pose(const QuantityChart& chart, const QuadraticSystem& cspace,
                         const std::map<int, double>& pose, const SolverOptions& options);

/// The sides of the chart's axes over a box of the C-space's variables (angles from their cos
/// and sin sides: lo in (-pi, pi], hi may pass pi).
std::vector<Interval> axes_over(const QuantityChart& chart, const QuadraticSystem& cspace,
                                const Box& box);

}  // namespace singc::detail
