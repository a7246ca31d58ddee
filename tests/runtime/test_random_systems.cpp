// Randomised soundness: small quadratic systems built around a planted solution, some badly
// scaled (coefficients and rows over twelve orders of magnitude), some nearly degenerate (two
// rows almost parallel, the solution on a box face or at zero, an inequality active at it).
// Whatever the system, the planted solution must lie in a solution box: a pruning step that
// loses it is a bug.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include <singc/solver.hpp>

namespace {

using singc::Interval;
using singc::LinearRow;
using singc::QuadraticSystem;
using singc::VariableKind;

enum class Flavour { plain, badly_scaled, nearly_degenerate };

/// Variables: n coordinates, their squares, the products of consecutive pairs.
QuadraticSystem skeleton(int n, double range) {
  QuadraticSystem s;
  s.mechanism = "random";
  s.set = "planted";
  for (int i = 0; i < n; ++i)
    s.variables.push_back({"x" + std::to_string(i), VariableKind::coordinate});
  for (int i = 0; i < n; ++i) {
    s.variables.push_back({"x" + std::to_string(i) + "^2", VariableKind::square});
    s.squares.push_back({n + i, i});
  }
  for (int i = 0; i + 1 < n; ++i) {
    s.variables.push_back(
        {"x" + std::to_string(i) + "*x" + std::to_string(i + 1), VariableKind::product});
    s.products.push_back({2 * n + i, i, i + 1});
  }
  for (int i = 0; i < n; ++i) s.initial_box.push_back({-range, range});
  while (s.initial_box.size() < s.variables.size()) s.initial_box.push_back(Interval::entire());
  return s;
}

/// Every variable's value at the point x of the coordinates.
std::vector<double> lifted(const QuadraticSystem& s, const std::vector<double>& x) {
  std::vector<double> v(s.variables.size());
  for (std::size_t i = 0; i < x.size(); ++i) v[i] = x[i];
  for (const auto& q : s.squares) v[q.y] = v[q.x] * v[q.x];
  for (const auto& p : s.products) v[p.z] = v[p.x] * v[p.y];
  return v;
}

double row_value(const LinearRow& row, const std::vector<double>& v) {
  double sum = 0;
  for (const auto& t : row.terms) sum += t.coefficient * v[t.column];
  return sum;
}

struct Planted {
  QuadraticSystem system;
  std::vector<double> solution;  // the coordinates
};

Planted planted_system(std::mt19937& rng, Flavour flavour) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = std::uniform_int_distribution<int>(2, 4)(rng);
  const double range = flavour == Flavour::badly_scaled ? std::pow(10.0, 3 * unit(rng)) : 2.0;
  Planted p{skeleton(n, range), {}};
  QuadraticSystem& s = p.system;
  for (int i = 0; i < n; ++i) p.solution.push_back(0.9 * range * unit(rng));
  if (flavour == Flavour::nearly_degenerate) {
    p.solution[0] = range;  // on a face of the box
    p.solution[n - 1] = 0;  // where squares have their vertex
  }
  const std::vector<double> v = lifted(s, p.solution);
  // n - 1 or n rows: a curve or isolated points through the planted solution.
  const int rows = n - std::uniform_int_distribution<int>(0, 1)(rng);
  for (int r = 0; r < rows; ++r) {
    LinearRow row;
    for (int j = 0; j < int(s.variables.size()); ++j) {
      if (std::uniform_int_distribution<int>(0, 2)(rng) == 0 && j != r) continue;
      double c = unit(rng);
      if (flavour == Flavour::badly_scaled) c *= std::pow(10.0, 3 * unit(rng));
      row.terms.push_back({j, c});
    }
    if (flavour == Flavour::badly_scaled) {
      const double scale = std::pow(10.0, 6 * unit(rng));
      for (auto& t : row.terms) t.coefficient *= scale;
    }
    row.rhs = row_value(row, v);
    s.equations.push_back(row);
  }
  if (flavour == Flavour::nearly_degenerate && rows >= 2) {
    // The second row almost a copy of the first.
    LinearRow& copy = s.equations[1];
    copy = s.equations[0];
    for (auto& t : copy.terms) t.coefficient *= 1.0 + 1e-9 * unit(rng);
    copy.rhs = row_value(copy, v);
    // An inequality active at the planted solution.
    LinearRow ineq;
    for (int j = 0; j < int(s.variables.size()); ++j) ineq.terms.push_back({j, unit(rng)});
    ineq.rhs = row_value(ineq, v);
    s.inequalities.push_back(ineq);
  }
  singc::propagate_definitions(s, s.initial_box);
  return p;
}

/// Whether the coordinates x lie in the box, up to what rounding the planted right-hand sides
/// leaves (a relative 1e-9 of the range, far below sigma).
bool contains(const singc::Box& box, const std::vector<double>& x, double range) {
  const double slack = 1e-9 * range;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] < box[i].lo - slack || x[i] > box[i].hi + slack) return false;
  return true;
}

void check_flavour(Flavour flavour, unsigned seed) {
  std::mt19937 rng(seed);
  int complete = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Planted p = planted_system(rng, flavour);
    const double range = p.system.initial_box[0].hi;
    singc::SolverOptions options;
    options.sigma = 0.1 * range;
    options.max_boxes = 20000;  // a curve of a badly scaled system can be long; stay bounded
    bool found = false;
    std::size_t boxes = 0;
    const auto stats = singc::solve(p.system, options, [&](const singc::Box& box) {
      ++boxes;
      found = found || contains(box, p.solution, range);
    });
    INFO("trial " << trial << ": " << p.system.variables.size() << " variables, "
                  << p.system.equations.size() << " equations, range " << range << ", " << boxes
                  << " boxes, complete " << stats.complete);
    // A search cut short may not have reached the solution yet; a complete one must have it.
    if (stats.complete) CHECK(found);
    complete += stats.complete;
  }
  // The box limit is a guard, not the rule: nearly every search must finish.
  CHECK(complete >= 36);
}

}  // namespace

TEST_CASE("no planted solution of a random system is ever outside the boxes", "[solve][random]") {
  SECTION("plain systems") {
    check_flavour(Flavour::plain, 11);
  }
  SECTION("badly scaled systems") {
    check_flavour(Flavour::badly_scaled, 12);
  }
  SECTION("nearly degenerate systems") {
    check_flavour(Flavour::nearly_degenerate, 13);
  }
}
