// The generic, table-driven evaluation of a QuadraticSystem: the reference that generated
// kernels are checked against, and the fallback for systems built by hand.
#include <singc/quadratic_system.hpp>

#include <cmath>

namespace singc {
namespace {

double dot(const LinearRow& row, const std::vector<double>& x) {
  double sum = 0.0;
  for (const LinearTerm& t : row.terms)
    sum += t.coefficient * x[static_cast<std::size_t>(t.column)];
  return sum;
}

Interval dot(const LinearRow& row, const Box& box) {
  Interval sum = 0.0;
  for (const LinearTerm& t : row.terms) {
    sum += Interval(t.coefficient) * box[static_cast<std::size_t>(t.column)];
  }
  return sum;
}

/// x / a for a finite non-zero a, rounded outward.
Interval divide(Interval x, double a) {
  const double l = x.lo / a, h = x.hi / a;
  return a > 0.0 ? Interval(rounding::down(l), rounding::up(h))
                 : Interval(rounding::down(h), rounding::up(l));
}

/// The enclosure of defined variable w given by its row a_w w + sum_{k != w} a_k x_k = b over
/// the box: (b - sum_{k != w} a_k [x_k]) / a_w. The whole line when the row does not pin w down
/// (no row, a zero or non-finite coefficient, or w in several terms).
Interval defined_value(const QuadraticSystem& system, int w, const Box& box) {
  const int row = system.variables[static_cast<std::size_t>(w)].row;
  if (row < 0 || static_cast<std::size_t>(row) >= system.equations.size()) {
    return Interval::entire();
  }
  const LinearRow& equation = system.equations[static_cast<std::size_t>(row)];
  Interval rest = 0.0;
  double a = 0.0;
  int occurrences = 0;
  for (const LinearTerm& t : equation.terms) {
    if (t.column == w) {
      a = t.coefficient;
      ++occurrences;
    } else {
      rest += Interval(t.coefficient) * box[static_cast<std::size_t>(t.column)];
    }
  }
  if (occurrences != 1 || a == 0.0 || !std::isfinite(a)) return Interval::entire();
  return divide(Interval(equation.rhs) - rest, a);
}

}  // namespace

int QuadraticSystem::residual_count() const {
  return static_cast<int>(equations.size() + squares.size() + products.size());
}

std::vector<int> QuadraticSystem::primary_variables() const {
  std::vector<int> primary;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (is_primary(variables[i].kind)) primary.push_back(static_cast<int>(i));
  }
  return primary;
}

std::vector<double> QuadraticSystem::residuals(const std::vector<double>& x) const {
  std::vector<double> r;
  r.reserve(static_cast<std::size_t>(residual_count()));
  auto at = [&x](int i) { return x[static_cast<std::size_t>(i)]; };
  for (const LinearRow& row : equations) r.push_back(dot(row, x) - row.rhs);
  for (const Square& q : squares) r.push_back(at(q.y) - at(q.x) * at(q.x));
  for (const Product& p : products) r.push_back(at(p.z) - at(p.x) * at(p.y));
  return r;
}

std::vector<Interval> QuadraticSystem::interval_residuals(const Box& box) const {
  std::vector<Interval> r;
  r.reserve(static_cast<std::size_t>(residual_count()));
  auto at = [&box](int i) { return box[static_cast<std::size_t>(i)]; };
  for (const LinearRow& row : equations) r.push_back(dot(row, box) - Interval(row.rhs));
  for (const Square& q : squares) r.push_back(at(q.y) - sqr(at(q.x)));
  for (const Product& p : products) r.push_back(at(p.z) - at(p.x) * at(p.y));
  return r;
}

std::vector<int> QuadraticSystem::configuration_variables() const {
  std::vector<int> configuration;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (is_configuration(variables[i].kind)) configuration.push_back(static_cast<int>(i));
  }
  return configuration;
}

bool propagate_definitions(const QuadraticSystem& system, Box& box) {
  // Definitions may use other definitions (w^2 of a defined w, products of squares), so
  // repeat until nothing changes. Each pass can only narrow, and acyclic definitions settle
  // within one pass per level of nesting, so this many passes reach the fixed point.
  std::size_t definitions = system.squares.size() + system.products.size() + 1;
  for (const SystemVariable& v : system.variables) {
    if (v.kind == VariableKind::defined) ++definitions;
  }
  auto at = [&box](int i) -> Interval& { return box[static_cast<std::size_t>(i)]; };
  for (std::size_t pass = 0; pass < definitions; ++pass) {
    bool changed = false;
    auto narrow = [&at, &changed](int target, Interval value) {
      Interval& side = at(target);
      const Interval next = intersect(side, value);
      if (next.lo != side.lo || next.hi != side.hi) changed = true;
      side = next;
      return !next.is_empty();
    };
    for (std::size_t i = 0; i < system.variables.size(); ++i) {
      const SystemVariable& v = system.variables[i];
      if (v.kind != VariableKind::defined) continue;
      if (!narrow(static_cast<int>(i), defined_value(system, static_cast<int>(i), box))) {
        return false;
      }
    }
    for (const Square& q : system.squares) {
      if (!narrow(q.y, sqr(at(q.x)))) return false;
    }
    for (const Product& p : system.products) {
      if (!narrow(p.z, at(p.x) * at(p.y))) return false;
    }
    if (!changed) break;
  }
  return true;
}

bool same_configuration(const QuadraticSystem& a, const QuadraticSystem& b) {
  const std::vector<int> left = a.configuration_variables(), right = b.configuration_variables();
  if (left.size() != right.size()) return false;
  for (std::size_t k = 0; k < left.size(); ++k) {
    const SystemVariable& x = a.variables[static_cast<std::size_t>(left[k])];
    const SystemVariable& y = b.variables[static_cast<std::size_t>(right[k])];
    if (x.kind != y.kind || x.quantity != y.quantity) return false;
  }
  return true;
}

}  // namespace singc
