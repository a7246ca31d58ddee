// The parametric Krawczyk test of a solution box (singc/certify.hpp).
#include <singc/certify.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace singc {
namespace {

/// The unknowns' room around a solution box, as a share of each side's width (see certify).
constexpr double kRoom = 0.25;

/// The residuals' Jacobian over a box, entry (r, v) at r * variables + v; zero where a residual
/// does not have the variable.
std::vector<Interval> jacobian_over(const QuadraticSystem& s, const Box& box) {
  const std::size_t n = s.variables.size();
  std::vector<Interval> j(std::size_t(s.residual_count()) * n, Interval{0, 0});
  std::size_t r = 0;
  for (const LinearRow& row : s.equations) {
    for (const LinearTerm& t : row.terms)
      j[r * n + std::size_t(t.column)] += Interval{t.coefficient, t.coefficient};
    ++r;
  }
  for (const Square& q : s.squares) {
    j[r * n + std::size_t(q.y)] += Interval{1, 1};
    j[r * n + std::size_t(q.x)] += Interval{-2, -2} * box[std::size_t(q.x)];
    ++r;
  }
  for (const Product& p : s.products) {
    j[r * n + std::size_t(p.z)] += Interval{1, 1};
    j[r * n + std::size_t(p.x)] -= box[std::size_t(p.y)];
    j[r * n + std::size_t(p.y)] -= box[std::size_t(p.x)];
    ++r;
  }
  return j;
}

/// Whether every inequality a.x >= b holds at every point of the box.
bool inequalities_hold(const QuadraticSystem& s, const Box& box) {
  for (const LinearRow& row : s.inequalities) {
    Interval sum{0, 0};
    for (const LinearTerm& t : row.terms)
      sum += Interval{t.coefficient, t.coefficient} * box[std::size_t(t.column)];
    if (!(sum.lo >= row.rhs)) return false;
  }
  return true;
}

/// A dense row-major matrix, small: the systems have tens of residuals.
struct Matrix {
  std::size_t rows = 0, cols = 0;
  std::vector<double> a;
  double& operator()(std::size_t i, std::size_t j) { return a[i * cols + j]; }
  double operator()(std::size_t i, std::size_t j) const { return a[i * cols + j]; }
};

/// The columns of J (m x n, m <= n) that Gaussian elimination with complete pivoting takes as
/// pivots, in pivot order: a well-conditioned basis; nullopt when J's rank is below m.
std::optional<std::vector<std::size_t>> pivot_columns(Matrix J) {
  double scale = 0;
  for (const double v : J.a) scale = std::max(scale, std::abs(v));
  std::vector<bool> used(J.cols, false);
  std::vector<std::size_t> chosen;
  for (std::size_t k = 0; k < J.rows; ++k) {
    std::size_t row = k, col = 0;
    double best = -1;
    for (std::size_t i = k; i < J.rows; ++i)
      for (std::size_t j = 0; j < J.cols; ++j)
        if (!used[j] && std::abs(J(i, j)) > best) {
          best = std::abs(J(i, j));
          row = i;
          col = j;
        }
    if (!(best > 1e-12 * scale)) return std::nullopt;
    for (std::size_t j = 0; j < J.cols; ++j) std::swap(J(k, j), J(row, j));
    used[col] = true;
    chosen.push_back(col);
    for (std::size_t i = k + 1; i < J.rows; ++i) {
      const double f = J(i, col) / J(k, col);
      for (std::size_t j = 0; j < J.cols; ++j) J(i, j) -= f * J(k, j);
    }
  }
  return chosen;
}

/// The inverse of a square matrix by Gauss-Jordan elimination with partial pivoting; nullopt
/// when it is singular. Approximate: Krawczyk's test is sound for any preconditioner.
std::optional<Matrix> inverse(Matrix A) {
  const std::size_t m = A.rows;
  Matrix X{m, m, std::vector<double>(m * m, 0.0)};
  for (std::size_t i = 0; i < m; ++i) X(i, i) = 1;
  for (std::size_t k = 0; k < m; ++k) {
    std::size_t row = k;
    for (std::size_t i = k + 1; i < m; ++i)
      if (std::abs(A(i, k)) > std::abs(A(row, k))) row = i;
    if (!(std::abs(A(row, k)) > 0)) return std::nullopt;
    for (std::size_t j = 0; j < m; ++j) {
      std::swap(A(k, j), A(row, j));
      std::swap(X(k, j), X(row, j));
    }
    const double pivot = A(k, k);
    for (std::size_t j = 0; j < m; ++j) {
      A(k, j) /= pivot;
      X(k, j) /= pivot;
    }
    for (std::size_t i = 0; i < m; ++i) {
      if (i == k || A(i, k) == 0) continue;
      const double f = A(i, k);
      for (std::size_t j = 0; j < m; ++j) {
        A(i, j) -= f * A(k, j);
        X(i, j) -= f * X(k, j);
      }
    }
  }
  return X;
}

Certificate refused(std::string reason) {
  Certificate c;
  c.reason = std::move(reason);
  return c;
}

}  // namespace

std::vector<double> jacobian_at(const QuadraticSystem& s, const std::vector<double>& x) {
  Box point;
  for (const double v : x) point.push_back({v, v});
  std::vector<double> out;
  for (const Interval& e : jacobian_over(s, point)) out.push_back(e.mid());
  return out;
}

Certificate certify(const QuadraticSystem& s, const Box& solution_box) {
  Box box = solution_box;
  const auto n = std::ptrdiff_t(s.variables.size()), m = std::ptrdiff_t(s.residual_count());
  if (m > n) return refused("more residuals than variables");
  std::vector<double> centre;
  for (const Interval& side : box) {
    if (!std::isfinite(side.lo) || !std::isfinite(side.hi) || !(side.lo < side.hi))
      return refused("a side that is unbounded or a single point");
    centre.push_back(side.mid());
  }
  const Matrix J{std::size_t(m), std::size_t(n), jacobian_at(s, centre)};
  // The best-conditioned m columns are the unknowns; the d others, the parameters.
  const std::optional<std::vector<std::size_t>> pivots = pivot_columns(J);
  if (!pivots) return refused("the Jacobian at the centre has deficient rank");
  std::vector<int> unknowns(pivots->begin(), pivots->end()), parameters;
  for (int v = 0; v < int(n); ++v)
    if (std::find(unknowns.begin(), unknowns.end(), v) == unknowns.end()) parameters.push_back(v);
  Matrix Ju{std::size_t(m), std::size_t(m), std::vector<double>(std::size_t(m * m))};
  for (std::size_t i = 0; i < std::size_t(m); ++i)
    for (std::size_t k = 0; k < std::size_t(m); ++k) Ju(i, k) = J(i, std::size_t(unknowns[k]));
  const std::optional<Matrix> inverted = inverse(Ju);
  if (!inverted) return refused("the Jacobian at the centre has deficient rank");
  const Matrix& Y = *inverted;
  // The unknowns' sides get room around the piece of the set: the parameters sweep a tight
  // hull of it from side to side, so K could at best touch those sides.
  for (const int u : unknowns) {
    Interval& side = box[std::size_t(u)];
    const double pad = kRoom * side.width() + 1e-12 * (1 + std::abs(side.mid()));
    side = {side.lo - pad, side.hi + pad};
  }

  // F(c, P): the unknowns at their centre, the parameters over their sides.
  Box at_centre = box;
  for (const int u : unknowns)
    at_centre[std::size_t(u)] = {centre[std::size_t(u)], centre[std::size_t(u)]};
  const std::vector<Interval> F = s.interval_residuals(at_centre);
  // J_U over the region, by column: a residual has a few variables, so each column a few
  // non-zeros, and (Y J_U)_ij sums over those only.
  const std::vector<Interval> Jbox = jacobian_over(s, box);
  std::vector<std::vector<std::pair<std::size_t, Interval>>> column(static_cast<std::size_t>(m));
  for (std::size_t j = 0; j < std::size_t(m); ++j)
    for (std::size_t k = 0; k < std::size_t(m); ++k) {
      const Interval e = Jbox[k * std::size_t(n) + std::size_t(unknowns[j])];
      if (e.lo != 0 || e.hi != 0) column[j].emplace_back(k, e);
    }
  const auto point = [](double v) { return Interval{v, v}; };
  bool inside = true;
  for (std::size_t i = 0; i < std::size_t(m) && inside; ++i) {
    // K_i = c_i - (Y F)_i + sum_j (delta_ij - (Y J_U)_ij) (X_j - c_j)
    Interval yf{0, 0};
    for (std::size_t k = 0; k < std::size_t(m); ++k) yf += point(Y(i, k)) * F[k];
    const std::size_t ui = std::size_t(unknowns[i]);
    Interval K = point(centre[ui]) - yf;
    for (std::size_t j = 0; j < std::size_t(m); ++j) {
      const std::size_t uj = std::size_t(unknowns[j]);
      Interval mij = point(i == j ? 1.0 : 0.0);
      for (const auto& [k, e] : column[j]) mij -= point(Y(i, k)) * e;
      K += mij * (box[uj] - point(centre[uj]));
    }
    inside = box[ui].lo < K.lo && K.hi < box[ui].hi;
  }
  if (!inside) return refused("the Krawczyk image is not inside the box");
  if (!inequalities_hold(s, box)) return refused("an inequality may fail in the box");
  Certificate c;
  c.certified = true;
  c.parameters = std::move(parameters);
  c.region = std::move(box);
  return c;
}

}  // namespace singc
