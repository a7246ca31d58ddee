// The active-set simplex against CLP on random LPs: started at a box corner that satisfies
// every row, it must reach CLP's optimum, and its row multipliers must prove that optimum
// (their weak-duality bound meets it), since the solver's rigorous bounds are built from them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "lp/active_set_simplex.hpp"
#include "random_lp.hpp"

namespace {

using singc::Box;
using singc::Interval;
using singc::detail::ActiveConstraint;
using singc::detail::ActiveSetSimplex;
using singc::test::clp_minimum;
using singc::test::dual_bound;
using singc::test::feasible;
using singc::test::lower_corner;
using singc::test::random_lp;
using singc::test::RandomLp;
using singc::test::Term;

constexpr double inf = std::numeric_limits<double>::infinity();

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

TEST_CASE("The active-set simplex stops at the first vertex that reaches the value it is given",
          "[simplex]") {
  // The caller's stop_at says "below this is close enough": the LP stops there, at a vertex
  // the next LP can go on from, and a value below the minimum is never reached.
  std::mt19937 rng(20261217);
  const singc::detail::LinearObjective objective{{0, -1.0}};  // maximise x0
  int stopped = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 4 + trial % 9;
    const RandomLp lp = random_lp(rng, n, 3 * n, trial % 3);
    const double minimum = clp_minimum(lp, 0, -1.0);
    INFO("trial " << trial << ", n " << n);

    ActiveSetSimplex unreachable(lp.rows, lp.box);
    REQUIRE(unreachable.start(lower_corner(lp)));
    const ActiveSetSimplex::Outcome solved = unreachable.minimise(objective, minimum - 1e-3);
    CHECK(solved != ActiveSetSimplex::Outcome::stopped);
    if (solved == ActiveSetSimplex::Outcome::optimal) {
      CHECK(unreachable.value(objective) == Approx(minimum).margin(1e-7));
    }

    ActiveSetSimplex halfway(lp.rows, lp.box);
    REQUIRE(halfway.start(lower_corner(lp)));
    const double start = halfway.value(objective);
    if (start - minimum < 1e-3) continue;  // the corner is optimal already
    const double stop_at = minimum + 0.5 * (start - minimum);
    const ActiveSetSimplex::Outcome outcome = halfway.minimise(objective, stop_at);
    if (outcome == ActiveSetSimplex::Outcome::failed) continue;
    CHECK(outcome == ActiveSetSimplex::Outcome::stopped);
    ++stopped;
    CHECK(halfway.value(objective) <= stop_at);
    CHECK(halfway.value(objective) >= minimum - 1e-7);
    CHECK(feasible(lp, halfway.point(), 1e-7));
    const ActiveSetSimplex::Outcome resumed = halfway.minimise(objective);
    CHECK(resumed != ActiveSetSimplex::Outcome::stopped);
    if (resumed != ActiveSetSimplex::Outcome::optimal) continue;  // failures fall back to CLP
    CHECK(halfway.value(objective) == Approx(minimum).margin(1e-7));
  }
  CHECK(stopped >= 30);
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
