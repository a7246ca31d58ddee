// The rigorous dual bound against the same bound evaluated in binary128 (113-bit) arithmetic,
// where the products of two doubles are exact and the other operations far more accurate than
// in double: whatever the multipliers, the bound must never exceed that value, and must stay
// close to it; with optimal multipliers it proves the LP's minimum.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "lp/active_set_simplex.hpp"
#include "lp/dual_bound.hpp"
#include "random_lp.hpp"

namespace {

using singc::Box;
using singc::Interval;
using singc::detail::ActiveSetSimplex;
using singc::detail::LpRows;
using singc::detail::rigorous_lower_bound;
using singc::test::clp_minimum;
using singc::test::lower_corner;
using singc::test::random_lp;
using singc::test::RandomLp;

using Wide = __float128;
constexpr double inf = std::numeric_limits<double>::infinity();

/// The weak-duality bound of y for min sign * x_k, in binary128, and the size of its terms:
/// the sum of |y_i side_i| and of |y_i a_ij x_j| over the box's largest |x_j|.
struct WideBound {
  Wide value = 0;
  double size = 0.0;
};

WideBound wide_bound(const LpRows& rows, const Box& box, int k, double sign,
                     const std::vector<double>& y) {
  std::vector<Wide> reduced(box.size(), 0);
  std::vector<double> magnitude(box.size(), 0.0);
  if (k >= 0) {
    reduced[static_cast<std::size_t>(k)] = sign;
    magnitude[static_cast<std::size_t>(k)] = 1.0;
  }
  WideBound bound;
  for (int i = 0; i < rows.count(); ++i) {
    const auto row = static_cast<std::size_t>(i);
    const double side = y[row] > 0 ? rows.lower[row] : rows.upper[row];
    if (y[row] == 0.0 || !std::isfinite(side)) continue;
    bound.value += Wide(y[row]) * side;
    bound.size += std::abs(y[row] * side);
    for (int e = rows.start[row]; e < rows.start[row + 1]; ++e) {
      const auto entry = static_cast<std::size_t>(e);
      const auto j = static_cast<std::size_t>(rows.columns[entry]);
      reduced[j] -= Wide(y[row]) * rows.values[entry];
      magnitude[j] += std::abs(y[row] * rows.values[entry]);
    }
  }
  for (std::size_t j = 0; j < box.size(); ++j) {
    const Wide at_lo = reduced[j] * box[j].lo, at_hi = reduced[j] * box[j].hi;
    bound.value += at_lo < at_hi ? at_lo : at_hi;
    bound.size += magnitude[j] * std::max(std::abs(box[j].lo), std::abs(box[j].hi));
  }
  return bound;
}

/// Multipliers of every size and sign, most rows zero as at a vertex.
std::vector<double> random_multipliers(std::mt19937& rng, int rows) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  std::vector<double> y(static_cast<std::size_t>(rows), 0.0);
  for (double& v : y) {
    if (unit(rng) < 0.0) v = std::ldexp(unit(rng), exponent(rng));
  }
  return y;
}

}  // namespace

TEST_CASE("The rigorous dual bound never exceeds the exact bound of its multipliers",
          "[dual-bound]") {
  std::mt19937 rng(20261217);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4 + trial % 9;
    const RandomLp lp = random_lp(rng, n, 3 * n, trial % 3);
    const std::vector<double> y = random_multipliers(rng, lp.rows.count());
    const int k = trial % 5 == 0 ? -1 : trial % n;
    const double sign = trial % 2 == 0 ? 1.0 : -1.0;
    const double bound = rigorous_lower_bound(lp.rows, lp.box, k, sign, y.data());
    const WideBound exact = wide_bound(lp.rows, lp.box, k, sign, y);
    INFO("trial " << trial << ": bound " << bound << ", exact " << static_cast<double>(exact.value)
                  << ", size of the terms " << exact.size);
    REQUIRE(bound != -inf);  // random_lp's box is finite
    CHECK(Wide(bound) <= exact.value);
    // The a priori error bounds cost some 1e-13 of the terms' size, far below the solver's
    // own safety margin of 1e-9.
    // (plus the allowance for underflow, all that is left when no term counts).
    CHECK(static_cast<double>(exact.value - Wide(bound)) <= 1e-11 * exact.size + 1e-300);
  }
}

TEST_CASE("With optimal multipliers the rigorous dual bound proves the LP's minimum",
          "[dual-bound]") {
  std::mt19937 rng(1217);
  int proven = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 4 + trial % 9;
    const RandomLp lp = random_lp(rng, n, 3 * n, trial % 3);
    ActiveSetSimplex simplex(lp.rows, lp.box);
    REQUIRE(simplex.start(lower_corner(lp)));
    for (const double sign : {1.0, -1.0}) {
      const int k = trial % n;
      if (simplex.minimise(k, sign) != ActiveSetSimplex::Outcome::optimal) break;
      const double minimum = clp_minimum(lp, k, sign);
      const double bound =
          rigorous_lower_bound(lp.rows, lp.box, k, sign, simplex.row_duals().data());
      INFO("trial " << trial << ", minimise " << sign << " x" << k);
      CHECK(bound <= minimum + 1e-9);
      CHECK(bound >= minimum - 1e-7);
      ++proven;
    }
  }
  CHECK(proven >= 110);
}

TEST_CASE("The rigorous dual bound over infinite sides", "[dual-bound]") {
  // min x0 over x0 in [0, 1], x1 unbounded, with the row x0 + x1 >= 1.
  LpRows rows;
  const std::vector<singc::test::Term> terms{{0, 1.0}, {1, 1.0}};
  rows.add(terms, 1.0, inf);
  const Box box{{0.0, 1.0}, {-inf, inf}};
  SECTION("a column with no reduced cost adds nothing, however wide") {
    const std::vector<double> none{0.0};
    const double bound = rigorous_lower_bound(rows, box, 0, 1.0, none.data());
    CHECK(bound <= 0.0);  // the minimum, rounded down
    CHECK(bound > -1e-300);
  }
  SECTION("a reduced cost on an infinite side leaves no bound") {
    const std::vector<double> y{0.5};  // r = (0.5, -0.5): x1 -> +inf makes r.x unbounded
    CHECK(rigorous_lower_bound(rows, box, 0, 1.0, y.data()) == -inf);
  }
  SECTION("so does one that underflowed to 0 in floating point") {
    LpRows tiny;
    const std::vector<singc::test::Term> small{{0, 1.0}, {1, 1e-200}};
    tiny.add(small, 1.0, inf);
    const std::vector<double> y{1e-200};  // r_1 = -1e-400: 0 in double, but not 0
    CHECK(rigorous_lower_bound(tiny, box, 0, 1.0, y.data()) == -inf);
  }
}
