// The mobility check for linkages: Newton's method (minimum-norm steps, so it works on the
// under-determined loop equations) from seeded random starts finds an assembled
// configuration; the kernel of L there has the dimension of the C-space at a regular point.
#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "linkage.hpp"

namespace singc::linkage {
namespace {

using GiNaC::ex;

double value_of(const ex& e, const GiNaC::exmap& at) {
  return GiNaC::ex_to<GiNaC::numeric>(e.subs(at).evalf()).to_double();
}

/// Phi = 0 and cos^2 + sin^2 = 1, with their Jacobian, in the configuration variables.
struct AssemblyEquations {
  std::vector<ex> rows;
  std::vector<std::vector<ex>> jacobian;

  explicit AssemblyEquations(const ir::Mechanism& m) {
    for (const auto& c : m.constraints) rows.push_back(c.polynomial);
    for (std::size_t i = 0; i + 1 < m.configuration.size(); ++i)
      if (m.configuration[i].kind == VariableKind::cosine)
        rows.push_back(GiNaC::pow(m.configuration[i].symbol, 2) +
                       GiNaC::pow(m.configuration[i + 1].symbol, 2) - 1);
    for (const ex& r : rows) {
      jacobian.emplace_back();
      for (const auto& v : m.configuration) jacobian.back().push_back(r.diff(v.symbol));
    }
  }
};

GiNaC::exmap point_of(const ir::Mechanism& m, const Eigen::VectorXd& x) {
  GiNaC::exmap at;
  for (const auto& p : m.parameters) at[p.symbol] = p.default_value;
  for (std::size_t i = 0; i < m.configuration.size(); ++i)
    at[m.configuration[i].symbol] = x[Eigen::Index(i)];
  return at;
}

/// Newton from x; true when it lands on the assembly equations.
bool assemble(const ir::Mechanism& m, const AssemblyEquations& eq, Eigen::VectorXd& x) {
  const auto rows = Eigen::Index(eq.rows.size()), cols = Eigen::Index(m.configuration.size());
  for (int iteration = 0; iteration < 60; ++iteration) {
    const GiNaC::exmap at = point_of(m, x);
    Eigen::VectorXd f(rows);
    Eigen::MatrixXd j(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r) {
      f[r] = value_of(eq.rows[r], at);
      for (Eigen::Index c = 0; c < cols; ++c) j(r, c) = value_of(eq.jacobian[r][c], at);
    }
    if (!f.allFinite()) return false;
    if (f.lpNorm<Eigen::Infinity>() < 1e-11) return true;
    x -= j.completeOrthogonalDecomposition().solve(f);
  }
  return false;
}

}  // namespace

int mobility(const ir::Mechanism& m) {
  const AssemblyEquations eq(m);
  std::mt19937 random(20261215);  // seeded: the same file always gives the same verdict
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int start = 0; start < 40; ++start) {
    Eigen::VectorXd x(m.configuration.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = 3.0 * unit(random);
    if (!assemble(m, eq, x)) continue;
    const GiNaC::exmap at = point_of(m, x);
    const ir::VelocityMatrix& L = m.velocity;
    Eigen::MatrixXd l(L.entries.rows(), L.entries.cols());
    for (unsigned r = 0; r < L.entries.rows(); ++r)
      for (unsigned c = 0; c < L.entries.cols(); ++c) l(r, c) = value_of(L.entries(r, c), at);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(l);
    lu.setThreshold(1e-8);
    return int(l.cols() - lu.rank());
  }
  throw CompileError({m.file, 1, 1},
                     "the links cannot be assembled: Newton's method closed no "
                     "loop from 40 random starts; check the lengths");
}

}  // namespace singc::linkage
