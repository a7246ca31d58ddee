// The SET `clearance`: how far a configuration is from the nearest configuration of a
// singularity set (method.md section 8), as a proven interval, by a best-first branch and bound
// on the distance rather than by computing the whole set.
#pragma once

#include <singc/interval.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include <cstddef>
#include <map>
#include <vector>

namespace singc {

struct ClearanceQuery {
  /// The configuration: a value per quantity index (angles in radians).
  std::map<int, double> at;
  /// The quantities the distance is measured over (Euclidean, angles on the circle); the
  /// others move freely. Empty: the chart's free quantities whose role is input, or all of
  /// them when none is.
  std::vector<int> over;
};

struct ClearanceResult {
  /// lower <= the distance <= upper, upper - lower <= sigma when complete; upper is infinite
  /// when no point of the boundary was proven (none within the search, or none at all).
  double lower = 0.0;
  double upper = 0.0;
  /// The nearest configuration found, a value per quantity (the free ones; the others as the
  /// middle of their enclosure); empty when none was found.
  std::vector<double> nearest;
  std::vector<int> over;  ///< the quantities measured over
  std::size_t boxes = 0;  ///< boxes taken from the queue
  bool complete = true;   ///< false when a limit of the options stopped it first
  double seconds = 0.0;
};

/// The clearance of query.at from the set of `boundary` on the C-space of `cspace`. Each box of
/// the free quantities, nearest first: dropped when the boundary is proven absent from it (its
/// kernel matrix of full rank), proven to hold a boundary point when det M has opposite proven
/// signs at two of its points (the segment between them crosses the set: upper bound, the
/// box's farthest point), split otherwise. The lower bound is the nearest box still open, so
/// no boundary point is nearer. Works on a C-space that is a graph over its free quantities (a
/// serial arm's, a planar R-P-R platform's) with a square kernel matrix; a crossing is proven
/// only over boxes the C-space covers whole. Throws std::invalid_argument otherwise, and for
/// a query that misses a quantity of `over` or names one that is not free.
ClearanceResult clearance(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                          const ClearanceQuery& query, const SolverOptions& options);

}  // namespace singc
