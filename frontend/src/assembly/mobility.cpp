// The checks of a linkage's velocity equation at generic configurations: Newton's method
// (minimum-norm steps, so it works on the under-determined loop equations) from seeded random
// starts finds assembled configurations, and the ranks of L and of its blocks there are those
// of the C-space at a regular point. A block that is rank deficient at every configuration
// tried is deficient everywhere, and a set of method.md section 2 would be everything.
#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "assembly/assembly_equations.hpp"
#include "linkage/linkage.hpp"

namespace singc::linkage {
namespace {

/// A random start: angles uniformly in their ranges, coordinates in theirs.
std::vector<double> random_start(const ir::Mechanism& m, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> value(m.quantities.size());
  for (std::size_t q = 0; q < m.quantities.size(); ++q) {
    const double lo = m.at_defaults(m.quantities[q].lo), hi = m.at_defaults(m.quantities[q].hi);
    value[q] = lo + (hi - lo) * unit(random);
  }
  return configuration_at(m, value);
}

/// The rank of a matrix after scaling its rows and columns to unit length, so that lengths in
/// hundreds and unit directions in one L do not decide it.
int rank_of(Eigen::MatrixXd a) {
  if (a.size() == 0) return 0;
  for (Eigen::Index c = 0; c < a.cols(); ++c)
    if (const double n = a.col(c).norm(); n > 0) a.col(c) /= n;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    if (const double n = a.row(r).norm(); n > 0) a.row(r) /= n;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  lu.setThreshold(1e-8);
  return int(lu.rank());
}

Eigen::MatrixXd columns_of(const Eigen::MatrixXd& l, int first, int last) {
  Eigen::MatrixXd out(l.rows(), l.cols() - (last - first));
  Eigen::Index k = 0;
  for (Eigen::Index c = 0; c < l.cols(); ++c)
    if (c < first || c >= last) out.col(k++) = l.col(c);
  return out;
}

/// The loop number of a row "loop K ...", or 0.
int loop_of(const std::string& origin) {
  if (origin.rfind("loop ", 0) != 0) return 0;
  return std::atoi(origin.c_str() + 5);
}

Assembly assess(const ir::Mechanism& m, const Eigen::MatrixXd& l) {
  const ir::VelocityMatrix& L = m.velocity;
  Assembly a;
  a.mobility = int(l.cols()) - rank_of(l);
  std::vector<Eigen::Index> loop_rows;
  int loops = 0;
  for (std::size_t r = 0; r < L.row_origins.size(); ++r)
    if (const int k = loop_of(L.row_origins[r]); k > 0) {
      loop_rows.push_back(Eigen::Index(r));
      loops = std::max(loops, k);
    }
  // Loops one at a time: the first whose rows leave the rank short of the row count.
  for (int k = 1; k <= loops && a.first_dependent_loop < 0; ++k) {
    std::vector<Eigen::Index> upto;
    for (const Eigen::Index r : loop_rows)
      if (loop_of(L.row_origins[r]) <= k) upto.push_back(r);
    Eigen::MatrixXd block(upto.size(), l.cols());
    for (std::size_t i = 0; i < upto.size(); ++i) block.row(Eigen::Index(i)) = l.row(upto[i]);
    if (rank_of(block) < int(upto.size())) a.first_dependent_loop = k;
  }
  a.loop_rows = int(loop_rows.size());
  Eigen::MatrixXd loop_block(loop_rows.size(), l.cols());
  for (std::size_t i = 0; i < loop_rows.size(); ++i)
    loop_block.row(Eigen::Index(i)) = l.row(loop_rows[i]);
  a.loop_rank = rank_of(loop_block);
  const int o = L.output_count, i = L.input_count;
  const Eigen::MatrixXd passive = columns_of(l, 0, o + i);
  if (passive.cols() > 0 && rank_of(passive) < passive.cols()) {
    // The passive columns that move in the kernel of L_P.
    Eigen::FullPivLU<Eigen::MatrixXd> lu(passive);
    lu.setThreshold(1e-8);
    const Eigen::MatrixXd kernel = lu.kernel();
    for (Eigen::Index c = 0; c < kernel.rows(); ++c)
      if (kernel.row(c).norm() > 1e-6) a.idle_columns.push_back(o + i + int(c));
  }
  const Eigen::MatrixXd l_i = columns_of(l, o, o + i), l_o = columns_of(l, 0, o);
  a.forward_everywhere = rank_of(l_i) < std::min(l_i.rows(), l_i.cols());
  a.inverse_everywhere = rank_of(l_o) < std::min(l_o.rows(), l_o.cols());
  return a;
}

/// Keeps what is deficient at both configurations; the mobility is the smaller one (a
/// configuration that happens to be singular has a larger kernel).
Assembly both(const Assembly& a, const Assembly& b) {
  Assembly out = a;
  out.mobility = std::min(a.mobility, b.mobility);
  out.loop_rank = std::max(a.loop_rank, b.loop_rank);
  if (b.first_dependent_loop < 0 || a.first_dependent_loop < 0) out.first_dependent_loop = -1;
  if (b.idle_columns.empty()) out.idle_columns.clear();
  out.forward_everywhere = a.forward_everywhere && b.forward_everywhere;
  out.inverse_everywhere = a.inverse_everywhere && b.inverse_everywhere;
  return out;
}

}  // namespace

Assembly assemble(const ir::Mechanism& m) {
  const AssemblyEquations equations(m);
  const ir::VelocityMatrix& L = m.velocity;
  std::vector<std::vector<NumericPolynomial>> entries(L.entries.rows());
  for (unsigned r = 0; r < L.entries.rows(); ++r)
    for (unsigned c = 0; c < L.entries.cols(); ++c) entries[r].emplace_back(L.entries(r, c), m);
  std::mt19937 random(20261215);  // seeded: the same file always gives the same verdict
  std::vector<Assembly> found;
  for (int start = 0; start < 40 && found.size() < 2; ++start) {
    std::vector<double> x = random_start(m, random);
    if (!equations.solve(x)) continue;
    Eigen::MatrixXd l(L.entries.rows(), L.entries.cols());
    for (unsigned r = 0; r < L.entries.rows(); ++r)
      for (unsigned c = 0; c < L.entries.cols(); ++c) l(r, c) = entries[r][c](x);
    found.push_back(assess(m, l));
  }
  if (found.empty())
    throw CompileError({m.file, 1, 1},
                       "the links cannot be assembled: Newton's method closed no "
                       "loop from 40 random starts; check the lengths");
  return found.size() == 1 ? found[0] : both(found[0], found[1]);
}

}  // namespace singc::linkage
