// Private to the runtime: what is proven of the boundary set over a box of a chart's axes
// (quantity_chart.hpp), for the paving of `aspects` and for `clearance`: absent (its kernel
// matrix of full rank over the box, or interval evaluation), or the sign of det M there.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include "sets/chart_paving.hpp"
#include "sets/kernel_matrix.hpp"
#include "sets/quantity_chart.hpp"

#include <mutex>
#include <optional>
#include <vector>

namespace singc::detail {

class BoundaryOverChart {
 public:
  BoundaryOverChart(const QuantityChart& chart, const QuadraticSystem& cspace,
                    const QuadraticSystem& boundary, const SolverOptions& options);

  /// The paving's test: outside the C-space, free (interval evaluation of the boundary system
  /// or its kernel matrix's full rank over the box), or undecided; for a boundary without a
  /// kernel matrix, the membership test decides at the finest boxes. Thread-safe.
  ChartVerdict operator()(const std::vector<Interval>& sides, bool finest);

  /// The sign of det M over the box, the same at each of its configurations; 0 when not proven
  /// (the boundary may cross, or M is not square).
  int determinant_sign(const std::vector<Interval>& sides) const;
  /// determinant_sign() on a little box around a point of the axes (a relative 1e-9 wide).
  int determinant_sign_at(const std::vector<double>& point) const;

  /// The configuration sides over a box of the axes (a leaf's, for the results).
  Box configuration(const std::vector<Interval>& sides) const;

  bool has_kernel() const { return kernel_.has_value(); }
  SolverStats tests() const;
  std::size_t tests_run() const;

 private:
  /// The boundary system's box with the configuration sides of a C-space box.
  Box walls_over(const Box& box) const;
  /// Whether interval evaluation proves `system` without solutions in `walls` (narrowing it).
  static bool pruned(const QuadraticSystem& system, Box& walls);
  /// Whether it proves so for every alternative of the boundary over the C-space box `box`.
  bool alternatives_pruned(const Box& box) const;
  /// The boundary system's box over `sides` of the axes, its definitions propagated.
  std::optional<Box> boundary_box(const std::vector<Interval>& sides) const;
  /// The kernel matrix's proof over `sides`: its sign (square M) or 1 when regular, 0 when not.
  int kernel_test(const std::vector<Interval>& sides, const Box& walls, bool sign) const;
  std::vector<KernelMatrix::Axis> kernel_axes() const;
  std::vector<bool> fixed_variables() const;

  const QuantityChart& chart_;
  const QuadraticSystem& cspace_;
  const QuadraticSystem& boundary_;
  std::optional<KernelMatrix> kernel_;
  const SolverOptions test_options_;
  const std::vector<int> cspace_configuration_, boundary_configuration_;
  mutable std::mutex mutex_;  // the membership tests' counts, from the paving's workers
  SolverStats tests_;
  std::size_t tests_run_ = 0;
};

}  // namespace singc::detail
