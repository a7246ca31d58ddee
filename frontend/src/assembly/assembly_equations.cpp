// Newton's method on the assembly equations (assembly_equations.hpp).
#include "assembly/assembly_equations.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace singc {

std::vector<double> configuration_at(const ir::Mechanism& m, const std::vector<double>& values) {
  std::vector<double> x(m.configuration.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const ir::Variable& v = m.configuration[i];
    const double t = values.at(std::size_t(v.quantity));
    x[i] = v.kind == VariableKind::cosine ? std::cos(t)
           : v.kind == VariableKind::sine ? std::sin(t)
                                          : t;
  }
  return x;
}

AssemblyEquations::AssemblyEquations(const ir::Mechanism& m) : size_(m.configuration.size()) {
  for (const auto& c : m.constraints) rows_.emplace_back(c.polynomial, m);
  for (std::size_t i = 0; i + 1 < m.configuration.size(); ++i)
    if (m.configuration[i].kind == VariableKind::cosine)
      rows_.emplace_back(GiNaC::pow(m.configuration[i].symbol, 2) +
                             GiNaC::pow(m.configuration[i + 1].symbol, 2) - 1,
                         m);
}

bool AssemblyEquations::solve(std::vector<double>& x, const std::vector<bool>& held) const {
  const auto rows = Eigen::Index(rows_.size()), cols = Eigen::Index(size_);
  if (rows == 0) return true;  // a serial chain: every configuration is assembled
  for (int iteration = 0; iteration < 60; ++iteration) {
    Eigen::VectorXd f(rows);
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(rows, cols);
    std::vector<double> gradient(size_);
    for (Eigen::Index r = 0; r < rows; ++r) {
      f[r] = rows_[r](x);
      std::fill(gradient.begin(), gradient.end(), 0.0);
      rows_[r].add_gradient(x, 1.0, gradient.data());
      // A held variable's column stays zero, so the minimum-norm step leaves it alone.
      for (Eigen::Index c = 0; c < cols; ++c)
        if (held.empty() || !held[std::size_t(c)]) j(r, c) = gradient[c];
    }
    if (!f.allFinite()) return false;
    if (f.lpNorm<Eigen::Infinity>() < 1e-10) return true;
    const Eigen::VectorXd step = j.completeOrthogonalDecomposition().solve(f);
    for (Eigen::Index c = 0; c < cols; ++c) x[c] -= step[c];
  }
  return false;
}

}  // namespace singc
