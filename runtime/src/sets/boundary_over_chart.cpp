// BoundaryOverChart (boundary_over_chart.hpp): the boundary system's box over a box of a
// chart's axes, and the kernel matrix's proofs on it.
#include "sets/boundary_over_chart.hpp"

#include <singc/singular_set.hpp>

#include <algorithm>
#include <cmath>

namespace singc::detail {

BoundaryOverChart::BoundaryOverChart(const QuantityChart& chart, const QuadraticSystem& cspace,
                                     const QuadraticSystem& boundary, const SolverOptions& options)
    : chart_(chart),
      cspace_(cspace),
      boundary_(boundary),
      kernel_(KernelMatrix::of(boundary)),
      test_options_(membership_test_options(options)),
      cspace_configuration_(cspace.configuration_variables()),
      boundary_configuration_(boundary.configuration_variables()) {
  if (kernel_) kernel_->move_with(kernel_axes(), fixed_variables());
}

ChartVerdict BoundaryOverChart::operator()(const std::vector<Interval>& sides, bool finest) {
  Box box;
  const QuantityChart::Cover cover = chart_.cover(sides, box);
  if (cover == QuantityChart::Cover::none) return ChartVerdict::outside;
  const ChartVerdict free =
      cover == QuantityChart::Cover::whole ? ChartVerdict::free : ChartVerdict::free_edge;
  Box walls = walls_over(box);
  // Interval evaluation alone proves many boxes free (a system without solutions, 0 = 1).
  if (pruned(boundary_, walls) && alternatives_pruned(box)) return free;
  if (kernel_) return kernel_test(sides, walls, false) != 0 ? free : ChartVerdict::undecided;
  if (!finest) return ChartVerdict::undecided;
  SolverStats work;
  const bool meets =
      has_solution_within(boundary_, project_configuration(cspace_, box), test_options_, work);
  const std::lock_guard lock(mutex_);
  tests_.add_counts(work);
  ++tests_run_;
  // A test cut short (a stop) found nothing, which proves nothing.
  return meets || !work.complete ? ChartVerdict::undecided : free;
}

int BoundaryOverChart::determinant_sign(const std::vector<Interval>& sides) const {
  if (!kernel_) return 0;
  const std::optional<Box> walls = boundary_box(sides);
  return walls ? kernel_test(sides, *walls, true) : 0;
}

int BoundaryOverChart::determinant_sign_at(const std::vector<double>& point) const {
  std::vector<Interval> around;
  for (const double v : point) {
    const double r = 1e-9 * (1 + std::abs(v));
    around.push_back({v - r, v + r});
  }
  return determinant_sign(around);
}

int BoundaryOverChart::kernel_test(const std::vector<Interval>& sides, const Box& walls,
                                   bool sign) const {
  std::vector<double> radius;
  std::vector<Interval> middle;
  for (const Interval& side : sides) {
    middle.emplace_back(side.mid());
    radius.push_back(rounding::up(std::max(side.hi - side.mid(), side.mid() - side.lo)));
  }
  const std::optional<Box> centre = boundary_box(middle);
  const Box* at = centre ? &*centre : nullptr;
  const std::vector<double>* r = centre ? &radius : nullptr;
  if (sign) return kernel_->determinant_sign_over(walls, at, r);
  return kernel_->full_rank_over(walls, at, r) ? 1 : 0;
}

Box BoundaryOverChart::configuration(const std::vector<Interval>& sides) const {
  Box box;
  chart_.enclose(sides, box);
  return project_configuration(cspace_, box);
}

SolverStats BoundaryOverChart::tests() const {
  const std::lock_guard lock(mutex_);
  return tests_;
}

std::size_t BoundaryOverChart::tests_run() const {
  const std::lock_guard lock(mutex_);
  return tests_run_;
}

bool BoundaryOverChart::pruned(const QuadraticSystem& system, Box& walls) {
  return !propagate_definitions(system, walls) || !interval_prune(system, walls);
}

bool BoundaryOverChart::alternatives_pruned(const Box& box) const {
  const Box configuration = project_configuration(cspace_, box);
  for (const QuadraticSystem& part : boundary_.alternatives) {
    Box walls = over_configuration(part, configuration);
    if (!pruned(part, walls)) return false;
  }
  return true;
}

Box BoundaryOverChart::walls_over(const Box& box) const {
  Box walls = boundary_.initial_box;
  for (std::size_t i = 0; i < cspace_configuration_.size(); ++i) {
    Interval& side = walls[std::size_t(boundary_configuration_[i])];
    side = intersect(side, box[std::size_t(cspace_configuration_[i])]);
  }
  return walls;
}

std::optional<Box> BoundaryOverChart::boundary_box(const std::vector<Interval>& sides) const {
  Box box;
  if (!chart_.enclose(sides, box)) return std::nullopt;
  Box walls = walls_over(box);
  if (!propagate_definitions(boundary_, walls)) return std::nullopt;
  return walls;
}

std::vector<KernelMatrix::Axis> BoundaryOverChart::kernel_axes() const {
  const QuantityVariables vars = quantity_variables(boundary_);
  std::vector<KernelMatrix::Axis> axes;
  for (const QuantityChart::Axis& a : chart_.axes()) {
    const auto q = std::size_t(a.quantity);
    axes.push_back({vars.cosine[q], vars.sine[q], vars.value[q]});
  }
  return axes;
}

std::vector<bool> BoundaryOverChart::fixed_variables() const {
  std::vector<bool> fixed(boundary_.variables.size(), false);
  for (std::size_t v = 0; v < fixed.size(); ++v) {
    const SystemVariable& var = boundary_.variables[v];
    fixed[v] = is_configuration(var.kind) && var.quantity >= 0 &&
               boundary_.quantities[std::size_t(var.quantity)].fixed;
  }
  return fixed;
}

}  // namespace singc::detail
