// What BoundaryOverChart proves of a boundary set over a box of a chart's axes: a box is free
// only when the set is proven absent there, by interval evaluation of every system of a union
// or by a membership test that ran to its end. The boundary here is cos t = -1/4 over a free
// angle t, so it meets the box around t = acos(-1/4) and misses the box around t = 0.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <numbers>

#include "sets/boundary_over_chart.hpp"

namespace {

using singc::Interval;
using singc::QuadraticSystem;
using singc::VariableKind;
using singc::detail::BoundaryOverChart;
using singc::detail::ChartVerdict;
using singc::detail::QuantityChart;
constexpr double pi = std::numbers::pi;

/// A free angle t: cos^2 + sin^2 = 1.
QuadraticSystem circle() {
  QuadraticSystem s;
  s.set = "cspace";
  s.quantities = {{"t", singc::QuantityKind::angle, {-pi, pi}}};
  s.variables = {{"cos(t)", VariableKind::cosine, 0},
                 {"sin(t)", VariableKind::sine, 0},
                 {"cos(t)^2", VariableKind::square, -1},
                 {"sin(t)^2", VariableKind::square, -1}};
  s.equations = {{{{2, 1.0}, {3, 1.0}}, 1.0}};
  s.squares = {{2, 0}, {3, 1}};
  s.initial_box = {{-1, 1}, {-1, 1}, {0, 1}, {0, 1}};
  return s;
}

/// The circle with w = cos t defined and w = `value`: a system without a kernel matrix, so
/// that the membership test decides at the finest boxes.
QuadraticSystem cosine_at(double value) {
  QuadraticSystem s = circle();
  s.set = "boundary";
  s.variables.push_back({"w", VariableKind::defined, -1, -1.0, 1.0, 1});
  s.equations.push_back({{{4, 1.0}, {0, -1.0}}, 0.0});
  s.equations.push_back({{{4, 1.0}}, value});
  s.initial_box.push_back({-1, 1});
  return s;
}

const double crossing = std::acos(-0.25);
const std::vector<Interval> around_crossing = {{crossing - 0.01, crossing + 0.01}};
const std::vector<Interval> around_zero = {{-0.01, 0.01}};

singc::SolverOptions with_sigma(double sigma) {
  singc::SolverOptions options;
  options.sigma = sigma;
  options.threads = 1;
  return options;
}

}  // namespace

TEST_CASE("a boundary over a chart is free where it is proven absent, and only there",
          "[runtime][chart]") {
  const QuadraticSystem cspace = circle();
  const auto chart = QuantityChart::of(cspace);
  REQUIRE(chart);
  REQUIRE(chart->axes().size() == 1);
  const QuadraticSystem boundary = cosine_at(-0.25);
  SECTION("the set crosses one box and misses the other") {
    BoundaryOverChart walls(*chart, cspace, boundary, with_sigma(1e-3));
    CHECK_FALSE(walls.has_kernel());
    CHECK(walls(around_crossing, true) == ChartVerdict::undecided);
    CHECK(walls(around_zero, true) == ChartVerdict::free);
  }
  SECTION("a membership test cut short by a stop proves nothing") {
    const std::atomic<bool> stop{true};
    singc::SolverOptions options = with_sigma(1e-3);
    options.stop = &stop;
    BoundaryOverChart walls(*chart, cspace, boundary, options);
    CHECK(walls(around_crossing, true) == ChartVerdict::undecided);
  }
  SECTION("over a union, a box is free only when every system of it is absent") {
    // The set's own system has no solution anywhere (cos t = 5); its alternative is the crossing.
    QuadraticSystem set = cosine_at(5.0);
    set.alternatives.push_back(boundary);
    BoundaryOverChart walls(*chart, cspace, set, with_sigma(1e-3));
    CHECK(walls(around_crossing, true) == ChartVerdict::undecided);
    CHECK(walls(around_zero, true) == ChartVerdict::free);
  }
}
