// The generic, table-driven evaluation of a QuadraticSystem: the reference that generated
// kernels are checked against, and the fallback for systems built by hand.
#include <singc/quadratic_system.hpp>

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

bool propagate_definitions(const QuadraticSystem& system, Box& box) {
  // Definitions may use other auxiliaries, so repeat; each pass can only narrow, and acyclic
  // definitions settle within one pass per level of nesting.
  const std::size_t max_passes = system.squares.size() + system.products.size() + 1;
  for (std::size_t pass = 0; pass < max_passes; ++pass) {
    bool changed = false;
    auto narrow = [&box, &changed](int target, Interval value) {
      Interval& side = box[static_cast<std::size_t>(target)];
      const Interval next = intersect(side, value);
      if (next.lo != side.lo || next.hi != side.hi) changed = true;
      side = next;
      return !next.is_empty();
    };
    for (const Square& q : system.squares) {
      if (!narrow(q.y, sqr(box[static_cast<std::size_t>(q.x)]))) return false;
    }
    for (const Product& p : system.products) {
      const Interval value =
          box[static_cast<std::size_t>(p.x)] * box[static_cast<std::size_t>(p.y)];
      if (!narrow(p.z, value)) return false;
    }
    if (!changed) break;
  }
  return true;
}

}  // namespace singc
