// The active-set simplex against CLP on random LPs: started at a box corner that satisfies
// every row, it must reach CLP's optimum, and its row multipliers must prove that optimum
// (their weak-duality bound meets it), since the solver's rigorous bounds are built from them.
#include <catch2/catch.hpp>

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "active_set_simplex.hpp"

namespace {

using singc::Box;
using singc::Interval;
using singc::detail::ActiveConstraint;
using singc::detail::ActiveSetSimplex;
using singc::detail::LpRows;

constexpr double inf = std::numeric_limits<double>::infinity();

struct Term {
  int column;
  double coefficient;
};

/// A random LP whose box corner `lower` satisfies every row: inequalities with slack on one or
/// both sides, and equalities through the corner (which make the corner a degenerate vertex).
struct RandomLp {
  Box box;
  LpRows rows;
};

/// Rows through `point` (the lower corner unless given), with slack as random_lp describes.
RandomLp random_lp(std::mt19937& rng, int n, int m, int equalities, bool interior = false) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> slack(0.0, 2.0);
  RandomLp lp;
  for (int j = 0; j < n; ++j) {
    const double lo = unit(rng);
    lp.box.push_back({lo, lo + 0.1 + slack(rng)});
  }
  std::uniform_int_distribution<int> column(0, n - 1);
  for (int i = 0; i < m; ++i) {
    std::vector<Term> terms;
    for (int t = 0; t < 3; ++t) {
      const int c = column(rng);
      if (std::none_of(terms.begin(), terms.end(), [c](const Term& x) { return x.column == c; }))
        terms.push_back({c, unit(rng)});
    }
    double at_corner = 0.0;
    for (const Term& t : terms) {
      const Interval& side = lp.box[t.column];
      at_corner += t.coefficient * (interior ? side.mid() : side.lo);
    }
    if (i < equalities) {
      lp.rows.add(terms, at_corner, at_corner);
    } else {
      const double lo = i % 3 == 0 ? -inf : at_corner - slack(rng);
      const double hi = i % 3 == 1 ? inf : at_corner + slack(rng);
      lp.rows.add(terms, lo, hi);
    }
  }
  return lp;
}

/// CLP's optimum of sign * x_k (the reference).
double clp_minimum(const RandomLp& lp, int k, double sign) {
  const int n = static_cast<int>(lp.box.size());
  std::vector<int> lengths;
  for (int i = 0; i < lp.rows.count(); ++i)
    lengths.push_back(lp.rows.start[i + 1] - lp.rows.start[i]);
  const CoinPackedMatrix matrix(
      false, n, lp.rows.count(), static_cast<CoinBigIndex>(lp.rows.values.size()),
      lp.rows.values.data(), lp.rows.columns.data(), lp.rows.start.data(), lengths.data());
  std::vector<double> lo, hi, objective(static_cast<std::size_t>(n), 0.0);
  for (const Interval& side : lp.box) {
    lo.push_back(side.lo);
    hi.push_back(side.hi);
  }
  objective[static_cast<std::size_t>(k)] = sign;
  ClpSimplex clp;
  clp.setLogLevel(0);
  clp.loadProblem(matrix, lo.data(), hi.data(), objective.data(), lp.rows.lower.data(),
                  lp.rows.upper.data());
  clp.dual();
  REQUIRE(clp.isProvenOptimal());
  return clp.objectiveValue();
}

/// The weak-duality bound of the multipliers y with objective sign * x_k, or 0 when k < 0: min over
/// the box of (c - A^T y).x plus y times the sides they select. It never exceeds the minimum, and
/// meets it for optimal y.
double dual_bound(const RandomLp& lp, int k, double sign, const std::vector<double>& y) {
  std::vector<double> reduced(lp.box.size(), 0.0);
  if (k >= 0) reduced[static_cast<std::size_t>(k)] = sign;
  double total = 0.0;
  for (int i = 0; i < lp.rows.count(); ++i) {
    if (y[i] == 0.0) continue;
    total += y[i] * (y[i] > 0.0 ? lp.rows.lower[i] : lp.rows.upper[i]);
    for (int e = lp.rows.start[i]; e < lp.rows.start[i + 1]; ++e)
      reduced[lp.rows.columns[e]] -= y[i] * lp.rows.values[e];
  }
  for (std::size_t j = 0; j < lp.box.size(); ++j)
    total += std::min(reduced[j] * lp.box[j].lo, reduced[j] * lp.box[j].hi);
  return total;
}

bool feasible(const RandomLp& lp, const std::vector<double>& x, double tolerance) {
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (x[j] < lp.box[j].lo - tolerance || x[j] > lp.box[j].hi + tolerance) return false;
  }
  for (int i = 0; i < lp.rows.count(); ++i) {
    const double a = lp.rows.activity(i, x.data());
    if (a < lp.rows.lower[i] - tolerance || a > lp.rows.upper[i] + tolerance) return false;
  }
  return true;
}

std::vector<ActiveConstraint> lower_corner(const RandomLp& lp) {
  std::vector<ActiveConstraint> active;
  for (int j = 0; j < static_cast<int>(lp.box.size()); ++j)
    active.push_back({lp.rows.count() + j, false});
  return active;
}

}  // namespace

TEST_CASE("The active-set simplex reaches CLP's optimum and proves it with its multipliers",
          "[simplex]") {
  std::mt19937 rng(20261216);
  int solved = 0, total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 4 + trial % 9;
    const RandomLp lp = random_lp(rng, n, 3 * n, trial % 3);
    ActiveSetSimplex simplex(lp.rows, lp.box);
    REQUIRE(simplex.start(lower_corner(lp)));
    // The LPs of a pass in sequence, each starting where the last one ended.
    for (double sign : {1.0, -1.0}) {
      for (int k = 0; k < n; ++k) {
        ++total;
        if (simplex.minimise(k, sign) != ActiveSetSimplex::Outcome::optimal) {
          REQUIRE(simplex.start(lower_corner(lp)));
          continue;
        }
        ++solved;
        const double expected = clp_minimum(lp, k, sign);
        const double reached = sign * simplex.point()[static_cast<std::size_t>(k)];
        INFO("trial " << trial << ", n " << n << ", minimise " << sign << " x" << k);
        CHECK(feasible(lp, simplex.point(), 1e-7));
        CHECK(reached == Approx(expected).margin(1e-7));
        CHECK(dual_bound(lp, k, sign, simplex.row_duals()) == Approx(expected).margin(1e-7));
      }
    }
  }
  // Failures are allowed (the solver falls back to CLP) but must be rare.
  CHECK(solved >= total * 95 / 100);
}

TEST_CASE("The active-set simplex refuses a start whose constraints do not make a vertex",
          "[simplex]") {
  std::mt19937 rng(7);
  const RandomLp lp = random_lp(rng, 4, 8, 0);
  ActiveSetSimplex simplex(lp.rows, lp.box);
  SECTION("too few constraints") {
    std::vector<ActiveConstraint> active = lower_corner(lp);
    active.pop_back();
    CHECK_FALSE(simplex.start(active));
  }
  SECTION("both bounds of one variable") {
    std::vector<ActiveConstraint> active = lower_corner(lp);
    active.back() = {lp.rows.count(), true};  // the upper bound of variable 0, again variable 0
    CHECK_FALSE(simplex.start(active));
  }
}

TEST_CASE("The active-set simplex finds a vertex from a box corner by dual simplex", "[simplex]") {
  std::mt19937 rng(1216);
  int found = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 4 + trial % 9;
    // Rows through the box's centre: the lower corner violates many of them.
    const RandomLp lp = random_lp(rng, n, 3 * n, trial % 3, /*interior=*/true);
    ActiveSetSimplex simplex(lp.rows, lp.box);
    const ActiveSetSimplex::Start start = simplex.start_at_box_corner();
    INFO("trial " << trial << ", n " << n);
    CHECK(start != ActiveSetSimplex::Start::infeasible);  // the centre satisfies every row
    if (start != ActiveSetSimplex::Start::vertex) continue;
    ++found;
    CHECK(feasible(lp, simplex.point(), 1e-7));
    REQUIRE(simplex.minimise(0, 1.0) == ActiveSetSimplex::Outcome::optimal);
    CHECK(simplex.point()[0] == Approx(clp_minimum(lp, 0, 1.0)).margin(1e-7));
  }
  CHECK(found >= 57);
}

TEST_CASE("The active-set simplex proves an infeasible LP with a Farkas certificate", "[simplex]") {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 3 + trial % 6;
    RandomLp lp = random_lp(rng, n, 2 * n, 0, /*interior=*/true);
    // Two rows that contradict each other inside the box: x0 + x1 >= top and x0 + x1 <= top - 1
    // with top above anything x0 + x1 reaches in the box, shifted by the trial.
    const double top = lp.box[0].hi + lp.box[1].hi + 0.1 * trial;
    const std::vector<Term> sum{{0, 1.0}, {1, 1.0}};
    lp.rows.add(sum, top, inf);
    lp.rows.add(sum, -inf, top - 1.0);
    ActiveSetSimplex simplex(lp.rows, lp.box);
    INFO("trial " << trial);
    REQUIRE(simplex.start_at_box_corner() == ActiveSetSimplex::Start::infeasible);
    CHECK(dual_bound(lp, -1, 0.0, simplex.row_duals()) > 0.0);
  }
}
