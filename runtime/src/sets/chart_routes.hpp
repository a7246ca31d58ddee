// Private to the runtime: a chart's C-space paved once as `aspects` paves it, and what `path`
// and `cuspidal` ask of that paving: the region of a configuration, the sign of det M there, a
// path of waypoints through free boxes between two configurations.
#pragma once

#include <singc/path.hpp>

#include "sets/boundary_over_chart.hpp"
#include "sets/chart_paving.hpp"
#include "sets/quantity_chart.hpp"

#include <set>
#include <string>
#include <vector>

namespace singc::detail {

class ChartRoutes {
 public:
  /// Paves the chart's axes against `boundary` (options.sigma, its limits and threads).
  ChartRoutes(const QuantityChart& chart, const QuadraticSystem& cspace,
              const QuadraticSystem& boundary, const SolverOptions& options,
              const PhaseProgressCallback& on_progress);

  /// False when a limit of the options stopped the paving first.
  bool complete() const { return paving_.complete; }
  std::size_t tests() const { return paving_.tests; }

  /// The free leaf holding the point p of the axes. Throws std::invalid_argument, naming the
  /// point `end`, when none does (it may be singular, on the C-space's edge, or unpaved).
  std::size_t free_leaf(const std::vector<double>& p, const std::string& end) const;
  int region_of_leaf(std::size_t leaf) const { return paving_.leaves[leaf].region; }
  /// The region that holds every configuration over `sides` (a box of the axes, angles within
  /// the cuts or a turn away): every leaf the box meets is free and in that region. -1 when a
  /// leaf it meets is not, or the leaves lie in several regions.
  int region_over(const std::vector<Interval>& sides) const;
  /// region_over(), and where `sides` meet leaves the paving left undecided, a finer paving
  /// of those leaves (sigma / 4): the region whose free leaves share a face with the fine free
  /// boxes joined to `sides`, when there is exactly one; -1 otherwise. A configuration near
  /// the singular set is so located without paving everything finer.
  int region_near(const std::vector<Interval>& sides);
  /// The proven sign of det M at a point of the axes (0: not proven).
  int sign_at(const std::vector<double>& p) const { return tester_.determinant_sign_at(p); }
  /// The proven sign of det M over a box of the axes, the same at each of its points (0: not
  /// proven).
  int sign_over(const std::vector<Interval>& sides) const {
    return tester_.determinant_sign(sides);
  }

  /// The waypoints from `from` to `to` (points of the axes in free leaves of one region,
  /// free_leaf()) through leaves at least `clearance` from every leaf the boundary may cross:
  /// fills out's waypoints, length, boxes crossed and smallest clearance, and returns found,
  /// or apart when no chain of such leaves joins them.
  PathOutcome route(const std::vector<double>& from, const std::vector<double>& to,
                    double clearance, PathResult& out) const;

 private:
  /// The rings of undecided leaves region_near() paves at most, the most leaves, and what
  /// fine_region() says when the fine free boxes around the sides reach no coarse free leaf.
  static constexpr int kRings = 3;
  static constexpr std::size_t kMostUndecided = 16;
  static constexpr int kUnreached = -2;
  /// The coarse region the finer paving of `undecided` (leaf indices) joins `sides` to, -1
  /// when none or several, kUnreached when its free boxes around them reach no free leaf.
  /// The coarse regions of free leaves that meet `sides` count as reached.
  int fine_region(const std::vector<Interval>& sides, const std::vector<std::size_t>& undecided,
                  const std::set<int>& coarse);

  /// visit(leaf, index) for each leaf that meets `sides` (closed boxes, turns wrapped), in
  /// index order.
  template <class Visit>
  void each_leaf_meeting(const std::vector<Interval>& sides, const Visit& visit) const;

  const QuantityChart& chart_;
  const QuadraticSystem& cspace_;
  double sigma_;
  SolverOptions fine_;  ///< the finer paving's options
  BoundaryOverChart tester_;
  ChartPaving paving_;
  /// Leaf indices sorted on their first side's lower end, and the widest first side: the
  /// leaves a box may meet are a window of them.
  std::vector<std::size_t> by_first_;
  double widest_first_ = 0.0;
};

}  // namespace singc::detail
