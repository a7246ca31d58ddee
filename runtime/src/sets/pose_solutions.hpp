// Private to the runtime: the configurations of one pose of a chart's C-space (its tip's
// coordinates held), searched by branch-and-prune and proven as isolated points, for `ik` and
// `cuspidal`.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include "sets/quantity_chart.hpp"

#include <array>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace singc::detail {

/// What a pose gives values to: the tip's coordinates (`output velocity(LINK.P)`), or a link's
/// frame, its origin's coordinates and its rotation's nine entries (a twist's link, from
/// `singc --frames variables`).
struct PoseLayout {
  std::vector<int> quantities;  ///< every quantity the pose gives a value, in index order
  /// The frame's rotation entries r11, r12, ..., r33 as quantity indices, for a frame.
  std::optional<std::array<int, 9>> rotation;
};

/// The C-space with the pose held: each pose coordinate's variable leaves every row, its value
/// moved to the right-hand sides, and keeps a side of two ulps around the value. It is in no
/// row then, so the certificate takes exactly these variables as its parameters and proves
/// isolated configurations of the other ones. A frame's rotation R is held to the pose's R* by
/// three rows instead, linear in R's entries: R*^T R symmetric, so R = R* or R* turned half a
/// turn, and the inequality trace(R*^T R) >= 1 leaves out the half turns (their trace is -1).
/// Nine rows of R = R* would be six too many for a certificate. Without generated kernels
/// (their rows are the C-space's).
QuadraticSystem held_pose(const QuadraticSystem& cspace, const std::map<int, double>& pose,
                          const std::optional<std::array<int, 9>>& rotation = std::nullopt);

/// The pinned variables of held_pose(): the pose's coordinates but a frame's rotation, sorted.
std::vector<int> held_variables(const QuadraticSystem& cspace, const std::map<int, double>& pose,
                                const std::optional<std::array<int, 9>>& rotation);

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

/// The axes a chart may have for its pose to be searched whole. A 6R arm's pose searched at
/// sigma 1e-4 over its 12 cos and sin took over an hour (the UR5e: 1 % explored in 60 s).
inline constexpr std::size_t kMostSearchedAxes = 4;

/// Every configuration of `cspace` (charted by `chart`) whose pose quantities have the values
/// of `pose`: the search at a fine sigma (options' limits and stop flag kept, one thread), its
/// boxes grouped where they touch, each group's hull certified, groups whose certified boxes
/// meet joined and certified again. On a chart of more than kMostSearchedAxes axes, the
/// configurations Newton's method reaches from `start` (a point of the axes, or none) and from
/// random starts, each certified the same way, and never `proven`: there may be others.
PoseSolutions solve_pose(const QuantityChart& chart, const QuadraticSystem& cspace,
                         const std::map<int, double>& pose, const PoseLayout& layout,
                         const SolverOptions& options, const std::vector<double>& start = {});

/// A point of the chart's axes drawn uniformly in their ranges (a whole turn in (-pi, pi)).
std::vector<double> random_axes(const QuantityChart& chart, std::mt19937_64& random);

/// The sides of the chart's axes over a box of the C-space's variables (angles from their cos
/// and sin sides: lo in (-pi, pi], hi may pass pi).
std::vector<Interval> axes_over(const QuantityChart& chart, const QuadraticSystem& cspace,
                                const Box& box);

}  // namespace singc::detail
