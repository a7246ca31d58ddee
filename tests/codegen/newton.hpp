// Test helper: points of a system found by Newton's method on its residuals (minimum-norm
// steps, so that it also converges on sets of positive dimension).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include <singc/quadratic_system.hpp>

namespace singc::testing {

/// Newton from `start` with the generated kernels: the point if the residuals fall below
/// `tolerance` within 100 steps, else nothing. It goes on to a thousandth of the tolerance,
/// since at singular solutions (bifurcations) convergence is only linear and a small residual
/// can leave the point far (its square root) from the solution.
inline std::optional<std::vector<double>> newton(const QuadraticSystem& system,
                                                 std::vector<double> x, double tolerance = 1e-12) {
  const SystemModel& k = *system.kernels;
  const int rows = k.residual_count(), n = k.variable_count;
  Eigen::VectorXd r(rows);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J(rows, n);
  for (int step = 0; step < 100; ++step) {
    k.evaluate(x.data(), system.parameters.data(), r.data());
    if (r.lpNorm<Eigen::Infinity>() < 1e-3 * tolerance) break;
    k.jacobian(x.data(), system.parameters.data(), J.data());
    const Eigen::VectorXd dx = J.completeOrthogonalDecomposition().solve(-r);
    if (!dx.allFinite()) return std::nullopt;
    for (int j = 0; j < n; ++j) x[j] += dx[j];
    if (dx.lpNorm<Eigen::Infinity>() < 1e-15) break;
  }
  k.evaluate(x.data(), system.parameters.data(), r.data());
  if (r.lpNorm<Eigen::Infinity>() < tolerance) return x;
  return std::nullopt;
}

/// Whether a point satisfies the system's inequalities and lies in its initial box, up to
/// the rounding Newton leaves (a square at 0 may come out as -1e-17).
inline bool admissible(const QuadraticSystem& system, const std::vector<double>& x) {
  for (std::size_t j = 0; j < x.size(); ++j)
    if (x[j] < system.initial_box[j].lo - 1e-12 || x[j] > system.initial_box[j].hi + 1e-12)
      return false;
  for (const LinearRow& row : system.inequalities) {
    double sum = 0;
    for (const LinearTerm& t : row.terms) sum += t.coefficient * x[t.column];
    if (sum < row.rhs) return false;
  }
  return true;
}

}  // namespace singc::testing
