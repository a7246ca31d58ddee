// shrink(): constraint propagation and LP box shrinking never remove a solution, yet do narrow
// boxes and discard empty ones.
#include "test_models.hpp"

#include <singc/solver.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using singc::Box;
using singc::Interval;

namespace {

/// A random box containing the point: each side reaches a random distance (from 1e-9 to 1)
/// either way. Auxiliary sides are either random too or left to interval propagation.
Box random_box_around(const singc::QuadraticSystem& system, const std::vector<double>& point,
                      std::mt19937& rng) {
  std::uniform_real_distribution<double> exponent(-9.0, 0.0);
  const bool random_auxiliaries = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
  Box box;
  for (std::size_t i = 0; i < point.size(); ++i) {
    const bool primary = singc::is_primary(system.variables[i].kind);
    if (!primary && !random_auxiliaries) {
      box.push_back(Interval::entire());
      continue;
    }
    box.push_back(
        {point[i] - std::pow(10.0, exponent(rng)), point[i] + std::pow(10.0, exponent(rng))});
  }
  return box;
}

/// Shrinks many random boxes around each point; every point must stay inside its box.
void check_shrink_keeps(const singc::QuadraticSystem& system,
                        const std::vector<std::vector<double>>& points, int boxes_per_point,
                        const singc::SolverOptions& options = {}) {
  std::mt19937 rng(7);
  singc::SolverStats stats;
  for (const std::vector<double>& point : points) {
    for (int k = 0; k < boxes_per_point; ++k) {
      const Box box = random_box_around(system, point, rng);
      const std::optional<Box> shrunk = singc::shrink(system, box, options, stats);
      REQUIRE(shrunk.has_value());
      CHECK(singc::contains(*shrunk, point));
    }
  }
  CHECK(stats.lps_solved > 0);
}

singc::QuadraticSystem bind_slider(double L1, double L2) {
  const singc::Model& model = singc::test::three_slider();
  return singc::bind(model, model.systems[0], singc::Binding{{L1, L2}, 1e-4, {}});
}

/// 40 points of the 3-slider curves with L1 = 1, the bifurcations (0, 0, +-1) and the turning
/// points (+-1, +-L2, 0) among them.
std::vector<std::vector<double>> slider_points(double L2) {
  std::vector<std::vector<double>> points;
  for (int k = 0; k < 40; ++k) {
    const double theta = k * std::numbers::pi / 20;
    points.push_back(singc::test::three_slider_point(1.0, L2, theta, k % 2 ? 1.0 : -1.0));
  }
  return points;
}

/// A box of the 3-slider with L1 = L2 = 1 that no curve cuts: yA small but yB larger, so
/// yA^2 = yB^2 fails.
Box box_cut_by_no_curve(const singc::QuadraticSystem& system) {
  Box box = system.initial_box;
  box[0] = {0.1, 0.2};
  box[1] = {0.5, 0.6};
  box[2] = {-1.0, 1.0};
  return box;
}

/// The circle-line system's box [0.5, 1]^2, around its one root (sqrt(0.5), sqrt(0.5)).
Box box_around_root(const singc::QuadraticSystem& system) {
  Box box = system.initial_box;
  box[0] = {0.5, 1.0};
  box[1] = {0.5, 1.0};
  return box;
}

}  // namespace

TEST_CASE("shrink never removes a point of the 3-slider curves", "[shrink]") {
  for (const double L2 : {1.0, 0.8})
    check_shrink_keeps(bind_slider(1.0, L2), slider_points(L2), 20);
}

TEST_CASE("constraint propagation never removes a point of the 3-slider curves", "[shrink]") {
  std::mt19937 rng(5);
  for (const double L2 : {1.0, 0.8}) {
    const singc::QuadraticSystem system = bind_slider(1.0, L2);
    for (const std::vector<double>& point : slider_points(L2)) {
      for (int k = 0; k < 50; ++k) {
        Box box = random_box_around(system, point, rng);
        REQUIRE(singc::propagate_constraints(system, box));
        CHECK(singc::contains(box, point));
      }
    }
  }
}

TEST_CASE("shrink keeps the points of solution-sized boxes through their last check", "[shrink]") {
  // With sigma 10 every shrunk box is solution-sized, so each gets lp_relaxation_feasible()
  // over its final sides.
  singc::SolverOptions coarse;
  coarse.sigma = 10.0;
  check_shrink_keeps(bind_slider(1.0, 0.8), slider_points(0.8), 20, coarse);
}

TEST_CASE("the LP relaxation of a box is proven infeasible only without solutions", "[shrink]") {
  singc::SolverStats stats;
  const singc::QuadraticSystem system = bind_slider(1.0, 0.8);
  SECTION("feasible around every sampled point, at every box size") {
    std::mt19937 rng(11);
    for (const std::vector<double>& point : slider_points(0.8)) {
      for (int b = 0; b < 20; ++b) {
        // Interval propagation first, as shrink() does, so that the squares' sides are finite.
        Box box = random_box_around(system, point, rng);
        REQUIRE(singc::interval_prune(system, box));
        CHECK(singc::lp_relaxation_feasible(system, box, stats));
      }
    }
  }
  SECTION("infeasible for a box cut by no curve") {
    const singc::QuadraticSystem equal_legs = bind_slider(1.0, 1.0);
    Box box = box_cut_by_no_curve(equal_legs);
    REQUIRE(singc::interval_prune(equal_legs, box));
    CHECK_FALSE(singc::lp_relaxation_feasible(equal_legs, box, stats));
  }
  CHECK(stats.lps_solved > 0);
}

TEST_CASE("shrink never removes a point of the angle arm", "[shrink]") {
  // t in [-1.2, 1.2] adds the chord inequality; points have s = c u and u^2 >= epsilon.
  const singc::Model& model = singc::test::angle_arm();
  const singc::QuadraticSystem system =
      singc::bind(model, model.systems[0], singc::Binding{{-1.2, 1.2}, 1e-4, {}});
  std::vector<std::vector<double>> points;
  for (int k = 0; k < 30; ++k) {
    const double t = -1.1 + 2.2 * (k + 0.5) / 30;
    const double c = std::cos(t), s = std::sin(t), u = std::tan(t);
    points.push_back({c, s, u, c * c, s * s, u * u, c * u});
  }
  check_shrink_keeps(system, points, 20);
}

TEST_CASE("shrink narrows a box around an isolated solution", "[shrink]") {
  const singc::QuadraticSystem system = singc::test::circle_line(0.0);
  const Box box = box_around_root(system);
  singc::SolverStats stats;
  singc::SolverOptions options;
  const double root = std::sqrt(0.5);
  SECTION("down to a fine sigma") {
    options.sigma = 1e-8;
    const std::optional<Box> shrunk = singc::shrink(system, box, options, stats);
    REQUIRE(shrunk.has_value());
    CHECK((*shrunk)[0].contains(root));
    CHECK((*shrunk)[0].width() < 1e-6);
    CHECK((*shrunk)[1].width() < 1e-6);
  }
  SECTION("below a coarse sigma, where its sides stop being shrunk") {
    options.sigma = 0.01;
    const std::optional<Box> shrunk = singc::shrink(system, box, options, stats);
    REQUIRE(shrunk.has_value());
    CHECK((*shrunk)[0].contains(root));
    CHECK((*shrunk)[0].width() < options.sigma);
    CHECK((*shrunk)[1].width() < options.sigma);
  }
}

TEST_CASE("shrink proves a box without solutions empty", "[shrink]") {
  singc::SolverStats stats;
  SECTION("by the LP, for a box cut by no curve") {
    const singc::QuadraticSystem system = bind_slider(1.0, 1.0);
    CHECK_FALSE(singc::shrink(system, box_cut_by_no_curve(system), singc::SolverOptions{}, stats)
                    .has_value());
  }
  SECTION("for a system without solutions") {
    const singc::QuadraticSystem system = singc::test::circle_line(4.0);
    CHECK_FALSE(singc::shrink(system, system.initial_box, {}, stats).has_value());
  }
}

TEST_CASE("an LP shrink pass leaves the sides it is told to keep", "[shrink]") {
  // The search keeps a side already narrower than sigma: it decides neither the split nor the
  // box's size, and its two LPs cost as much as any.
  const singc::QuadraticSystem system = singc::test::circle_line(0.0);
  const Box box = box_around_root(system);
  singc::SolverStats stats;
  std::vector<bool> kept(box.size(), false);
  kept[0] = true;
  Box shrunk = box;
  REQUIRE(singc::lp_shrink_pass(system, shrunk, stats, kept));
  CHECK(shrunk[0].lo == box[0].lo);
  CHECK(shrunk[0].hi == box[0].hi);
  CHECK(shrunk[1].width() < 0.5 * box[1].width());
  CHECK(shrunk[1].contains(std::sqrt(0.5)));
  const std::size_t lps = stats.lps_solved;
  SECTION("and shrinks every side without them") {
    Box all = box;
    REQUIRE(singc::lp_shrink_pass(system, all, stats));
    CHECK(stats.lps_solved > 2 * lps - 1);
    CHECK(all[0].width() < 0.5 * box[0].width());
  }
}
