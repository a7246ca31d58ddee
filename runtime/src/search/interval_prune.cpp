// The cheap contractor run before any LP: propagate the definitions over the box and discard
// boxes whose interval residuals exclude zero.
#include <singc/solver.hpp>

namespace singc {
namespace {

/// Outward enclosure of the residuals, from the generated kernels when there are any.
std::vector<Interval> enclose_residuals(const QuadraticSystem& system, const Box& box) {
  if (system.kernels == nullptr) return system.interval_residuals(box);
  std::vector<Interval> residuals(static_cast<std::size_t>(system.kernels->residual_count()));
  system.kernels->interval_evaluate(box.data(), system.parameters.data(), residuals.data());
  return residuals;
}

Interval row_value(const LinearRow& row, const Box& box) {
  Interval sum = 0.0;
  for (const LinearTerm& t : row.terms) {
    sum += Interval(t.coefficient) * box[static_cast<std::size_t>(t.column)];
  }
  return sum - Interval(row.rhs);
}

}  // namespace

bool interval_prune(const QuadraticSystem& system, Box& box) {
  if (is_empty(box) || !propagate_definitions(system, box)) return false;
  // Written as "lo > 0 or hi < 0" (not "!contains(0)") so that a NaN enclosure proves nothing.
  for (const Interval& r : enclose_residuals(system, box)) {
    if (r.lo > 0.0 || r.hi < 0.0) return false;
  }
  for (const LinearRow& row : system.inequalities) {
    if (row_value(row, box).hi < 0.0) return false;
  }
  return true;
}

}  // namespace singc
