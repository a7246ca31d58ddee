// The adaptive paving of aspects on a chart: which C-spaces are graphs over their free
// quantities, boxes proven free kept whole, regions joined by shared faces only (never by a
// corner), and across the seam of a whole turn.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <set>

#include "sets/chart_paving.hpp"

namespace {

using singc::Interval;
using singc::QuadraticSystem;
using singc::VariableKind;
using singc::detail::ChartLeaf;
using singc::detail::ChartVerdict;
using singc::detail::QuantityChart;
constexpr double pi = std::numbers::pi;

/// The C-space of two free coordinates x, y in [0, 4], without equations.
QuadraticSystem square_cspace() {
  QuadraticSystem s;
  s.set = "cspace";
  s.quantities = {{"x", singc::QuantityKind::coordinate, {0, 4}},
                  {"y", singc::QuantityKind::coordinate, {0, 4}}};
  s.variables = {{"x", VariableKind::coordinate, 0}, {"y", VariableKind::coordinate, 1}};
  s.initial_box = {{0, 4}, {0, 4}};
  return s;
}

/// The C-space of one angle t, a whole turn: cos^2 + sin^2 = 1, and a coordinate e defined by
/// e - 2 cos t = 0.
QuadraticSystem circle_cspace() {
  QuadraticSystem s;
  s.set = "cspace";
  s.quantities = {{"t", singc::QuantityKind::angle, {-pi, pi}},
                  {"e", singc::QuantityKind::coordinate, {-2, 2}}};
  s.variables = {{"cos(t)", VariableKind::cosine, 0},
                 {"sin(t)", VariableKind::sine, 0},
                 {"e", VariableKind::coordinate, 1},
                 {"cos(t)^2", VariableKind::square, -1},
                 {"sin(t)^2", VariableKind::square, -1}};
  s.equations = {{{{3, 1.0}, {4, 1.0}}, 1.0}, {{{2, 1.0}, {0, -2.0}}, 0.0}};
  s.squares = {{3, 0}, {4, 1}};
  s.initial_box = {{-1, 1}, {-1, 1}, {-2, 2}, {0, 1}, {0, 1}};
  return s;
}

singc::SolverOptions at_sigma(double sigma) {
  singc::SolverOptions options;
  options.sigma = sigma;
  options.threads = 2;
  return options;
}

std::set<int> regions_of(const singc::detail::ChartPaving& paving) {
  std::set<int> ids;
  for (const ChartLeaf& leaf : paving.leaves)
    if (leaf.region >= 0) ids.insert(leaf.region);
  return ids;
}

}  // namespace

TEST_CASE("a C-space is a chart over its free quantities when no row ties them",
          "[aspects][chart]") {
  SECTION("free coordinates are its axes") {
    const QuadraticSystem s = square_cspace();
    const std::optional<QuantityChart> chart = QuantityChart::of(s);
    REQUIRE(chart);
    CHECK(chart->axes().size() == 2);
  }
  SECTION("an angle is an axis cut at the quarter turns, a coordinate of its own row is not") {
    const QuadraticSystem s = circle_cspace();
    const std::optional<QuantityChart> chart = QuantityChart::of(s);
    REQUIRE(chart);
    REQUIRE(chart->axes().size() == 1);
    CHECK(chart->axes()[0].circle);
    CHECK(chart->axes()[0].cuts == std::vector<double>{-pi, -pi / 2, 0, pi / 2, pi});
    singc::Box box;
    REQUIRE(chart->enclose({{0.1, 0.2}}, box));
    // e = 2 cos t over t in [0.1, 0.2]
    CHECK(box[2].lo <= 2 * std::cos(0.2));
    CHECK(box[2].hi >= 2 * std::cos(0.1));
    CHECK(box[2].width() < 0.1);
  }
  SECTION("a row that ties two free quantities (a loop) is no chart") {
    QuadraticSystem s = square_cspace();
    s.equations = {{{{0, 1.0}, {1, 1.0}}, 4.0}};  // x + y = 4: y follows from x
    CHECK(QuantityChart::of(s)->axes().size() == 1);
    s.equations.push_back({{{0, 1.0}, {1, -1.0}}, 0.0});  // and x = y: no row of its own
    CHECK_FALSE(QuantityChart::of(s));
  }
}

TEST_CASE("the paving joins free boxes by shared faces and never by corners", "[aspects][chart]") {
  const QuadraticSystem s = square_cspace();
  const QuantityChart chart = *QuantityChart::of(s);
  SECTION("a checkerboard of free cells is as many regions as cells") {
    // Boxes are split down to width 1 (sigma 1.5); there, cells whose corner (i, j) has i + j
    // even are free, the others undecided: free cells touch only at corners.
    const auto test = [](const std::vector<Interval>& sides, bool finest) {
      if (!finest) return ChartVerdict::undecided;
      const int i = int(std::floor(sides[0].lo)), j = int(std::floor(sides[1].lo));
      return (i + j) % 2 == 0 ? ChartVerdict::free : ChartVerdict::undecided;
    };
    const auto paving = singc::detail::pave_chart(chart, test, at_sigma(1.5), {});
    CHECK(paving.leaves.size() == 16);
    CHECK(regions_of(paving).size() == 8);
    CHECK(paving.regions == 8);
  }
  SECTION("a free box is kept whole at any size, and split only where the test cannot say") {
    // Free wherever the box misses the line x = 1.
    const auto test = [](const std::vector<Interval>& sides, bool) {
      return sides[0].contains(1.0) ? ChartVerdict::undecided : ChartVerdict::free;
    };
    const auto paving = singc::detail::pave_chart(chart, test, at_sigma(0.01), {});
    CHECK(paving.regions == 2);
    double widest = 0.0;
    std::size_t free = 0, undecided = 0;
    for (const ChartLeaf& leaf : paving.leaves) {
      if (leaf.region < 0) {
        ++undecided;
        continue;
      }
      ++free;
      widest = std::max(widest, leaf.sides[0].width());
      // Left of the line is one region, right of it the other.
      CHECK((leaf.sides[0].hi <= 1.0) == (leaf.region == 0));
    }
    CHECK(widest == 2.0);  // the right half, never split
    // The free boxes follow the line's length at sigma, not the square's area at sigma.
    CHECK(free < undecided + 64);
  }
}

TEST_CASE("the paving joins boxes across the seam of a whole turn", "[aspects][chart]") {
  const QuadraticSystem s = circle_cspace();
  const QuantityChart chart = *QuantityChart::of(s);
  const auto missing = [](std::vector<double> points) {
    return [points](const std::vector<Interval>& sides, bool) {
      for (const double p : points)
        if (sides[0].contains(p)) return ChartVerdict::undecided;
      return ChartVerdict::free;
    };
  };
  SECTION("a circle without one point is one region") {
    const auto paving = singc::detail::pave_chart(chart, missing({0.3}), at_sigma(0.01), {});
    CHECK(paving.regions == 1);
  }
  SECTION("a circle without two points is two regions, one of them across the seam") {
    const auto paving = singc::detail::pave_chart(chart, missing({0.3, 2.0}), at_sigma(0.01), {});
    CHECK(paving.regions == 2);
    std::set<int> at_seam;
    for (const ChartLeaf& leaf : paving.leaves)
      if (leaf.region >= 0 && (leaf.sides[0].lo == -pi || leaf.sides[0].hi == pi))
        at_seam.insert(leaf.region);
    CHECK(at_seam.size() == 1);
  }
}
