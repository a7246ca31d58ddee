// bind(): from a Model's tables and the run's choices to a numeric system and initial box.
#include "test_models.hpp"

#include <singc/quadratic_system.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

using singc::Binding;
using singc::Interval;
using singc::QuadraticSystem;
constexpr double pi = std::numbers::pi;

namespace {

QuadraticSystem bind_slider(double L1, double L2) {
  const singc::Model& model = singc::test::three_slider();
  return singc::bind(model, model.systems[0], Binding{{L1, L2}, 1e-4, {}});
}

/// The angle arm with t in [lo, hi] and the given fixes (0 = t, 1 = u).
QuadraticSystem bind_arm(double lo, double hi, std::map<int, double> fixes = {},
                         double epsilon = 1e-4) {
  const singc::Model& model = singc::test::angle_arm();
  return singc::bind(model, model.systems[0], Binding{{lo, hi}, epsilon, std::move(fixes)});
}

/// The value of the chord inequality row (a.x - b) at a point of the (c, s) plane.
double chord_value(const QuadraticSystem& s, double c, double sn) {
  const singc::LinearRow& row = s.inequalities.back();
  std::vector<double> x(s.variables.size(), 0.0);
  x[0] = c, x[1] = sn;
  double sum = 0.0;
  for (const singc::LinearTerm& t : row.terms) sum += t.coefficient * x[t.column];
  return sum - row.rhs;
}

void check_near(Interval side, double lo, double hi) {
  CHECK(side.lo <= lo);
  CHECK(side.hi >= hi);
  CHECK(side.lo == Approx(lo).margin(1e-12));
  CHECK(side.hi == Approx(hi).margin(1e-12));
}

}  // namespace

TEST_CASE("bind takes coordinate bounds from the quantity ranges", "[bind]") {
  const QuadraticSystem s = bind_slider(1.0, 0.8);
  REQUIRE(s.initial_box.size() == 6);
  for (int i = 0; i < 3; ++i) check_near(s.initial_box[i], -1.8, 1.8);
  SECTION("and the squares' bounds by interval propagation") {
    for (int i = 3; i < 6; ++i) check_near(s.initial_box[i], 0.0, 1.8 * 1.8);
  }
  SECTION("parameter values reach linear_data") {
    REQUIRE(s.equations.size() == 2);
    CHECK(s.equations[0].rhs == 1.0);
    CHECK(s.equations[1].rhs == Approx(0.64));
    CHECK(s.equations[0].terms.size() == 2);
    CHECK(s.kernels != nullptr);
    CHECK(s.parameters == std::vector<double>{1.0, 0.8});
  }
  SECTION("names come along for the reports") {
    CHECK(s.mechanism == "three_slider");
    CHECK(s.set == "cspace");
    CHECK(s.variables[3].name == "yA^2");
    CHECK(s.quantities[2].name == "xC");
  }
}

TEST_CASE("bind encloses cos and sin of the angle range", "[bind]") {
  SECTION("[-90deg, 90deg]") {
    const QuadraticSystem s = bind_arm(-pi / 2, pi / 2);
    check_near(s.initial_box[0], 0.0, 1.0);
    check_near(s.initial_box[1], -1.0, 1.0);
  }
  SECTION("[0, 30deg]") {
    const QuadraticSystem s = bind_arm(0.0, pi / 6);
    check_near(s.initial_box[0], std::sqrt(3.0) / 2, 1.0);
    check_near(s.initial_box[1], 0.0, 0.5);
    SECTION("with the product bound propagated from c_t and u") {
      check_near(s.initial_box[6], -1.0, 2.0);
    }
  }
  SECTION("the full circle has no chord inequality") {
    const QuadraticSystem s = bind_arm(-pi, pi);
    check_near(s.initial_box[0], -1.0, 1.0);
    check_near(s.initial_box[1], -1.0, 1.0);
    CHECK(s.inequalities.size() == 1);  // only the model's own u^2 >= epsilon
  }
}

TEST_CASE("the chord inequality holds on the arc and excludes points off it", "[bind]") {
  for (const auto& [lo, hi] : {std::pair{-pi / 2, pi / 2}, {0.0, pi / 6}, {2.0, 5.5}}) {
    const QuadraticSystem s = bind_arm(lo, hi);
    REQUIRE(s.inequalities.size() == 2);
    for (int k = 0; k <= 1000; ++k) {
      const double t = lo + (hi - lo) * k / 1000.0;
      CHECK(chord_value(s, std::cos(t), std::sin(t)) >= 0.0);
    }
    // The point of the circle opposite the arc's middle is off the arc; so is the chord's
    // midpoint pulled towards the centre, for arcs shorter than a half circle.
    const double m = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
    if (h < pi / 2) {
      const double r = 0.99 * std::cos(h);
      CHECK(chord_value(s, r * std::cos(m), r * std::sin(m)) < 0.0);
    }
    CHECK(chord_value(s, -std::cos(m), -std::sin(m)) < 0.0);
  }
}

TEST_CASE("fixes pin quantities and their auxiliaries", "[bind]") {
  SECTION("an angle is pinned to cos and sin of its value") {
    const QuadraticSystem s = bind_arm(-pi, pi, {{0, pi / 6}});
    CHECK(s.initial_box[0].contains(std::cos(pi / 6)));
    CHECK(s.initial_box[0].width() < 1e-14);
    CHECK(s.initial_box[1].contains(0.5));
    CHECK(s.initial_box[1].width() < 1e-14);
    CHECK(s.initial_box[3].contains(0.75));  // c_t^2
    CHECK(s.initial_box[3].width() < 1e-13);
  }
  SECTION("a coordinate is pinned to its value, one ulp each side") {
    const QuadraticSystem s = bind_arm(-pi, pi, {{1, 0.5}});
    CHECK(s.initial_box[2].lo == std::nextafter(0.5, 0.0));
    CHECK(s.initial_box[2].hi == std::nextafter(0.5, 1.0));
    CHECK(s.initial_box[5].contains(0.25));  // u^2
    CHECK(s.initial_box[5].width() < 1e-15);
    CHECK(s.initial_box[6].width() < 1.0 + 1e-12);  // c_t*u in [-0.5, 0.5]
  }
}

TEST_CASE("epsilon reaches the inequality rows", "[bind]") {
  const QuadraticSystem s = bind_arm(-pi, pi, {}, 0.25);
  REQUIRE(s.inequalities.size() == 1);
  CHECK(s.inequalities[0].rhs == 0.25);
}

TEST_CASE("bind rejects bad ranges, parameters and fixes", "[bind]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(bind_arm(1.0, 0.0), Contains("range of 't'"));
  CHECK_THROWS_AS(bind_arm(NAN, 1.0), std::invalid_argument);
  CHECK_THROWS_WITH(bind_arm(-pi, pi, {{1, 5.0}}), Contains("outside its range"));
  CHECK_THROWS_AS(bind_arm(-pi, pi, {{7, 0.0}}), std::invalid_argument);
  const singc::Model& model = singc::test::three_slider();
  CHECK_THROWS_WITH(singc::bind(model, model.systems[0], Binding{{1.0}, 1e-4, {}}),
                    Contains("expected 2 parameter values"));
}
