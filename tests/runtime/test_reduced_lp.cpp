// The LP with its equations solved out: which equations go, what the rows become, and that the
// simplex's multipliers over it, mapped back, prove CLP's optima of the original LP.
#include <catch2/catch.hpp>

#include <limits>
#include <random>

#include "lp/active_set_simplex.hpp"
#include "lp/reduced_lp.hpp"
#include "random_lp.hpp"

namespace {

using singc::Box;
using singc::Interval;
using singc::detail::ActiveConstraint;
using singc::detail::ActiveSetSimplex;
using singc::detail::LpRows;
using singc::detail::ReducedLp;
using singc::test::clp_minimum;
using singc::test::dual_bound;
using singc::test::random_lp;
using singc::test::RandomLp;
using singc::test::Term;

constexpr double inf = std::numeric_limits<double>::infinity();

/// x0 + 2 x1 + x3 = 4 (x1 is in no other equation), x0 - x3 = 0 (no variable of its own), and
/// x1 + x2 >= 0, over [0, 4]^4.
RandomLp small_lp() {
  RandomLp lp;
  lp.box = Box(4, Interval(0.0, 4.0));
  lp.rows.add(std::vector<Term>{{0, 1.0}, {1, 2.0}, {3, 1.0}}, 4.0, 4.0);
  lp.rows.add(std::vector<Term>{{0, 1.0}, {3, -1.0}}, 0.0, 0.0);
  lp.rows.add(std::vector<Term>{{1, 1.0}, {2, 1.0}}, 0.0, inf);
  return lp;
}

/// Row i of `rows` at x.
double activity(const LpRows& rows, int i, const std::vector<double>& x) {
  return rows.activity(i, x.data());
}

}  // namespace

TEST_CASE("An equation is solved for a variable that no other equation has", "[reduced_lp]") {
  const RandomLp lp = small_lp();
  const ReducedLp reduced(lp.rows, 2, lp.box);

  SECTION("the first equation goes, solved for x1; the second has no variable of its own") {
    REQUIRE(reduced.eliminated().size() == 1);
    CHECK(reduced.eliminated()[0].variable == 1);
    CHECK(reduced.eliminated()[0].equation == 0);
    CHECK(reduced.eliminated()[0].constant == 2.0);  // x1 = 2 - x0 / 2 - x3 / 2
    CHECK(reduced.box().size() == 3);                // x0, x2, x3
  }
  SECTION("the rows become the kept equation, the substituted row and x1's bounds") {
    REQUIRE(reduced.rows().count() == 3);
    // At a point of both equations, each reduced row takes the original row's value, less
    // the constant moved to its sides.
    const std::vector<double> x{1.0, 1.0, 3.0, 1.0};  // x0 + 2 x1 + x3 = 4, x0 = x3
    const std::vector<double> kept{x[0], x[2], x[3]};
    CHECK(activity(reduced.rows(), 0, kept) == Approx(activity(lp.rows, 1, x)));
    CHECK(activity(reduced.rows(), 1, kept) + 2.0 == Approx(activity(lp.rows, 2, x)));
    CHECK(reduced.rows().lower[1] == -2.0);
    CHECK(activity(reduced.rows(), 2, kept) + 2.0 == Approx(x[1]));
    CHECK(reduced.rows().lower[2] == -2.0);  // x1 in [0, 4]
    CHECK(reduced.rows().upper[2] == 2.0);
  }
  SECTION("an objective on x1 is its equation's other terms") {
    const auto objective = reduced.objective(1, -1.0);  // maximise x1 = 2 - x0 / 2 - x3 / 2
    REQUIRE(objective.size() == 2);
    CHECK(objective[0].variable == 0);
    CHECK(objective[0].coefficient == 0.5);
    CHECK(objective[1].variable == 2);  // x3 is kept variable 2
    CHECK(objective[1].coefficient == 0.5);
  }
}

TEST_CASE("An equation whose own variable has a tiny coefficient stays an equation",
          "[reduced_lp]") {
  RandomLp lp;
  lp.box = Box(3, Interval(-1.0, 1.0));
  // x1 is in this equation only, but solving for it would multiply the others by 1000.
  lp.rows.add(std::vector<Term>{{0, 1.0}, {1, 0.001}, {2, 1.0}}, 0.0, 0.0);
  lp.rows.add(std::vector<Term>{{0, 1.0}, {2, -1.0}}, 0.0, 0.0);
  const ReducedLp reduced(lp.rows, 2, lp.box);
  CHECK(reduced.eliminated().empty());
  CHECK(reduced.rows().count() == 2);
}

TEST_CASE("The reduced LP's multipliers, mapped back, prove CLP's optima of the original LP",
          "[reduced_lp]") {
  std::mt19937 rng(20261217);
  int solved = 0, total = 0;
  std::size_t eliminated = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 4 + trial % 9;
    RandomLp lp = random_lp(rng, n, 3 * n, 1 + trial % 4);
    const int equations = 1 + trial % 4;
    ReducedLp reduced(lp.rows, equations, lp.box);
    eliminated += reduced.eliminated().size();
    ActiveSetSimplex simplex(reduced.rows(), reduced.box());
    // The lower corner satisfies every row, and so does its reduced form.
    REQUIRE(simplex.start_at_box_corner() == ActiveSetSimplex::Start::vertex);
    std::vector<double> duals;
    // As a shrink pass does: each LP's optimum narrows the box before the next LP, which
    // must see it, for a kept variable through the box and for an eliminated one through
    // its row.
    for (double sign : {1.0, -1.0}) {
      for (int k = 0; k < n; ++k) {
        ++total;
        const double expected = clp_minimum(lp, k, sign);
        INFO("trial " << trial << ", n " << n << ", minimise " << sign << " x" << k);
        if (simplex.minimise(reduced.objective(k, sign)) != ActiveSetSimplex::Outcome::optimal) {
          REQUIRE(simplex.start_at_box_corner() != ActiveSetSimplex::Start::infeasible);
          continue;
        }
        ++solved;
        reduced.original_duals(simplex.row_duals(), k, sign, duals);
        CHECK(dual_bound(lp, k, sign, duals) == Approx(expected).margin(1e-7));
        Interval& side = lp.box[static_cast<std::size_t>(k)];
        if (sign > 0.0) {
          side.lo = std::max(side.lo, expected - 1e-9);
        } else {
          side.hi = std::min(side.hi, -expected + 1e-9);
        }
        reduced.narrow(k, side, simplex);
      }
    }
  }
  CHECK(eliminated >= 60);  // most trials solve some equation out
  CHECK(solved >= total * 95 / 100);
}

TEST_CASE("A Farkas certificate of the reduced LP, mapped back, proves the original infeasible",
          "[reduced_lp]") {
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 4 + trial % 6;
    RandomLp lp = random_lp(rng, n, 2 * n, 2, /*interior=*/true);
    // x0 + x1 above anything the box allows, as an equation solved out or as a row.
    const double top = lp.box[0].hi + lp.box[1].hi + 0.1 * (trial + 1);
    LpRows rows;
    rows.add(std::vector<Term>{{0, 1.0}, {1, 1.0}}, top, top);
    for (int i = 0; i < lp.rows.count(); ++i) {
      std::vector<Term> terms;
      for (int e = lp.rows.start[i]; e < lp.rows.start[i + 1]; ++e) {
        terms.push_back({lp.rows.columns[e], lp.rows.values[e]});
      }
      rows.add(terms, lp.rows.lower[i], lp.rows.upper[i]);
    }
    lp.rows = rows;
    const ReducedLp reduced(lp.rows, 3, lp.box);
    ActiveSetSimplex simplex(reduced.rows(), reduced.box());
    INFO("trial " << trial);
    REQUIRE(simplex.start_at_box_corner() == ActiveSetSimplex::Start::infeasible);
    std::vector<double> duals;
    reduced.original_duals(simplex.row_duals(), -1, 0.0, duals);
    CHECK(dual_bound(lp, -1, 0.0, duals) > 0.0);
  }
}

TEST_CASE("A vertex of the original LP maps to a vertex of the reduced one", "[reduced_lp]") {
  const RandomLp lp = small_lp();
  const ReducedLp reduced(lp.rows, 2, lp.box);
  // Both equations and the lower bounds of x0 and x2 hold at (0, 2, 0, 0), a vertex.
  const std::vector<ActiveConstraint> original{
      {0, false}, {1, false}, {lp.rows.count() + 0, false}, {lp.rows.count() + 2, false}};
  ActiveSetSimplex simplex(reduced.rows(), reduced.box());
  REQUIRE(simplex.start(reduced.reduced_active(original)));
  const std::vector<double> point = simplex.point();  // x0, x2, x3
  CHECK(point[0] == Approx(0.0).margin(1e-12));
  CHECK(point[1] == Approx(0.0).margin(1e-12));
  CHECK(point[2] == Approx(0.0).margin(1e-12));
}
