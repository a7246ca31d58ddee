// The SET `path`: a path of configurations from one to another through boxes proven free of a
// singularity set (as `aspects` paves them), or the regions that keep the two apart.
#pragma once

#include <singc/quadratic_system.hpp>
#include <singc/singular_set.hpp>
#include <singc/solver.hpp>

#include <cstddef>
#include <map>
#include <vector>

namespace singc {

struct PathQuery {
  /// The two ends: a value per quantity index (angles in radians). The C-space's free
  /// quantities not given are found by Newton's method so that the other given values hold.
  std::map<int, double> from, to;
  /// Keep every waypoint's box at least this far (Euclidean over the free quantities, angles
  /// on the circle) from every box the boundary set may cross.
  double clearance = 0.0;
};

enum class PathOutcome {
  found,      ///< the waypoints join the two ends
  apart,      ///< no path through the paving's free boxes (see PathResult::proven_apart)
  incomplete  ///< a limit of the options stopped the paving first
};

struct PathResult {
  PathOutcome outcome = PathOutcome::incomplete;
  /// One row per waypoint, a value per quantity; the first and last rows the two ends. Angles
  /// are continuous along the path (a turn past pi goes on past it, not back to -pi).
  std::vector<std::vector<double>> waypoints;
  std::vector<double> from, to;          ///< the two ends completed, a value per quantity
  int from_region = -1, to_region = -1;  ///< the regions of `aspects` holding them
  /// The sign of det M at each end, proven (0: not proven, or M is not square). Opposite
  /// proven signs prove that every path between the ends meets the boundary set.
  int from_sign = 0, to_sign = 0;
  bool proven_apart() const { return from_sign != 0 && to_sign != 0 && from_sign != to_sign; }
  std::vector<int> measured;  ///< the free quantities that length and clearance are over
  double length = 0.0;        ///< along the waypoints, over `measured`
  std::size_t boxes_crossed = 0;
  /// No point of the boundary set is nearer the path than this (over `measured`): the least
  /// distance from a box the path crosses to a box the boundary may cross.
  double smallest_clearance = 0.0;
  std::size_t paved_boxes = 0;  ///< boxes the paving tested
  double seconds = 0.0;
};

/// A path on the C-space of `cspace` between query.from and query.to avoiding the set of
/// `boundary`. The free quantities are paved as `aspects` paves them; the path goes through
/// free boxes that share faces, each segment inside one box, waypoints at most options.sigma
/// apart in every quantity. Works on a C-space that is a graph over its free quantities (a
/// serial arm's, a planar R-P-R platform's). Throws std::invalid_argument when it is not, when
/// an end's values do not determine one configuration, or when an end is not proven free of the
/// boundary at this sigma.
PathResult find_path(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                     const PathQuery& query, const SolverOptions& options,
                     const PhaseProgressCallback& on_progress = {});

}  // namespace singc
