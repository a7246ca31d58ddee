// Which C-spaces are graphs over their free quantities, and the enclosure of the configuration
// over a box of them, checked against configurations computed here: a planar leg whose angle
// and length follow from where its end is (a polar pair), with and without a limit on the
// length that cuts the C-space.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "sets/quantity_chart.hpp"

namespace {

using singc::Interval;
using singc::QuadraticSystem;
using singc::VariableKind;
using singc::detail::QuantityChart;
constexpr double pi = std::numbers::pi;

/// A crank t of length 1 about (2, 0) and a leg from the origin to the crank's end: its angle
/// q and its length r in [shortest, 5] follow, r cos q = 2 + cos t and r sin q = sin t.
QuadraticSystem leg_cspace(double shortest) {
  QuadraticSystem s;
  s.set = "cspace";
  s.quantities = {{"t", singc::QuantityKind::angle, {-pi, pi}},
                  {"q", singc::QuantityKind::angle, {-pi, pi}},
                  {"r", singc::QuantityKind::coordinate, {shortest, 5}}};
  s.variables = {{"cos(t)", VariableKind::cosine, 0},     {"sin(t)", VariableKind::sine, 0},
                 {"cos(q)", VariableKind::cosine, 1},     {"sin(q)", VariableKind::sine, 1},
                 {"r", VariableKind::coordinate, 2},      {"cos(q)*r", VariableKind::product, -1},
                 {"sin(q)*r", VariableKind::product, -1}, {"cos(t)^2", VariableKind::square, -1},
                 {"sin(t)^2", VariableKind::square, -1},  {"cos(q)^2", VariableKind::square, -1},
                 {"sin(q)^2", VariableKind::square, -1}};
  s.equations = {{{{7, 1.0}, {8, 1.0}}, 1.0},
                 {{{9, 1.0}, {10, 1.0}}, 1.0},
                 {{{5, 1.0}, {0, -1.0}}, 2.0},
                 {{{6, 1.0}, {1, -1.0}}, 0.0}};
  s.squares = {{7, 0}, {8, 1}, {9, 2}, {10, 3}};
  s.products = {{5, 2, 4}, {6, 3, 4}};
  s.initial_box = {{-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {shortest, 5}, {-5, 5},
                   {-5, 5}, {0, 1},  {0, 1},  {0, 1},  {0, 1}};
  return s;
}

/// The leg's length at crank angle t.
double length_at(double t) {
  return std::hypot(2 + std::cos(t), std::sin(t));
}

}  // namespace

TEST_CASE("a leg's angle and length that follow from its end are no axes of the chart",
          "[runtime][chart]") {
  const QuadraticSystem s = leg_cspace(0.5);
  const auto chart = QuantityChart::of(s);
  REQUIRE(chart);
  REQUIRE(chart->axes().size() == 1);
  CHECK(chart->axes()[0].quantity == 0);

  SECTION("every configuration over a box lies in its enclosure, which the C-space covers whole") {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 2000; ++trial) {
      const double lo = -pi + 2 * pi * unit(random), width = std::min(pi - lo, unit(random));
      const Interval side{lo, lo + width};
      singc::Box box;
      REQUIRE(chart->cover({side}, box) == QuantityChart::Cover::whole);
      for (int k = 0; k <= 20; ++k) {
        const double t = side.lo + side.width() * k / 20;
        const double r = length_at(t), q = std::atan2(std::sin(t), 2 + std::cos(t));
        CHECK(box[4].contains(r));
        CHECK(box[2].contains(std::cos(q)));
        CHECK(box[3].contains(std::sin(q)));
      }
    }
  }
  SECTION("a point of the axes gives the configuration to rounding") {
    for (const double t : {-3.0, -1.0, 0.0, 0.5, 2.5}) {
      const std::vector<double> q = chart->quantities_at({t});
      CHECK(q[0] == t);
      CHECK(std::abs(q[1] - std::atan2(std::sin(t), 2 + std::cos(t))) < 1e-14);
      CHECK(std::abs(q[2] - length_at(t)) < 1e-14);
    }
  }
}

TEST_CASE("a limit on a leg's length cuts the chart: the boxes it crosses are never whole",
          "[runtime][chart]") {
  // The length runs over [1, 3]; at least 1.5 removes the crank angles near pi.
  const QuadraticSystem s = leg_cspace(1.5);
  const auto chart = QuantityChart::of(s);
  REQUIRE(chart);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int whole = 0, part = 0, none = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double lo = -pi + 2 * pi * unit(random), width = std::min(pi - lo, 0.5 * unit(random));
    const Interval side{lo, lo + width};
    singc::Box box;
    const QuantityChart::Cover cover = chart->cover({side}, box);
    for (int k = 0; k <= 20; ++k) {
      const double t = side.lo + side.width() * k / 20;
      const bool on_cspace = length_at(t) >= 1.5;
      if (cover == QuantityChart::Cover::whole) CHECK(on_cspace);
      if (cover == QuantityChart::Cover::none) CHECK_FALSE(on_cspace);
      if (on_cspace) CHECK(box[4].contains(length_at(t)));
    }
    (cover == QuantityChart::Cover::whole  ? whole
     : cover == QuantityChart::Cover::part ? part
                                           : none) += 1;
  }
  // Not vacuous: each answer is given.
  CHECK(whole > 0);
  CHECK(part > 0);
  CHECK(none > 0);
}

TEST_CASE("a row that ties free quantities, or a length of either sign, makes no chart",
          "[runtime][chart]") {
  SECTION("a length that may be negative: its angle is not fixed by its end") {
    QuadraticSystem s = leg_cspace(0.5);
    s.quantities[2].range = {-5, 5};
    s.initial_box[4] = {-5, 5};
    CHECK_FALSE(QuantityChart::of(s));
  }
  SECTION("x y = 1 of two free coordinates: a curve, not the square") {
    QuadraticSystem s;
    s.set = "cspace";
    s.quantities = {{"x", singc::QuantityKind::coordinate, {0.1, 4}},
                    {"y", singc::QuantityKind::coordinate, {0.1, 4}}};
    s.variables = {{"x", VariableKind::coordinate, 0},
                   {"y", VariableKind::coordinate, 1},
                   {"x*y", VariableKind::product, -1}};
    s.equations = {{{{2, 1.0}}, 1.0}};
    s.products = {{2, 0, 1}};
    s.initial_box = {{0.1, 4}, {0.1, 4}, {0.01, 16}};
    CHECK_FALSE(QuantityChart::of(s));
  }
}

TEST_CASE("a tip's row with products of angles that no other row holds defines the tip",
          "[runtime][chart]") {
  // e = cos(t) cos(u), as a spatial arm's tip row holds products of its angles: the product
  // appears in that row only, yet the row defines e, not the product.
  QuadraticSystem s;
  s.set = "cspace";
  s.quantities = {{"t", singc::QuantityKind::angle, {-pi, pi}},
                  {"u", singc::QuantityKind::angle, {-pi, pi}},
                  {"e", singc::QuantityKind::coordinate, {-1, 1}}};
  s.variables = {
      {"cos(t)", VariableKind::cosine, 0},    {"sin(t)", VariableKind::sine, 0},
      {"cos(u)", VariableKind::cosine, 1},    {"sin(u)", VariableKind::sine, 1},
      {"e", VariableKind::coordinate, 2},     {"cos(t)*cos(u)", VariableKind::product, -1},
      {"cos(t)^2", VariableKind::square, -1}, {"sin(t)^2", VariableKind::square, -1},
      {"cos(u)^2", VariableKind::square, -1}, {"sin(u)^2", VariableKind::square, -1}};
  s.equations = {
      {{{6, 1.0}, {7, 1.0}}, 1.0}, {{{8, 1.0}, {9, 1.0}}, 1.0}, {{{4, 1.0}, {5, -1.0}}, 0.0}};
  s.squares = {{6, 0}, {7, 1}, {8, 2}, {9, 3}};
  s.products = {{5, 0, 2}};
  s.initial_box = {{-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1},
                   {-1, 1}, {0, 1},  {0, 1},  {0, 1},  {0, 1}};
  const auto chart = QuantityChart::of(s);
  REQUIRE(chart);
  CHECK(chart->axes().size() == 2);
  for (const double t : {-2.0, 0.3, 1.0})
    for (const double u : {-1.0, 0.5, 3.0})
      CHECK(std::abs(chart->quantities_at({t, u})[2] - std::cos(t) * std::cos(u)) < 1e-14);
}
