// Relaxation cuts: valid at every point of the definition inside the box (despite rounding),
// and tight enough to exclude points off it.
#include <singc/relaxation.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using singc::Box;
using singc::Cut;
using singc::Interval;

namespace {

/// Random box sides of every kind the solver meets: thin, wide, negative, straddling zero.
Interval random_side(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  switch (kind % 5) {
    case 0: {  // very thin, anywhere
      const double c = 20.0 * unit(rng) - 10.0;
      return {c, c + 1e-10 * unit(rng)};
    }
    case 1:
      return {-1000.0 * unit(rng), 1000.0 * unit(rng)};  // very wide, straddling zero
    case 2:
      return {-5.0 - unit(rng), -5.0 + 4.9 * unit(rng)};  // negative
    case 3:
      return {-unit(rng), unit(rng)};  // straddling zero
    default: {                         // positive, moderate
      const double lo = 3.0 * unit(rng);
      return {lo, lo + unit(rng)};
    }
  }
}

double sample(Interval side, std::mt19937& rng) {
  return std::uniform_real_distribution<double>(side.lo, side.hi)(rng);
}

bool all_hold(const std::vector<Cut>& cuts, const std::vector<double>& point) {
  for (const Cut& cut : cuts) {
    if (!cut.holds(point)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("square cuts hold on y = x^2 inside the box and cut off points near it", "[relaxation]") {
  std::mt19937 rng(4);
  const singc::Square square{1, 0};  // variable 1 = (variable 0)^2
  for (int trial = 0; trial < 500; ++trial) {
    const Interval x = random_side(rng, trial);
    const Box box = {x, sqr(x)};
    std::vector<Cut> cuts;
    singc::append_square_cuts(square, box, cuts);
    REQUIRE(cuts.size() >= 2);
    for (int k = 0; k < 100; ++k) {
      const double v = k == 0 ? x.lo : k == 1 ? x.hi : sample(x, rng);
      CHECK(all_hold(cuts, {v, v * v}));
    }
    // Above the secant at the midpoint, and below the tangent at an end.
    const double m = x.mid(), w = x.width();
    const double slack = 1e-8 * (1.0 + x.lo * x.lo + x.hi * x.hi);
    CHECK_FALSE(all_hold(cuts, {m, m * m + w * w + slack}));
    CHECK_FALSE(all_hold(cuts, {x.lo, x.lo * x.lo - slack}));
  }
}

TEST_CASE("McCormick cuts hold on z = x y inside the box and cut off points near it",
          "[relaxation]") {
  std::mt19937 rng(5);
  const singc::Product product{2, 0, 1};  // variable 2 = variable 0 * variable 1
  for (int trial = 0; trial < 500; ++trial) {
    const Interval x = random_side(rng, trial), y = random_side(rng, trial / 5);
    const Box box = {x, y, x * y};
    std::vector<Cut> cuts;
    singc::append_product_cuts(product, box, cuts);
    REQUIRE(cuts.size() == 4);
    for (int k = 0; k < 100; ++k) {
      const double a = k < 4 ? (k % 2 ? x.hi : x.lo) : sample(x, rng);
      const double b = k < 4 ? (k / 2 ? y.hi : y.lo) : sample(y, rng);
      CHECK(all_hold(cuts, {a, b, a * b}));
    }
    // The envelope is loosest at the centre, by a quarter of the side product.
    const double mx = x.mid(), my = y.mid();
    const double size = (std::abs(x.lo) + std::abs(x.hi)) * (std::abs(y.lo) + std::abs(y.hi));
    const double gap = x.width() * y.width() / 4 + 1e-8 * (1.0 + size);
    CHECK_FALSE(all_hold(cuts, {mx, my, mx * my + gap * 1.01}));
    CHECK_FALSE(all_hold(cuts, {mx, my, mx * my - gap * 1.01}));
  }
}

TEST_CASE("no cuts are made over unbounded sides", "[relaxation]") {
  std::vector<Cut> cuts;
  singc::append_square_cuts({1, 0}, {Interval(0.0, INFINITY), Interval::entire()}, cuts);
  singc::append_product_cuts({2, 0, 1}, {Interval(0, 1), Interval::entire(), Interval::entire()},
                             cuts);
  CHECK(cuts.empty());
}

TEST_CASE("relaxation_cuts covers every definition of a system", "[relaxation]") {
  singc::QuadraticSystem system;
  system.squares = {{2, 0}};
  system.products = {{3, 0, 1}};
  const Box box = {Interval(-1, 2), Interval(0, 1), Interval(0, 4), Interval(-1, 2)};
  // 1 secant + 3 tangents for the square, 4 McCormick cuts for the product.
  CHECK(singc::relaxation_cuts(system, box).size() == 8);
}
