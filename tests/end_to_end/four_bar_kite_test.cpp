// The kite 4-bar of examples/four_bar_kite.sym (AB = AD = l = 2, BC = CD = s = 1), end to end.
// By hand, with crank angle a, coupler angle b and rocker angle g (A at the origin, D = (l, 0)):
// - The C-space has two branches: the kite motion, l sin(a/2) = s sin(g - a/2), and the folded
//   one, a = 0 (B on D) with b = g (coupler and rocker on top of each other), g free.
// - L over (JC' | JA' | JB', JD') has rows (1 | 1 | 1, -1), (l sin a + s sin b | 0 | l sin a, 0)
//   and (-l cos a - s cos b | 0 | -l cos a, l). RPM: L_P (JB', JD') = 0 gives JB' = JD' and
//   (1 - cos a, sin a) JB' = 0, so a = 0: RPM is the whole folded branch.
// - IIM: the columns JA' and JD' span the rows' (angular, y) plane, so L loses rank exactly when
//   its x row vanishes: sin a = sin b = 0. On the C-space (a = pi cannot close: |BD| = 2l > 2s)
//   that is a = 0, b = g in {0, pi}: the two points where the branches cross.
#include <catch2/catch.hpp>

#include <cmath>

#include "run_solver.hpp"

namespace {

using singc::testing::angle_in;
using singc::testing::middle;

struct Angles {
  double crank, coupler, rocker;
};

bool inside(const singc::testing::ResultBox& box, const Angles& q, double margin) {
  return angle_in(q.crank, box.sides.at("crank"), margin) &&
         angle_in(q.coupler, box.sides.at("coupler"), margin) &&
         angle_in(q.rocker, box.sides.at("rocker"), margin);
}

/// The distance between two angles on the circle.
double apart(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * M_PI));
}

}  // namespace

TEST_CASE("the kite's redundant passive motion is its folded branch", "[end-to-end][singular]") {
  const double sigma = 0.05;
  const auto run = singc::testing::run_solver(SINGC_FOUR_BAR_KITE_SOLVER,
                                              "RPM --sigma " + std::to_string(sigma), "kite_rpm");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  REQUIRE(!run.boxes.empty());
  SECTION("every box is folded: B on D, coupler along the rocker") {
    for (const auto& box : run.boxes) {
      CHECK(apart(middle(box, "crank"), 0.0) < sigma);
      CHECK(apart(middle(box, "coupler"), middle(box, "rocker")) < 2 * sigma);
    }
  }
  SECTION("every folded configuration is in a box") {
    for (int k = 0; k < 36; ++k) {
      const double g = -M_PI + (k + 0.5) * 2 * M_PI / 36;
      bool covered = false;
      for (const auto& box : run.boxes) covered = covered || inside(box, {0.0, g, g}, 1e-9);
      INFO("rocker angle " << g);
      CHECK(covered);
    }
  }
}

TEST_CASE("the kite's increased instantaneous mobility is where its branches cross",
          "[end-to-end][singular]") {
  const double sigma = 0.01;
  const auto run = singc::testing::run_solver(SINGC_FOUR_BAR_KITE_SOLVER,
                                              "IIM --sigma " + std::to_string(sigma), "kite_iim");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  const Angles crossings[] = {{0, 0, 0}, {0, M_PI, M_PI}};
  for (const auto& box : run.boxes) {
    bool near = false;
    for (const auto& q : crossings) near = near || inside(box, q, 2 * sigma);
    CHECK(near);
  }
  for (const auto& q : crossings) {
    bool covered = false;
    for (const auto& box : run.boxes) covered = covered || inside(box, q, 1e-9);
    CHECK(covered);
  }
}

TEST_CASE("the kite's `all` labels the crossings with RPM and IIM", "[end-to-end][singular]") {
  const auto run =
      singc::testing::run_solver(SINGC_FOUR_BAR_KITE_SOLVER, "all --sigma 0.2", "kite_all");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  for (const Angles& q : {Angles{0, 0, 0}, Angles{0, M_PI, M_PI}}) {
    bool labelled = false;
    for (const auto& box : run.boxes)
      if (inside(box, q, 1e-9))
        labelled = labelled || (box.types.find("RPM") != std::string::npos &&
                                box.types.find("IIM") != std::string::npos);
    CHECK(labelled);
  }
}
