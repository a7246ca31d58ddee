// The membership test (has_solution_within, first_solution_box): complete, so it never answers
// no for a box around a true solution, and it proves boxes without solutions empty.
#include "singular_models.hpp"
#include "test_models.hpp"

#include <singc/solver.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using singc::Box;
using singc::Interval;
using singc::QuadraticSystem;

namespace {

singc::SolverOptions with_sigma(double sigma) {
  singc::SolverOptions options;
  options.sigma = sigma;
  return options;
}

/// A configuration box reaching a random distance in [1e-9, 1] either side of each value.
Box random_box_around(const std::vector<double>& configuration, std::mt19937& rng) {
  std::uniform_real_distribution<double> exponent(-9.0, 0.0);
  Box box;
  for (double v : configuration) {
    box.push_back({v - std::pow(10.0, exponent(rng)), v + std::pow(10.0, exponent(rng))});
  }
  return box;
}

}  // namespace

TEST_CASE("the membership test finds a solution in a box that holds one", "[membership]") {
  const QuadraticSystem circle = singc::test::circle_line(0.0);
  const double r = std::sqrt(0.5);
  singc::SolverStats stats;
  SECTION("a wide box") {
    CHECK(singc::has_solution_within(circle, {{0.5, 1.0}, {0.5, 1.0}}, with_sigma(1e-3), stats));
    CHECK(stats.boxes_processed > 0);
    CHECK(stats.lps_solved > 0);
    CHECK(stats.solution_boxes == 1);
  }
  SECTION("a tiny box around the root") {
    const Box tiny = {{r - 1e-12, r + 1e-12}, {r - 1e-12, r + 1e-12}};
    CHECK(singc::has_solution_within(circle, tiny, with_sigma(1e-3), stats));
  }
  SECTION("the solution box returned lies inside the box searched") {
    Box start = circle.initial_box;
    start[0] = {-1.0, 0.0};
    const std::optional<Box> found =
        singc::first_solution_box(circle, start, with_sigma(1e-4), stats);
    REQUIRE(found.has_value());
    CHECK((*found)[0].contains(-r));
    CHECK((*found)[0].width() < 1e-4);
    CHECK((*found)[0].hi <= 0.0);
  }
  SECTION("it stops at the first solution box, unlike solve") {
    singc::SolverStats all;
    const singc::SolverStats solved = singc::solve(circle, with_sigma(1e-3), [](const Box&) {});
    CHECK(singc::has_solution_within(circle, {{-3.0, 3.0}, {-3.0, 3.0}}, with_sigma(1e-3), all));
    CHECK(all.boxes_processed < solved.boxes_processed);
  }
}

TEST_CASE("the membership test proves a box without solutions empty", "[membership]") {
  singc::SolverStats stats;
  SECTION("a box of the circle-line system missing both roots") {
    const QuadraticSystem circle = singc::test::circle_line(0.0);
    CHECK_FALSE(
        singc::has_solution_within(circle, {{0.0, 0.6}, {-3.0, 3.0}}, with_sigma(1e-3), stats));
    CHECK(stats.solution_boxes == 0);
    CHECK(stats.empty_boxes == stats.boxes_processed);
  }
  SECTION("a system without solutions") {
    CHECK_FALSE(singc::has_solution_within(singc::test::circle_line(4.0),
                                           {{-3.0, 3.0}, {-3.0, 3.0}}, with_sigma(1e-3), stats));
  }
  SECTION("a configuration box outside the system's box needs no search") {
    const QuadraticSystem circle = singc::test::circle_line(0.0);
    CHECK_FALSE(
        singc::has_solution_within(circle, {{5.0, 6.0}, {0.0, 1.0}}, with_sigma(1e-3), stats));
    CHECK(stats.boxes_processed == 0);
  }
  SECTION("the 3-slider's RO system away from its configurations (+-0.6, 0, +-0.8)") {
    const auto systems = singc::test::slider_singularity_systems(1.0, 0.8, 1e-4);
    const QuadraticSystem& ro = systems[3];
    CHECK(singc::has_solution_within(ro, {{0.5, 0.7}, {-0.1, 0.1}, {0.7, 0.9}}, with_sigma(1e-3),
                                     stats));
    CHECK_FALSE(singc::has_solution_within(ro, {{0.9, 1.1}, {0.7, 0.9}, {-0.1, 0.1}},
                                           with_sigma(1e-3), stats));
  }
  SECTION("a configuration box of the wrong size is an error") {
    CHECK_THROWS_AS(singc::has_solution_within(singc::test::circle_line(0.0), {{0.0, 1.0}},
                                               with_sigma(1e-3), stats),
                    std::invalid_argument);
  }
}

TEST_CASE("the membership test never says no around a true solution", "[membership]") {
  std::mt19937 rng(5);
  singc::SolverStats stats;
  SECTION("3-slider C-space points") {
    const singc::Model& model = singc::test::three_slider();
    for (const double L2 : {1.0, 0.8}) {
      const QuadraticSystem cspace =
          singc::bind(model, model.systems[0], singc::Binding{{1.0, L2}, 1e-4, {}});
      for (int k = 0; k < 40; ++k) {
        std::vector<double> point = singc::test::three_slider_point(
            1.0, L2, k * std::numbers::pi / 20 + 0.01, k % 2 ? 1.0 : -1.0);
        point.resize(3);
        const Box box = random_box_around(point, rng);
        CHECK(singc::has_solution_within(cspace, box, with_sigma(0.05), stats));
      }
    }
  }
  SECTION("3-slider singular configurations, for every type they have") {
    // (configuration, the types of singularity_types order it has), L1 = 1, L2 = 0.8.
    const auto systems = singc::test::slider_singularity_systems(1.0, 0.8, 1e-4);
    const std::vector<std::pair<std::vector<double>, std::vector<int>>> cases = {
        {{1.0, 0.8, 0.0}, {0, 1, 4, 5, 6}},  {{-1.0, 0.8, 0.0}, {0, 1, 4, 5, 6}},
        {{1.0, -0.8, 0.0}, {0, 1, 4, 5, 6}}, {{-1.0, -0.8, 0.0}, {0, 1, 4, 5, 6}},
        {{0.6, 0.0, 0.8}, {0, 3, 4}},        {{-0.6, 0.0, 0.8}, {0, 3, 4}},
        {{0.6, 0.0, -0.8}, {0, 3, 4}},       {{-0.6, 0.0, -0.8}, {0, 3, 4}}};
    for (const auto& [configuration, types] : cases) {
      for (const int type : types) {
        for (int k = 0; k < 5; ++k) {
          const Box box = random_box_around(configuration, rng);
          INFO(systems[static_cast<std::size_t>(type)].set << " around " << configuration[0] << ", "
                                                           << configuration[1]);
          CHECK(singc::has_solution_within(systems[static_cast<std::size_t>(type)], box,
                                           with_sigma(1e-3), stats));
        }
      }
    }
  }
}
