// bind() and propagate_definitions() for the variables of the singularity sets: unit
// bounds, variables defined by an equation row, and chains of definitions.
#include "singular_models.hpp"
#include "test_models.hpp"

#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using singc::Box;
using singc::Interval;
using singc::QuadraticSystem;
using singc::VariableKind;

namespace {

/// The 3-slider's IO system (see test_models.hpp) bound with the given values.
QuadraticSystem bind_io(double L1, double L2, double epsilon = 1e-4) {
  const singc::Model& model = singc::test::three_slider();
  return singc::bind(model, model.systems[1], singc::Binding{{L1, L2}, epsilon, {}});
}

void check_encloses(Interval side, double lo, double hi) {
  CHECK(side.lo <= lo);
  CHECK(side.hi >= hi);
  CHECK(side.lo == Approx(lo).margin(1e-12));
  CHECK(side.hi == Approx(hi).margin(1e-12));
}

/// a in [1, 2], b = a^2, w1 = 3 b, w2 = w1 + a, w2^2: defined variables listed after their
/// users, so that each propagation pass resolves only one level of the chain.
QuadraticSystem chain() {
  QuadraticSystem s;
  s.set = "chain";
  s.variables = {{"w2^2", VariableKind::square, -1},
                 {"w2", VariableKind::defined, -1, 0, 0, 1},
                 {"w1", VariableKind::defined, -1, 0, 0, 0},
                 {"b", VariableKind::square, -1},
                 {"a", VariableKind::coordinate, -1}};
  s.equations = {{{{2, 1.0}, {3, -3.0}}, 0.0}, {{{1, 1.0}, {2, -1.0}, {4, -1.0}}, 0.0}};
  s.squares = {{0, 1}, {3, 4}};
  s.initial_box = {
      Interval::entire(), Interval::entire(), Interval::entire(), Interval::entire(), {1.0, 2.0}};
  return s;
}

}  // namespace

TEST_CASE("bind takes unit bounds from the variable table", "[bind]") {
  const QuadraticSystem s = bind_io(1.0, 1.0);
  REQUIRE(s.variables.size() == 16);
  SECTION("the sign-fixing first component is in [0, 1], the others in [-1, 1]") {
    CHECK(s.initial_box[3].lo == 0.0);
    CHECK(s.initial_box[3].hi == 1.0);
    CHECK(s.initial_box[4].lo == -1.0);
    CHECK(s.initial_box[4].hi == 1.0);
    CHECK(s.variables[3].lo == 0.0);
    CHECK(s.variables[5].row == 4);
  }
  SECTION("their squares and products follow") {
    check_encloses(s.initial_box[9], 0.0, 1.0);    // u1^2
    check_encloses(s.initial_box[12], -2.0, 2.0);  // yA*u1 with yA in [-2, 2]
  }
  SECTION("unit variables are primary, defined ones are not") {
    const std::vector<int> primary = s.primary_variables();
    CHECK(primary == std::vector<int>{0, 1, 2, 3, 4});
    CHECK(s.configuration_variables() == std::vector<int>{0, 1, 2});
  }
}

TEST_CASE("a defined variable is bounded by interval evaluation of its row", "[bind]") {
  SECTION("in bind: w = 2 yB*u2 over yB in [-2, 2], u2 in [-1, 1]") {
    const QuadraticSystem s = bind_io(1.0, 1.0);
    check_encloses(s.initial_box[5], -4.0, 4.0);
    SECTION("and the square of the defined variable follows it") {
      check_encloses(s.initial_box[11], 0.0, 16.0);
    }
  }
  SECTION("in propagate_definitions, on a narrower box") {
    const QuadraticSystem s = bind_io(1.0, 0.8);
    Box box = s.initial_box;
    box[1] = {0.5, 0.75};  // yB
    box[4] = {0.2, 0.4};   // u2
    box[5] = Interval::entire();
    box[13] = Interval::entire();
    REQUIRE(singc::propagate_definitions(s, box));
    check_encloses(box[13], 0.1, 0.3);
    check_encloses(box[5], 0.2, 0.6);
    check_encloses(box[11], 0.04, 0.36);
  }
  SECTION("a box whose defined side misses its row's value is empty") {
    const QuadraticSystem s = bind_io(1.0, 1.0);
    Box box = s.initial_box;
    box[5] = {4.5, 5.0};
    CHECK_FALSE(singc::propagate_definitions(s, box));
  }
  SECTION("and so is a box where w^2 >= epsilon cannot hold") {
    const QuadraticSystem s = bind_io(1.0, 1.0, 0.01);
    Box box = s.initial_box;
    box[1] = {-0.01, 0.01};  // yB near 0, so |w| <= 0.02 and w^2 <= 4e-4 < 0.01
    CHECK_FALSE(singc::interval_prune(s, box));
  }
}

TEST_CASE("definitions that chain reach a fixed point", "[bind]") {
  const QuadraticSystem s = chain();
  Box box = s.initial_box;
  REQUIRE(singc::propagate_definitions(s, box));
  check_encloses(box[3], 1.0, 4.0);     // b = a^2
  check_encloses(box[2], 3.0, 12.0);    // w1 = 3 b
  check_encloses(box[1], 4.0, 14.0);    // w2 = w1 + a
  check_encloses(box[0], 16.0, 196.0);  // w2^2
  SECTION("propagating again changes nothing") {
    Box again = box;
    REQUIRE(singc::propagate_definitions(s, again));
    for (std::size_t i = 0; i < box.size(); ++i) {
      CHECK(again[i].lo == box[i].lo);
      CHECK(again[i].hi == box[i].hi);
    }
  }
  SECTION("an inconsistent end of the chain empties the box") {
    box = s.initial_box;
    box[0] = {0.0, 15.0};  // w2^2 < 16 is impossible
    CHECK_FALSE(singc::propagate_definitions(s, box));
  }
}

TEST_CASE("propagation never removes a point that satisfies the definitions", "[bind]") {
  const QuadraticSystem s = bind_io(1.0, 1.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-1.0, 1.0), exponent(-9.0, 0.0);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> x(16);
    for (int i = 0; i < 5; ++i) x[i] = value(rng);
    for (const singc::Square& q : s.squares) x[q.y] = x[q.x] * x[q.x];
    for (const singc::Product& p : s.products) x[p.z] = x[p.x] * x[p.y];
    x[5] = 2.0 * x[13];
    x[11] = x[5] * x[5];
    Box box;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool primary = singc::is_primary(s.variables[i].kind);
      box.push_back(primary || trial % 2 == 0 ? Interval(x[i] - std::pow(10.0, exponent(rng)),
                                                         x[i] + std::pow(10.0, exponent(rng)))
                                              : Interval::entire());
    }
    REQUIRE(singc::propagate_definitions(s, box));
    CHECK(singc::contains(box, x));
  }
}

TEST_CASE("bind rejects malformed unit and defined variables", "[bind]") {
  using Catch::Matchers::Contains;
  const singc::Model& model = singc::test::three_slider();
  singc::Variable variables[16];
  std::copy(model.systems[1].variables, model.systems[1].variables + 16, variables);
  singc::SystemModel system = model.systems[1];
  system.variables = variables;
  const singc::Binding binding{{1.0, 1.0}, 1e-4, {}};
  SECTION("a unit variable with lo > hi") {
    variables[3].lo = 2.0;
    CHECK_THROWS_WITH(singc::bind(model, system, binding), Contains("unit variable 'u1'"));
  }
  SECTION("a defined variable pointing at a row it is not in") {
    variables[5].row = 2;
    CHECK_THROWS_WITH(singc::bind(model, system, binding), Contains("defined variable 'w'"));
  }
  SECTION("a defined variable pointing at an inequality row") {
    variables[5].row = 6;
    CHECK_THROWS_WITH(singc::bind(model, system, binding), Contains("defined variable 'w'"));
  }
}

TEST_CASE("the hand-built singularity systems put their kernel vectors' signs in [0, 1]",
          "[bind]") {
  for (const QuadraticSystem& s : singc::test::slider_singularity_systems(1.0, 1.0, 1e-4)) {
    INFO(s.set);
    CHECK(s.configuration_variables() == std::vector<int>{0, 1, 2});
    bool first_unit = true;
    for (std::size_t i = 0; i < s.variables.size(); ++i) {
      if (s.variables[i].kind != VariableKind::unit) continue;
      CHECK(s.initial_box[i].lo == (first_unit ? 0.0 : -1.0));
      first_unit = false;
    }
  }
}
