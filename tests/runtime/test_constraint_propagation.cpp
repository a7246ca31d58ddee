// propagate_constraints(): HC4's backward rules, each on a system of one row, and no solution
// ever removed (the 3-slider's sampled points in random boxes around them, in test_shrink.cpp,
// and the planted solutions of random systems, through shrink()).
#include <singc/solver.hpp>

#include <catch2/catch.hpp>

using singc::Box;
using singc::Interval;
using singc::QuadraticSystem;
using singc::VariableKind;

namespace {

/// x, y and z, coordinates over the given sides; rows and definitions added by the caller.
QuadraticSystem three_variables(Interval x, Interval y, Interval z) {
  QuadraticSystem s;
  s.mechanism = "rules";
  s.set = "one row";
  for (const char* name : {"x", "y", "z"}) s.variables.push_back({name, VariableKind::coordinate});
  s.initial_box = {x, y, z};
  return s;
}

/// x and y = x^2 over the given sides (z unused).
QuadraticSystem square_of(Interval x, Interval y) {
  QuadraticSystem s = three_variables(x, y, {0, 1});
  s.variables[1].kind = VariableKind::square;
  s.squares.push_back({1, 0});
  return s;
}

/// x, y and z = x y over the given sides.
QuadraticSystem product_of(Interval x, Interval y, Interval z) {
  QuadraticSystem s = three_variables(x, y, z);
  s.variables[2].kind = VariableKind::product;
  s.products.push_back({2, 0, 1});
  return s;
}

/// Whether `side` encloses [lo, hi], and nothing more than the propagation's margin (1e-12
/// of a bound) and rounding outside it.
bool is_about(Interval side, double lo, double hi) {
  return side.lo <= lo && side.hi >= hi && lo - side.lo < 1e-10 && side.hi - hi < 1e-10;
}

}  // namespace

TEST_CASE("constraint propagation narrows each operand to what its row leaves it",
          "[propagation]") {
  SECTION("a linear equation: x + y = 1 with y in [0.5, 0.7] puts x in [0.3, 0.5]") {
    QuadraticSystem s = three_variables({0, 2}, {0.5, 0.7}, {0, 1});
    s.equations.push_back({{{0, 1.0}, {1, 1.0}}, 1.0});
    Box box = s.initial_box;
    REQUIRE(singc::propagate_constraints(s, box));
    CHECK(is_about(box[0], 0.3, 0.5));
    CHECK(is_about(box[1], 0.5, 0.7));
  }
  SECTION("a linear inequality: x + y >= 1.5 with y in [0, 0.5] puts x in [1, 2]") {
    QuadraticSystem s = three_variables({0, 2}, {0, 0.5}, {0, 1});
    s.inequalities.push_back({{{0, 1.0}, {1, 1.0}}, 1.5});
    Box box = s.initial_box;
    REQUIRE(singc::propagate_constraints(s, box));
    CHECK(is_about(box[0], 1.0, 2.0));
  }
  SECTION("a square: y = x^2 with y in [1, 4] and x above -1 puts x in [1, 2]") {
    const QuadraticSystem s = square_of({-0.5, 3}, {1, 4});
    Box box = s.initial_box;
    REQUIRE(singc::propagate_constraints(s, box));
    CHECK(is_about(box[0], 1.0, 2.0));
    CHECK(is_about(box[1], 1.0, 4.0));
  }
  SECTION("a square whose operand may have either sign keeps both") {
    const QuadraticSystem s = square_of({-1.5, 3}, {1, 4});
    Box box = s.initial_box;
    REQUIRE(singc::propagate_constraints(s, box));
    CHECK(is_about(box[0], -1.5, 2.0));
  }
  SECTION("a product: z = x y with z in [2, 3] and y in [1, 2] puts x in [1, 3]") {
    const QuadraticSystem s = product_of({0, 10}, {1, 2}, {2, 3});
    Box box = s.initial_box;
    REQUIRE(singc::propagate_constraints(s, box));
    CHECK(is_about(box[0], 1.0, 3.0));
  }
  SECTION("a product's factor whose partner holds 0 is left alone") {
    const QuadraticSystem s = product_of({0, 10}, {-1, 2}, {2, 3});
    Box box = s.initial_box;
    REQUIRE(singc::propagate_constraints(s, box));
    CHECK(box[0].lo == 0.0);
    CHECK(box[0].hi == 10.0);
  }
  SECTION("rows in turn, to a fixed point: x = y, y = 2 z, z in [0, 1], x in [1.5, 4]") {
    QuadraticSystem s = three_variables({1.5, 4}, {-10, 10}, {0, 1});
    s.equations.push_back({{{0, 1.0}, {1, -1.0}}, 0.0});
    s.equations.push_back({{{1, 1.0}, {2, -2.0}}, 0.0});
    Box box = s.initial_box;
    REQUIRE(singc::propagate_constraints(s, box));
    CHECK(is_about(box[0], 1.5, 2.0));
    CHECK(is_about(box[2], 0.75, 1.0));
  }
}

TEST_CASE("constraint propagation proves a box empty only when no point satisfies its rows",
          "[propagation]") {
  SECTION("x + y = 3 over x, y in [0, 1]: empty") {
    QuadraticSystem s = three_variables({0, 1}, {0, 1}, {0, 1});
    s.equations.push_back({{{0, 1.0}, {1, 1.0}}, 3.0});
    Box box = s.initial_box;
    CHECK_FALSE(singc::propagate_constraints(s, box));
  }
  SECTION("x + y = 2 over x, y in [0, 1]: the one point (1, 1) stays") {
    QuadraticSystem s = three_variables({0, 1}, {0, 1}, {0, 1});
    s.equations.push_back({{{0, 1.0}, {1, 1.0}}, 2.0});
    Box box = s.initial_box;
    REQUIRE(singc::propagate_constraints(s, box));
    CHECK(box[0].contains(1.0));
    CHECK(box[1].contains(1.0));
  }
  SECTION("y = x^2 with y in [4, 9] and x in [-1, 1]: empty") {
    const QuadraticSystem s = square_of({-1, 1}, {4, 9});
    Box box = s.initial_box;
    CHECK_FALSE(singc::propagate_constraints(s, box));
  }
}
