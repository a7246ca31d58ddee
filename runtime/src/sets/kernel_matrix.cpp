// KernelMatrix (kernel_matrix.hpp): M read back from a boundary system's kernel rows, and the
// preconditioned interval test of its column rank over a box.
#include "sets/kernel_matrix.hpp"

#include "system/eigen_dense.hpp"

#include <algorithm>
#include <cmath>

namespace singc::detail {
namespace {

/// Whether each variable depends on a unit: a unit, or a square or product of one.
std::vector<bool> unit_dependence(const QuadraticSystem& s) {
  std::vector<bool> on_unit(s.variables.size(), false);
  for (std::size_t v = 0; v < s.variables.size(); ++v)
    on_unit[v] = s.variables[v].kind == VariableKind::unit;
  // Definitions may chain (a product of a product), in any order: repeat until stable.
  for (bool changed = true; changed;) {
    changed = false;
    const auto mark = [&](int z, bool depends) {
      if (depends && !on_unit[std::size_t(z)]) on_unit[std::size_t(z)] = changed = true;
    };
    for (const Square& q : s.squares) mark(q.y, on_unit[std::size_t(q.x)]);
    for (const Product& p : s.products)
      mark(p.z, on_unit[std::size_t(p.x)] || on_unit[std::size_t(p.y)]);
  }
  return on_unit;
}

/// The configuration variables whose product variable v is (with repeats), or nothing when it
/// involves another kind of variable.
std::optional<std::vector<int>> expansion(const QuadraticSystem& s, int v) {
  const SystemVariable& var = s.variables[std::size_t(v)];
  if (is_configuration(var.kind)) return std::vector<int>{v};
  std::vector<int> operands;
  for (const Square& q : s.squares)
    if (q.y == v) operands = {q.x, q.x};
  for (const Product& p : s.products)
    if (p.z == v) operands = {p.x, p.y};
  if (operands.empty()) return std::nullopt;
  std::vector<int> out;
  for (const int o : operands) {
    const std::optional<std::vector<int>> part = expansion(s, o);
    if (!part) return std::nullopt;
    out.insert(out.end(), part->begin(), part->end());
  }
  return out;
}

/// The magnitude of an interval's widest point.
}  // namespace

/// The coordinates that a row of their own defines, in a row without units: each appears as a
/// term of that row only (as an operand of products elsewhere, freely), the row's other terms
/// expanded into configuration variables.
std::vector<KernelMatrix::Definition> KernelMatrix::coordinate_definitions(
    const QuadraticSystem& s, const std::vector<bool>& on_unit) {
  std::vector<int> uses(s.variables.size(), 0);
  for (const LinearRow& row : s.equations)
    for (const LinearTerm& t : row.terms) ++uses[std::size_t(t.column)];
  std::vector<Definition> out;
  for (const LinearRow& row : s.equations) {
    if (std::any_of(row.terms.begin(), row.terms.end(),
                    [&](const LinearTerm& t) { return on_unit[std::size_t(t.column)]; }))
      continue;
    int own = -1;
    double coefficient = 0.0;
    for (const LinearTerm& t : row.terms)
      if (s.variables[std::size_t(t.column)].kind == VariableKind::coordinate &&
          uses[std::size_t(t.column)] == 1 && t.coefficient != 0.0)
        own = t.column, coefficient = t.coefficient;
    if (own < 0) continue;
    Definition d{own, coefficient, {}};
    bool expanded = true;
    for (const LinearTerm& t : row.terms) {
      if (t.column == own) continue;
      std::optional<std::vector<int>> factors = expansion(s, t.column);
      if (!factors)
        expanded = false;
      else
        d.terms.emplace_back(t.coefficient, std::move(*factors));
    }
    if (expanded) out.push_back(std::move(d));
  }
  return out;
}

namespace {

/// The magnitude of an interval's widest point.
double magnitude(Interval a) {
  return std::max(std::abs(a.lo), std::abs(a.hi));
}

}  // namespace

std::optional<KernelMatrix> KernelMatrix::of(const QuadraticSystem& boundary) {
  // M of full rank rules out the system's solutions, not its alternatives'.
  if (!boundary.alternatives.empty()) return std::nullopt;
  KernelMatrix m;
  std::vector<int> column(boundary.variables.size(), -1);
  for (std::size_t v = 0; v < boundary.variables.size(); ++v) {
    const VariableKind kind = boundary.variables[v].kind;
    if (kind == VariableKind::slack || kind == VariableKind::defined) return std::nullopt;
    if (kind != VariableKind::unit) continue;
    column[v] = int(m.units_.size());
    m.units_.push_back(int(v));
  }
  if (m.units_.empty()) return std::nullopt;
  const std::vector<bool> on_unit = unit_dependence(boundary);

  // What each variable is as a term of M u: (column, factor), factor -1 for a unit itself.
  struct Shape {
    int column = -1, factor = -1;
    bool unit_square = false;
  };
  std::vector<Shape> shape(boundary.variables.size());
  for (std::size_t v = 0; v < column.size(); ++v)
    if (column[v] >= 0) shape[v].column = column[v];
  for (const Square& q : boundary.squares)
    if (column[std::size_t(q.x)] >= 0) shape[std::size_t(q.y)].unit_square = true;
  for (const Product& p : boundary.products) {
    const int cx = column[std::size_t(p.x)], cy = column[std::size_t(p.y)];
    if (cx >= 0 && !on_unit[std::size_t(p.y)]) shape[std::size_t(p.z)] = {cx, p.y, false};
    if (cy >= 0 && !on_unit[std::size_t(p.x)]) shape[std::size_t(p.z)] = {cy, p.x, false};
  }

  for (const LinearRow& row : boundary.equations) {
    const bool touches_units =
        std::any_of(row.terms.begin(), row.terms.end(),
                    [&](const LinearTerm& t) { return on_unit[std::size_t(t.column)]; });
    if (!touches_units) continue;
    const bool norm_row = std::all_of(row.terms.begin(), row.terms.end(), [&](const LinearTerm& t) {
      return shape[std::size_t(t.column)].unit_square;
    });
    if (norm_row) continue;
    if (row.rhs != 0.0) return std::nullopt;
    std::vector<Term> terms;
    for (const LinearTerm& t : row.terms) {
      const Shape& sh = shape[std::size_t(t.column)];
      if (sh.column < 0) return std::nullopt;  // a term without a unit, or of two units
      std::vector<int> factors;
      if (sh.factor >= 0) factors = expansion(boundary, sh.factor).value_or(std::vector<int>{});
      terms.push_back({sh.column, sh.factor, t.coefficient, std::move(factors)});
    }
    m.rows_.push_back(std::move(terms));
  }
  if (m.rows_.empty()) return std::nullopt;
  m.definitions_ = coordinate_definitions(boundary, on_unit);
  return m;
}

std::vector<Interval> KernelMatrix::over(const Box& box) const {
  const std::size_t k = columns();
  std::vector<Interval> a(rows() * k, Interval(0.0));
  for (std::size_t r = 0; r < rows(); ++r)
    for (const Term& t : rows_[r]) {
      const Interval factor = t.factor < 0 ? Interval(1.0) : box[std::size_t(t.factor)];
      a[r * k + std::size_t(t.column)] += Interval(t.coefficient) * factor;
    }
  return a;
}

void KernelMatrix::move_with(const std::vector<Axis>& axes, const std::vector<bool>& constant) {
  motion_.assign(constant.size(), Motion{});
  for (std::size_t v = 0; v < constant.size(); ++v)
    if (constant[v]) motion_[v].kind = Motion::constant;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const Axis& x = axes[a];
    if (x.cosine >= 0) motion_[std::size_t(x.cosine)] = {Motion::cosine, int(a), x.sine};
    if (x.sine >= 0) motion_[std::size_t(x.sine)] = {Motion::sine, int(a), x.cosine};
    if (x.value >= 0) motion_[std::size_t(x.value)] = {Motion::value, int(a), -1};
  }
  // A defined coordinate moves when every factor of its row does (none itself defined).
  for (std::size_t d = 0; d < definitions_.size(); ++d) {
    const Definition& def = definitions_[d];
    if (motion_[std::size_t(def.variable)].kind != Motion::unknown) continue;
    bool moves = true;
    for (const auto& [a, factors] : def.terms)
      for (const int f : factors) {
        const Motion::Kind kind = motion_[std::size_t(f)].kind;
        moves = moves && kind != Motion::unknown && kind != Motion::defined;
      }
    if (moves) motion_[std::size_t(def.variable)] = {Motion::defined, -1, int(d)};
  }
  centred_ = true;
  for (const std::vector<Term>& row : rows_)
    for (const Term& t : row) {
      if (t.factor >= 0 && t.factors.empty()) centred_ = false;
      for (const int f : t.factors)
        if (motion_[std::size_t(f)].kind == Motion::unknown) centred_ = false;
    }
}

Interval KernelMatrix::variable_derivative(const Box& box, int v, int axis) const {
  const Motion& m = motion_[std::size_t(v)];
  switch (m.kind) {
    case Motion::cosine:
      return m.axis == axis ? -box[std::size_t(m.partner)] : Interval(0.0);
    case Motion::sine:
      return m.axis == axis ? box[std::size_t(m.partner)] : Interval(0.0);
    case Motion::value:
      return Interval(m.axis == axis ? 1.0 : 0.0);
    case Motion::defined: {
      // a_w w + sum_t a_t x_t = b: dw = -(1 / a_w) sum_t a_t dx_t.
      const Definition& def = definitions_[std::size_t(m.partner)];
      Interval sum(0.0);
      for (const auto& [a, factors] : def.terms)
        sum += Interval(a) * product_derivative(box, factors, axis);
      const double inverse = -1.0 / def.own;
      // -1 / a_w is rounded: enclose it.
      return sum * Interval(rounding::down(inverse), rounding::up(inverse));
    }
    case Motion::constant:
    case Motion::unknown:
      break;
  }
  return Interval(0.0);
}

Interval KernelMatrix::product_derivative(const Box& box, const std::vector<int>& factors,
                                          int axis) const {
  // The product rule: d(f_1 ... f_n) = sum_i f_1 .. df_i .. f_n.
  Interval sum(0.0);
  for (std::size_t i = 0; i < factors.size(); ++i) {
    Interval term = variable_derivative(box, factors[i], axis);
    if (term.lo == 0.0 && term.hi == 0.0) continue;
    for (std::size_t j = 0; j < factors.size(); ++j)
      if (j != i) term *= box[std::size_t(factors[j])];
    sum += term;
  }
  return sum;
}

std::vector<Interval> KernelMatrix::derivative_over(const Box& box, int axis) const {
  const std::size_t k = columns();
  std::vector<Interval> d(rows() * k, Interval(0.0));
  for (std::size_t r = 0; r < rows(); ++r)
    for (const Term& t : rows_[r])
      d[r * k + std::size_t(t.column)] +=
          Interval(t.coefficient) * product_derivative(box, t.factors, axis);
  return d;
}

namespace {

/// Y A for a point matrix Y (k x m) and an interval matrix A (m x k), outward rounded.
std::vector<Interval> times(const Eigen::MatrixXd& y, const std::vector<Interval>& a,
                            std::size_t k) {
  const auto m = std::size_t(y.cols());
  std::vector<Interval> g(k * k, Interval(0.0));
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j)
      for (std::size_t r = 0; r < m; ++r)
        g[i * k + j] += Interval(y(Eigen::Index(i), Eigen::Index(r))) * a[r * k + j];
  return g;
}

/// Whether a non-negative matrix (upper bounds, k x k) has spectral radius below 1: a
/// positive v with A v < v componentwise, tried with v = 1 (the maximum row norm) and then
/// along the power iteration (a Perron vector, which rows of unequal scale need).
bool spectral_radius_below_one(const std::vector<double>& a, std::size_t k) {
  std::vector<double> v(k, 1.0), next(k);
  for (int round = 0; round < 12; ++round) {
    bool below = true;
    double largest = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      double sum = 0.0;
      for (std::size_t j = 0; j < k; ++j)
        sum = rounding::up(sum + rounding::up(a[i * k + j] * v[j]));
      next[i] = sum;
      below = below && sum < v[i];
      largest = std::max(largest, sum);
    }
    if (below) return true;
    if (!(largest > 0.0) || !std::isfinite(largest)) return false;
    // The next guess: A v, kept positive (a zero row would otherwise stall it) and scaled.
    for (std::size_t i = 0; i < k; ++i) v[i] = std::max(next[i] / largest, 1e-12);
  }
  return false;
}

/// The sign of the determinant of a square point matrix (row-major, k x k), by Gaussian
/// elimination in interval arithmetic with partial pivoting: 0 when a pivot may be zero.
int determinant_sign(std::vector<double> entries, std::size_t k) {
  std::vector<Interval> a(entries.begin(), entries.end());
  int sign = 1;
  for (std::size_t c = 0; c < k; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < k; ++r)
      if (magnitude(a[r * k + c]) > magnitude(a[pivot * k + c])) pivot = r;
    if (pivot != c) {
      for (std::size_t j = 0; j < k; ++j) std::swap(a[c * k + j], a[pivot * k + j]);
      sign = -sign;
    }
    const Interval p = a[c * k + c];
    if (p.contains(0.0)) return 0;
    if (p.hi < 0) sign = -sign;
    for (std::size_t r = c + 1; r < k; ++r) {
      // Row r minus f times row c, with f = a_rc / p enclosed: every matrix the intervals hold
      // keeps its determinant's sign through the same steps.
      const Interval q = a[r * k + c];
      const Interval f =
          p.lo > 0
              ? Interval(std::min(q.lo / p.lo, q.lo / p.hi), std::max(q.hi / p.lo, q.hi / p.hi))
              : Interval(std::min(q.hi / p.lo, q.hi / p.hi), std::max(q.lo / p.lo, q.lo / p.hi));
      const Interval widened{rounding::down(f.lo), rounding::up(f.hi)};
      for (std::size_t j = c; j < k; ++j) a[r * k + j] -= widened * a[c * k + j];
    }
  }
  return sign;
}

}  // namespace

int KernelMatrix::determinant_sign_over(const Box& box, const Box* centre,
                                        const std::vector<double>* radius) const {
  if (rows() != columns()) return 0;
  const std::optional<std::vector<double>> y = preconditioner_if_regular(box, centre, radius);
  return y ? determinant_sign(*y, columns()) : 0;
}

bool KernelMatrix::full_rank_over(const Box& box, const Box* centre,
                                  const std::vector<double>* radius) const {
  return preconditioner_if_regular(box, centre, radius).has_value();
}

std::optional<std::vector<double>> KernelMatrix::preconditioner_if_regular(
    const Box& box, const Box* centre, const std::vector<double>* radius) const {
  const std::size_t m = rows(), k = columns();
  if (m < k) return std::nullopt;
  const bool use_centre = centred_ && centre != nullptr && radius != nullptr;
  const std::vector<Interval> a = over(box);
  const std::vector<Interval> at_centre = use_centre ? over(*centre) : a;
  Eigen::MatrixXd mid(m, k);
  for (std::size_t e = 0; e < m * k; ++e) {
    const Interval v = at_centre[e];
    if (!std::isfinite(v.lo) || !std::isfinite(v.hi)) return std::nullopt;
    mid(Eigen::Index(e / k), Eigen::Index(e % k)) = v.mid();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(mid);
  if (qr.rank() < Eigen::Index(k)) return std::nullopt;
  // Any Y serves the proof; the least-squares inverse makes Y M close to I where M is regular.
  const Eigen::MatrixXd y = qr.solve(Eigen::MatrixXd::Identity(Eigen::Index(m), Eigen::Index(m)));
  std::vector<Interval> g = times(y, a, k);
  if (use_centre) {
    std::vector<Interval> centred = times(y, at_centre, k);
    for (std::size_t axis = 0; axis < radius->size(); ++axis) {
      const double r = (*radius)[axis];
      if (r == 0.0) continue;
      const std::vector<Interval> slope = times(y, derivative_over(box, int(axis)), k);
      for (std::size_t e = 0; e < k * k; ++e) centred[e] += slope[e] * Interval(-r, r);
    }
    for (std::size_t e = 0; e < k * k; ++e) g[e] = intersect(g[e], centred[e]);
  }
  std::vector<double> deviation(k * k);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) {
      const Interval e = Interval(i == j ? 1.0 : 0.0) - g[i * k + j];
      if (e.is_empty())
        return std::nullopt;  // enclosures that miss each other: rounding, not a proof
      deviation[i * k + j] = magnitude(e);
    }
  if (!spectral_radius_below_one(deviation, k)) return std::nullopt;
  std::vector<double> out(k * m);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t r = 0; r < m; ++r) out[i * m + r] = y(Eigen::Index(i), Eigen::Index(r));
  return out;
}

}  // namespace singc::detail
