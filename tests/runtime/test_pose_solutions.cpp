// The configurations of one pose, checked against the law of cosines on a planar 2R arm built
// by hand: the pose's variables leave the rows, every configuration is found and certified as
// an isolated point, a pose out of reach has none, and the stretched arm's double root is
// reported as not proven rather than counted; and a link's frame as the pose, its rotation held
// by three rows and a trace that leave the pose's turn and not the half turn from it.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <vector>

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
        singc::detail::solve_pose(*chart, s, pose_of(u, f), {}, options);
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
        singc::detail::solve_pose(*chart, s, {{2, 2.9}, {3, 0.9}}, {}, options);
    CHECK(found.proven);
    CHECK(found.solutions.empty());
  }
  SECTION("the stretched arm's double root is not proven, and says so") {
    const singc::detail::PoseSolutions found =
        singc::detail::solve_pose(*chart, s, {{2, 3.0}, {3, 0.0}}, {}, options);
    CHECK_FALSE(found.proven);
    CHECK_THAT(found.reason, Catch::Contains("not proven one configuration"));
  }
}

namespace {

/// A link turning about z by the angle t, its frame the pose: r11 = cos t, r12 = -sin t,
/// r21 = sin t, r22 = cos t, r33 = 1, the other entries and its origin 0.
QuadraticSystem turning_frame() {
  QuadraticSystem s;
  s.set = "cspace";
  s.quantities = {{"t", QuantityKind::angle, {-pi, pi}, false, Role::input}};
  s.variables = {{"cos(t)", VariableKind::cosine, 0}, {"sin(t)", VariableKind::sine, 0}};
  s.initial_box = {{-1, 1}, {-1, 1}};
  const char* names[] = {"L.r11", "L.r12", "L.r13", "L.r21", "L.r22", "L.r23",
                         "L.r31", "L.r32", "L.r33", "L.x",   "L.y",   "L.z"};
  // Each entry's row: entry - cos coefficient * cos t - sin coefficient * sin t = constant.
  const double rows[12][3] = {{1, 0, 0}, {0, -1, 0}, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0},
                              {0, 0, 0}, {0, 0, 0},  {0, 0, 1}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int k = 0; k < 12; ++k) {
    s.quantities.push_back({names[k], QuantityKind::coordinate, {-2, 2}, false, Role::passive});
    s.variables.push_back({names[k], VariableKind::coordinate, k + 1});
    s.initial_box.push_back({-2, 2});
    singc::LinearRow row{{{k + 2, 1.0}}, rows[k][2]};
    if (rows[k][0] != 0) row.terms.push_back({0, -rows[k][0]});
    if (rows[k][1] != 0) row.terms.push_back({1, -rows[k][1]});
    s.equations.push_back(row);
  }
  s.variables.push_back({"cos(t)^2", VariableKind::square});
  s.variables.push_back({"sin(t)^2", VariableKind::square});
  s.initial_box.push_back({0, 1});
  s.initial_box.push_back({0, 1});
  s.equations.push_back({{{14, 1.0}, {15, 1.0}}, 1.0});
  s.squares = {{14, 0}, {15, 1}};
  return s;
}

/// The pose of the frame turned by t: a value per entry and origin quantity (1 to 12).
std::map<int, double> frame_pose(double t) {
  const double c = std::cos(t), n = std::sin(t);
  const double values[12] = {c, -n, 0, n, c, 0, 0, 0, 1, 0, 0, 0};
  std::map<int, double> pose;
  for (int k = 0; k < 12; ++k) pose[k + 1] = values[k];
  return pose;
}

/// The angles of the search's boxes, rounded to 2 decimals.
std::set<double> angles_found(const QuadraticSystem& held) {
  singc::SolverOptions options;
  options.sigma = 1e-3;
  std::set<double> found;
  singc::solve(held, options, [&](const singc::Box& box) {
    found.insert(std::round(100 * std::atan2(box[1].mid(), box[0].mid())) / 100);
  });
  return found;
}

}  // namespace

TEST_CASE("a frame's rotation is held by three rows, and the trace leaves out the half turn",
          "[runtime][ik]") {
  const QuadraticSystem s = turning_frame();
  const std::array<int, 9> rotation = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::map<int, double> pose = frame_pose(0.7);
  const QuadraticSystem held = singc::detail::held_pose(s, pose, rotation);

  SECTION("the origin is pinned, the rotation's entries are not: three rows and a trace") {
    CHECK(held.quantities[10].fixed);
    CHECK_FALSE(held.quantities[1].fixed);
    CHECK(held.equations.size() == s.equations.size() + 3);
    CHECK(held.inequalities.size() == 1);
    CHECK(singc::detail::held_variables(s, pose, rotation) == std::vector<int>{11, 12, 13});
  }
  SECTION("R*^T R symmetric alone holds the pose's turn and the half turn from it") {
    QuadraticSystem rows_only = held;
    rows_only.inequalities.clear();
    CHECK(angles_found(rows_only) == std::set<double>{std::round(100 * (0.7 - pi)) / 100, 0.7});
  }
  SECTION("with trace(R*^T R) >= 1, the pose's turn alone") {
    CHECK(angles_found(held) == std::set<double>{0.7});
  }
}
