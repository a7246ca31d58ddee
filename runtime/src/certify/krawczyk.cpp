// The parts of a parametric Krawczyk operator (krawczyk.hpp): the Jacobian's enclosure from the
// system's tables, the split into unknowns and parameters, the image in outward-rounded
// interval arithmetic.
#include "certify/krawczyk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace singc::detail {
namespace {

/// Relative slack that covers the rounding errors of the image's floating-point sums of
/// non-negative terms: a sum of N terms computed in round-to-nearest is off by at most
/// N 2^-53 of itself (Higham's gamma_N), below 1e-10 for the N < 10^5 of any system here.
constexpr double kRoundingSlack = 1e-10;

/// An interval's midpoint and a radius rounded up, so that [mid - rad, mid + rad] holds it.
struct MidRad {
  double mid, rad;
};
MidRad mid_rad(Interval e) {
  const double mid = e.mid();
  return {mid, rounding::up(std::max(e.hi - mid, mid - e.lo))};
}

/// An upper bound of a non-negative floating-point sum's exact value (kRoundingSlack).
double bound(double computed_sum) {
  return rounding::up(computed_sum * (1 + kRoundingSlack) + std::numeric_limits<double>::min());
}

/// Adds column k of Y (row k of Yc, its transpose), times an entry e in midpoint-radius form,
/// to the centres and radii of a product Y v: mid += Y(., k) mid(e), rad += |Y(., k)| (rad(e) +
/// kRoundingSlack |mid(e)|), the latter bounding the former's rounding errors in any order of
/// summation. The sums run over all rows in the inner loop (SIMD lanes).
void add_column(const Matrix& Yc, std::size_t k, MidRad e, double* mid, double* rad) {
  const std::size_t m = Yc.cols;
  const double spread = e.rad + kRoundingSlack * std::abs(e.mid);
  const double* y = &Yc.a[k * m];
  for (std::size_t i = 0; i < m; ++i) {
    mid[i] += y[i] * e.mid;
    rad[i] += std::abs(y[i]) * spread;
  }
}

/// Y v for the point matrix Y, given by its columns (Yc(k, i) = Y(i, k)), and the interval
/// vector v in midpoint-radius form (Rump): the centre Y mid(v) in floating point, the radius
/// |Y| rad(v) plus a bound of the centre's rounding errors (add_column); it encloses Y v for
/// every v in its intervals, for a fraction of the cost of interval products. Zero entries of
/// v (a Jacobian's column has a few non-zeros) add nothing and are skipped.
std::vector<Interval> enclose_product(const Matrix& Yc, const std::vector<Interval>& v) {
  const std::size_t m = Yc.cols;
  std::vector<double> mid(m, 0.0), rad(m, 0.0);
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Interval e = v[k];
    if (!std::isfinite(e.lo) || !std::isfinite(e.hi))
      return std::vector<Interval>(m, Interval::entire());
    if (e.lo == 0 && e.hi == 0) continue;
    add_column(Yc, k, mid_rad(e), mid.data(), rad.data());
  }
  std::vector<Interval> out(m);
  for (std::size_t i = 0; i < m; ++i)
    out[i] = Interval{mid[i], mid[i]} + Interval{-bound(rad[i]), bound(rad[i])};
  return out;
}

/// A's transpose (the inverse's columns, for add_column).
Matrix transpose(const Matrix& A) {
  Matrix T{A.cols, A.rows, std::vector<double>(A.a.size())};
  for (std::size_t i = 0; i < A.rows; ++i)
    for (std::size_t j = 0; j < A.cols; ++j) T(j, i) = A(i, j);
  return T;
}

/// The columns of J (m x n, m <= n) that Gaussian elimination takes as pivots, in pivot order:
/// row k's column forced[k] for the first rows (those of `forced`), then complete pivoting
/// among the columns not `barred`; nullopt when that leaves a rank below m.
std::optional<std::vector<std::size_t>> pivot_columns(Matrix J,
                                                      const std::vector<std::size_t>& forced,
                                                      const std::vector<bool>& barred) {
  double scale = 0;
  for (const double v : J.a) scale = std::max(scale, std::abs(v));
  std::vector<bool> used = barred;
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

/// (Y F(c, P))_i in the centred form Y F(c, p_c) + (Y J_P(c, P)) (P - p_c), row by row; the
/// mean value theorem in p makes it an enclosure. The direct product Y F(c, P) forgets that
/// every F_k moves with the same parameters: on a surface, where the unknowns' sides are just
/// wide enough for the parameters' sweep, it is too wide for the image to fit (the
/// Stewart-Gough slice's J at sigma 2: 373 of 49875 boxes certified with it alone, 15984 with
/// both, in the full quadratic form). On the substituted form, intersecting the two certified
/// one box more than this form alone (the 2-DOF manipulator at sigma 0.01: IO 13318 against
/// 13317; RI, RO, II, the 3-slider's C-space and J at sigma 2 the same boxes) and cost about
/// 5 % of a refining run: dropped.
class YF {
 public:
  YF(const SubstitutedSystem& form, const Linearisation& lin, const Box& at_centre,
     const Box& centre_values) {
    const std::size_t n = form.kept().size(), m = lin.unknowns.size();
    Box at_point = at_centre;
    for (const int p : lin.parameters) {
      const Interval side = at_centre[std::size_t(p)];
      at_point[std::size_t(p)] = {side.mid(), side.mid()};
      offsets_.push_back(side - Interval{side.mid(), side.mid()});
    }
    yf0_ = enclose_product(lin.inverse_columns, form.residuals(form.values(std::move(at_point))));
    // The unknowns at c, the parameters over P.
    const std::vector<Interval> J = form.jacobian(centre_values);
    std::vector<Interval> column(m);
    for (const int p : lin.parameters) {
      for (std::size_t k = 0; k < m; ++k) column[k] = J[k * n + std::size_t(form.position(p))];
      yjp_.push_back(enclose_product(lin.inverse_columns, column));
    }
  }

  Interval operator()(std::size_t i) const {
    Interval sum = yf0_[i];
    for (std::size_t q = 0; q < offsets_.size(); ++q) sum += yjp_[q][i] * offsets_[q];
    return sum;
  }

 private:
  std::vector<Interval> offsets_;           // P - p_c, per parameter
  std::vector<Interval> yf0_;               // Y F(c, p_c)
  std::vector<std::vector<Interval>> yjp_;  // Y J_P(c, P), per parameter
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

std::optional<Linearisation> linearise(const QuadraticSystem& s, const std::vector<double>& point,
                                       const std::vector<int>& parameters) {
  auto form = std::make_shared<const SubstitutedSystem>(s);
  const std::size_t n = form->kept().size(), m = form->rows();
  if (m > n) return std::nullopt;
  Box at_point;
  for (const double v : point) at_point.push_back({v, v});
  const std::vector<Interval> J = form->jacobian(form->values(std::move(at_point)));
  // The products' rows first, each pivoting on the variable it defines: a product is then
  // always an unknown, and the parameters are primary variables. Left to complete pivoting, a
  // defined variable was often a parameter, sweeping the unknowns too wide (a sphere at sigma
  // 0.1: 2132 of 2960 boxes certified, 2728 this way; measured).
  std::vector<std::size_t> rows, forced;
  std::vector<bool> taken(m, false);
  for (std::size_t r = 0; r < m; ++r)
    if (const Product* p = form->product_of(r)) {
      rows.push_back(r);
      forced.push_back(std::size_t(form->position(p->z)));
      taken[r] = true;
    }
  // Likewise a defined variable (w = a column of L^T u) pivots on its own row.
  for (std::size_t v = 0; v < s.variables.size(); ++v) {
    const SystemVariable& variable = s.variables[v];
    if (variable.kind != VariableKind::defined || variable.row < 0 || form->position(int(v)) < 0)
      continue;
    const std::size_t r = std::size_t(variable.row);
    if (r >= m || taken[r]) continue;
    rows.push_back(r);
    forced.push_back(std::size_t(form->position(int(v))));
    taken[r] = true;
  }
  for (std::size_t r = 0; r < m; ++r)
    if (!taken[r]) rows.push_back(r);
  Matrix ordered{m, n, std::vector<double>(m * n)};
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < n; ++j) ordered(i, j) = J[rows[i] * n + j].mid();
  std::vector<bool> barred(n, false);
  for (const int v : parameters) barred[std::size_t(form->position(v))] = true;
  const std::optional<std::vector<std::size_t>> pivots =
      pivot_columns(std::move(ordered), forced, barred);
  if (!pivots) return std::nullopt;
  Linearisation lin;
  for (const std::size_t c : *pivots) lin.unknowns.push_back(form->kept()[c]);
  for (const int v : form->kept())
    if (std::find(lin.unknowns.begin(), lin.unknowns.end(), v) == lin.unknowns.end())
      lin.parameters.push_back(v);
  Matrix Ju{m, m, std::vector<double>(m * m)};
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t k = 0; k < m; ++k)
      Ju(i, k) = J[i * n + std::size_t(form->position(lin.unknowns[k]))].mid();
  std::optional<Matrix> Y = inverse(Ju);
  if (!Y) return std::nullopt;
  lin.inverse = std::move(*Y);
  lin.inverse_columns = transpose(lin.inverse);
  lin.form = std::move(form);
  return lin;
}

std::vector<Interval> krawczyk_image(const Linearisation& lin, const Box& box, bool stop_outside) {
  const SubstitutedSystem& form = *lin.form;
  const std::size_t n = form.kept().size(), m = lin.unknowns.size();
  std::vector<double> centre(m);
  for (std::size_t j = 0; j < m; ++j) centre[j] = box[std::size_t(lin.unknowns[j])].mid();
  // F(c, P): the unknowns at their centre, the parameters over their sides.
  Box at_centre = box;
  for (std::size_t j = 0; j < m; ++j)
    at_centre[std::size_t(lin.unknowns[j])] = {centre[j], centre[j]};
  const Box centre_values = form.values(at_centre);
  const YF yf(form, lin, at_centre, centre_values);
  // J_U over the box, by column, in midpoint-radius form: a residual has a few variables, so
  // each column a few non-zeros, and (Y J_U)_ij sums over those only. Column j adds its share
  // of every row's sum S_i at once:
  //   K_i = c_i - (Y F)_i + sum_j (delta_ij - (Y J_U)_ij) (X_j - c_j), the sum within
  //   [-S_i, S_i], S_i = sum_j |delta_ij - (Y J_U)_ij| r_j: with M = delta - Y mid(J) computed in
  //   floating point, each |entry| is at most |M| + kRoundingSlack (delta + |Y| |mid(J)|) +
  //   |Y| rad(J).
  const std::vector<Interval> J =
      lin.slopes ? form.slopes(form.values(box), centre_values) : form.jacobian(form.values(box));
  const Matrix& Yc = lin.inverse_columns;
  std::vector<double> S(m, 0.0), M(m), slack(m);
  for (std::size_t j = 0; j < m; ++j) {
    const Interval X = box[std::size_t(lin.unknowns[j])];
    if (!std::isfinite(X.lo) || !std::isfinite(X.hi)) return std::vector<Interval>(m, X);
    const double radius =
        rounding::up(std::max(X.hi - centre[j], centre[j] - X.lo));  // of X_j - c_j
    std::fill(M.begin(), M.end(), 0.0);
    std::fill(slack.begin(), slack.end(), 0.0);
    M[j] = 1.0;
    slack[j] = kRoundingSlack;
    const std::size_t column = std::size_t(form.position(lin.unknowns[j]));
    for (std::size_t k = 0; k < m; ++k) {
      const Interval e = J[k * n + column];
      if (e.lo == 0 && e.hi == 0) continue;
      const MidRad entry = mid_rad(e);
      add_column(Yc, k, {-entry.mid, entry.rad}, M.data(), slack.data());  // M -= Y mid(J)
    }
    for (std::size_t i = 0; i < m; ++i) S[i] += (std::abs(M[i]) + slack[i]) * radius;
  }
  std::vector<Interval> K(m);
  for (std::size_t i = 0; i < m; ++i) {
    K[i] = Interval{centre[i], centre[i]} - yf(i) + Interval{-bound(S[i]), bound(S[i])};
    const Interval& X = box[std::size_t(lin.unknowns[i])];
    if (stop_outside && !(X.lo < K[i].lo && K[i].hi < X.hi)) {
      K.resize(i + 1);
      break;
    }
  }
  return K;
}

}  // namespace singc::detail
