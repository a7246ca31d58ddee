// The configurations of one pose, checked against the law of cosines on a planar 2R arm built
// by hand: the pose's variables leave the rows, every configuration is found and certified as
// an isolated point, a pose out of reach has none, and the stretched arm's double root is
// reported as not proven rather than counted.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <singc/cuspidal.hpp>

#include "sets/pose_solutions.hpp"

namespace {

using singc::QuadraticSystem;
using singc::QuantityKind;
using singc::Role;
using singc::VariableKind;
using singc::detail::QuantityChart;
constexpr double pi = std::numbers::pi;

/// A planar arm of links 2 and 1 at angles u and f (in the world): its end point
/// E = 2 (cos u, sin u) + (cos f, sin f), the output.
QuadraticSystem arm_cspace() {
  QuadraticSystem s;
  s.set = "cspace";
  s.quantities = {{"u", QuantityKind::angle, {-pi, pi}, false, Role::input},
                  {"f", QuantityKind::angle, {-pi, pi}, false, Role::input},
                  {"E.x", QuantityKind::coordinate, {-3, 3}, false, Role::output},
                  {"E.y", QuantityKind::coordinate, {-3, 3}, false, Role::output}};
  s.variables = {{"cos(u)", VariableKind::cosine, 0},  {"sin(u)", VariableKind::sine, 0},
                 {"cos(f)", VariableKind::cosine, 1},  {"sin(f)", VariableKind::sine, 1},
                 {"E.x", VariableKind::coordinate, 2}, {"E.y", VariableKind::coordinate, 3},
                 {"cos(u)^2", VariableKind::square},   {"sin(u)^2", VariableKind::square},
                 {"cos(f)^2", VariableKind::square},   {"sin(f)^2", VariableKind::square}};
  s.equations = {{{{6, 1.0}, {7, 1.0}}, 1.0},
                 {{{8, 1.0}, {9, 1.0}}, 1.0},
                 {{{4, 1.0}, {0, -2.0}, {2, -1.0}}, 0.0},
                 {{{5, 1.0}, {1, -2.0}, {3, -1.0}}, 0.0}};
  s.squares = {{6, 0}, {7, 1}, {8, 2}, {9, 3}};
  s.initial_box = {{-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-3, 3},
                   {-3, 3}, {0, 1},  {0, 1},  {0, 1},  {0, 1}};
  return s;
}

std::map<int, double> pose_of(double u, double f) {
  return {{2, 2 * std::cos(u) + std::cos(f)}, {3, 2 * std::sin(u) + std::sin(f)}};
}

}  // namespace

TEST_CASE("a pose's configurations are every solution, each certified once", "[runtime][ik]") {
  const QuadraticSystem s = arm_cspace();
  const auto chart = QuantityChart::of(s);
  REQUIRE(chart);
  CHECK(singc::pose_quantities(s) == std::vector<int>{2, 3});
  singc::SolverOptions options;
  options.sigma = 0.1;

  SECTION("the pose's variables leave every row, their values on the right-hand side") {
    const std::map<int, double> pose = pose_of(0.4, 1.3);
    const QuadraticSystem held = singc::detail::held_pose(s, pose);
    for (const singc::LinearRow& row : held.equations)
      for (const singc::LinearTerm& t : row.terms) CHECK((t.column != 4 && t.column != 5));
    CHECK(held.equations[2].rhs == -pose.at(2));
    CHECK(held.equations[3].rhs == -pose.at(3));
    CHECK(held.initial_box[4].contains(pose.at(2)));
    CHECK(held.initial_box[4].width() < 1e-15);
    CHECK(held.quantities[2].fixed);
  }
  SECTION("both elbows of a pose, by the law of cosines") {
    const double u = 0.4, f = 1.3;
    const singc::detail::PoseSolutions found =
        singc::detail::solve_pose(*chart, s, pose_of(u, f), options);
    REQUIRE(found.proven);
    REQUIRE(found.solutions.size() == 2);
    // |E|^2 = 5 + 4 cos(f - u): the elbow f - u is +-0.9, and u follows from E's direction.
    const double ex = pose_of(u, f).at(2), ey = pose_of(u, f).at(3);
    for (const double elbow : {0.9, -0.9}) {
      const double shoulder = std::atan2(ey, ex) - std::atan2(std::sin(elbow), 2 + std::cos(elbow));
      const double truth[2] = {std::remainder(shoulder, 2 * pi),
                               std::remainder(shoulder + elbow, 2 * pi)};
      int holding = 0;
      for (const singc::detail::PoseSolution& p : found.solutions) {
        CHECK(p.certified);
        const bool here =
            p.box[0].contains(std::cos(truth[0])) && p.box[1].contains(std::sin(truth[0])) &&
            p.box[2].contains(std::cos(truth[1])) && p.box[3].contains(std::sin(truth[1]));
        if (!here) continue;
        ++holding;
        CHECK(std::abs(std::remainder(p.axes[0] - truth[0], 2 * pi)) < 1e-9);
        CHECK(std::abs(std::remainder(p.axes[1] - truth[1], 2 * pi)) < 1e-9);
      }
      CHECK(holding == 1);  // each solution in one certified box, and only one
    }
  }
  SECTION("a pose out of reach has none, proven") {
    const singc::detail::PoseSolutions found =
        singc::detail::solve_pose(*chart, s, {{2, 2.9}, {3, 0.9}}, options);
    CHECK(found.proven);
    CHECK(found.solutions.empty());
  }
  SECTION("the stretched arm's double root is not proven, and says so") {
    const singc::detail::PoseSolutions found =
        singc::detail::solve_pose(*chart, s, {{2, 3.0}, {3, 0.0}}, options);
    CHECK_FALSE(found.proven);
    CHECK_THAT(found.reason, Catch::Contains("not proven one configuration"));
  }
}
