// The parts of a parametric Krawczyk operator (krawczyk.hpp): the Jacobian's enclosure from the
// system's tables, the split into unknowns and parameters, the image in outward-rounded
// interval arithmetic.
#include "certify/krawczyk.hpp"

#include <algorithm>
#include <cmath>

namespace singc::detail {
namespace {

/// a * e, outward rounded: two products where an interval product takes four (the image's
/// preconditioner entries are points).
Interval scaled(double a, Interval e) {
  const double x = a * e.lo, y = a * e.hi;
  if (std::isnan(x) || std::isnan(y)) return Interval::entire();
  return {rounding::down(std::min(x, y)), rounding::up(std::max(x, y))};
}

/// The columns of J (m x n, m <= n) that Gaussian elimination takes as pivots, in pivot order:
/// row k's column forced[k] for the first rows (those of `forced`), then complete pivoting;
/// nullopt when J's rank is below m.
std::optional<std::vector<std::size_t>> pivot_columns(Matrix J,
                                                      const std::vector<std::size_t>& forced) {
  double scale = 0;
  for (const double v : J.a) scale = std::max(scale, std::abs(v));
  std::vector<bool> used(J.cols, false);
  std::vector<std::size_t> chosen;
  for (std::size_t k = 0; k < J.rows; ++k) {
    std::size_t row = k, col = 0;
    double best = -1;
    if (k < forced.size()) {
      col = forced[k];
      best = used[col] ? -1 : std::abs(J(k, col));
    } else {
      for (std::size_t i = k; i < J.rows; ++i)
        for (std::size_t j = 0; j < J.cols; ++j)
          if (!used[j] && std::abs(J(i, j)) > best) {
            best = std::abs(J(i, j));
            row = i;
            col = j;
          }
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

/// (Y F(c, P))_i in the centred form Y F(c, p_c) + (Y J_P(c, P)) (P - p_c), row by row. The
/// direct product Y F(c, P) forgets that every F_k moves with the same parameters: on a
/// surface, where the unknowns' sides are just wide enough for the parameters' sweep, it is
/// too wide for the image to fit (the Stewart-Gough slice's J at sigma 2: 373 of 49875 boxes
/// certified with it alone, 15984 with both; measured). The mean value theorem in p makes this
/// form an enclosure.
class YF {
 public:
  YF(const QuadraticSystem& s, const Linearisation& lin, const Box& at_centre)
      : lin_(lin), n_(s.variables.size()), m_(lin.unknowns.size()) {
    Box at_point = at_centre;
    for (const int p : lin.parameters) {
      const Interval side = at_centre[std::size_t(p)];
      at_point[std::size_t(p)] = {side.mid(), side.mid()};
      offsets_.push_back(side - Interval{side.mid(), side.mid()});
    }
    f0_ = s.interval_residuals(at_point);
    jp_ = jacobian_over(s, at_centre);  // the unknowns at c, the parameters over P
  }

  Interval operator()(std::size_t i) const {
    const Matrix& Y = lin_.inverse;
    Interval sum{0, 0};
    for (std::size_t k = 0; k < m_; ++k) sum += scaled(Y(i, k), f0_[k]);
    for (std::size_t q = 0; q < lin_.parameters.size(); ++q) {
      Interval yj{0, 0};  // (Y J_P)_iq
      for (std::size_t k = 0; k < m_; ++k) {
        const Interval e = jp_[k * n_ + std::size_t(lin_.parameters[q])];
        if (e.lo != 0 || e.hi != 0) yj += scaled(Y(i, k), e);
      }
      sum += yj * offsets_[q];
    }
    return sum;
  }

 private:
  const Linearisation& lin_;
  std::size_t n_, m_;
  std::vector<Interval> offsets_;  // P - p_c, per parameter
  std::vector<Interval> f0_;       // F(c, p_c)
  std::vector<Interval> jp_;       // J over (c, P)
};

}  // namespace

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

bool inequalities_hold(const QuadraticSystem& s, const Box& box) {
  for (const LinearRow& row : s.inequalities) {
    Interval sum{0, 0};
    for (const LinearTerm& t : row.terms)
      sum += Interval{t.coefficient, t.coefficient} * box[std::size_t(t.column)];
    if (!(sum.lo >= row.rhs)) return false;
  }
  return true;
}

std::optional<Linearisation> linearise(const QuadraticSystem& s, const std::vector<double>& point) {
  const std::size_t n = s.variables.size(), m = std::size_t(s.residual_count());
  const std::vector<double> entries = jacobian_at(s, point);
  // The definitions' rows first, each pivoting on the variable it defines: a square or a product
  // is then always an unknown, and the parameters are primary variables. Left to complete
  // pivoting, a square was often a parameter, sweeping the unknowns too wide (a sphere at sigma
  // 0.1: 2132 of 2960 boxes certified, 2728 this way; measured).
  const std::size_t linear = s.equations.size();
  std::vector<std::size_t> rows, forced;
  for (const Square& q : s.squares) forced.push_back(std::size_t(q.y));
  for (const Product& p : s.products) forced.push_back(std::size_t(p.z));
  for (std::size_t r = linear; r < m; ++r) rows.push_back(r);
  for (std::size_t r = 0; r < linear; ++r) rows.push_back(r);
  Matrix ordered{m, n, std::vector<double>(m * n)};
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < n; ++j) ordered(i, j) = entries[rows[i] * n + j];
  const std::optional<std::vector<std::size_t>> pivots = pivot_columns(std::move(ordered), forced);
  if (!pivots) return std::nullopt;
  Linearisation lin;
  lin.unknowns.assign(pivots->begin(), pivots->end());
  for (int v = 0; v < int(n); ++v)
    if (std::find(lin.unknowns.begin(), lin.unknowns.end(), v) == lin.unknowns.end())
      lin.parameters.push_back(v);
  Matrix Ju{m, m, std::vector<double>(m * m)};
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t k = 0; k < m; ++k) Ju(i, k) = entries[i * n + std::size_t(lin.unknowns[k])];
  std::optional<Matrix> Y = inverse(Ju);
  if (!Y) return std::nullopt;
  lin.inverse = std::move(*Y);
  return lin;
}

std::vector<Interval> krawczyk_image(const QuadraticSystem& s, const Linearisation& lin,
                                     const Box& box, bool stop_outside) {
  const std::size_t n = s.variables.size(), m = lin.unknowns.size();
  const Matrix& Y = lin.inverse;
  std::vector<double> centre(m);
  for (std::size_t j = 0; j < m; ++j) centre[j] = box[std::size_t(lin.unknowns[j])].mid();
  // F(c, P): the unknowns at their centre, the parameters over their sides.
  Box at_centre = box;
  for (std::size_t j = 0; j < m; ++j)
    at_centre[std::size_t(lin.unknowns[j])] = {centre[j], centre[j]};
  const std::vector<Interval> F = s.interval_residuals(at_centre);
  const YF centred(s, lin, at_centre);
  // J_U over the box, by column: a residual has a few variables, so each column a few
  // non-zeros, and (Y J_U)_ij sums over those only.
  const std::vector<Interval> J = jacobian_over(s, box);
  std::vector<std::vector<std::pair<std::size_t, Interval>>> column(m);
  for (std::size_t j = 0; j < m; ++j)
    for (std::size_t k = 0; k < m; ++k) {
      const Interval e = J[k * n + std::size_t(lin.unknowns[j])];
      if (e.lo != 0 || e.hi != 0) column[j].emplace_back(k, e);
    }
  const auto point = [](double v) { return Interval{v, v}; };
  std::vector<Interval> K(m);
  for (std::size_t i = 0; i < m; ++i) {
    // K_i = c_i - (Y F)_i + sum_j (delta_ij - (Y J_U)_ij) (X_j - c_j)
    Interval yf{0, 0};
    for (std::size_t k = 0; k < m; ++k) yf += scaled(Y(i, k), F[k]);
    // Both enclose (Y F(c, p))_i over P, so their intersection does (never empty but for
    // rounding, when either will do).
    const Interval both = intersect(yf, centred(i));
    if (!both.is_empty()) yf = both;
    K[i] = point(centre[i]) - yf;
    for (std::size_t j = 0; j < m; ++j) {
      Interval mij = point(i == j ? 1.0 : 0.0);
      for (const auto& [k, e] : column[j]) mij -= scaled(Y(i, k), e);
      K[i] += mij * (box[std::size_t(lin.unknowns[j])] - point(centre[j]));
    }
    const Interval& X = box[std::size_t(lin.unknowns[i])];
    if (stop_outside && !(X.lo < K[i].lo && K[i].hi < X.hi)) {
      K.resize(i + 1);
      break;
    }
  }
  return K;
}

}  // namespace singc::detail
