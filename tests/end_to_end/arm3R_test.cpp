// The 3R arm of examples/arm3R.sym, end to end: its workspace boundary against the curves
// derived here by hand. E moves in the plane; with the joints (t1, t2, t3), each in [-L, L],
// L = 60deg, the arm's E cannot move in some direction where
// - no joint is at a limit and the 2 x 3 Jacobian is rank deficient: the arm stretched
//   (t2 = t3 = 0; folded needs 180deg), E on the circle of radius 7;
// - one joint is at a limit and the other two are dependent: J1 at a limit with links 2 and 3
//   aligned (t3 = 0); J2 at a limit with O, B and E on a line; J3 at a limit with O, A and E on
//   a line;
// - two joints are at limits: the third sweeps a curve, along which E can move one way only.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <functional>

#include "run_solver.hpp"

namespace {

using singc::testing::angle_in;
using singc::testing::ResultBox;
using Joints = Eigen::Vector3d;

constexpr double kLimit = M_PI / 3;

/// A curve of joint configurations, over t in [-L, L].
using Curve = std::function<Joints(double)>;

std::vector<Curve> boundary_curves() {
  std::vector<Curve> curves;
  curves.push_back([](double t) { return Joints(t, 0, 0); });  // stretched
  for (const double at : {-kLimit, kLimit}) {
    // J1 at a limit: links 2 and 3 aligned.
    curves.push_back([at](double t) { return Joints(at, t, 0); });
    // J2 at a limit: link 3 along B = 4 e(t1) + 2 e(t1 + t2), whose angle beyond link 2's is
    // atan2(2 sin t2, 4 + 2 cos t2) - t2 below it.
    const double t3 = std::atan2(2 * std::sin(at), 4 + 2 * std::cos(at)) - at;
    curves.push_back([at, t3](double t) { return Joints(t, at, t3); });
    // J3 at a limit: E - A = 2 e(t1 + t2) + e(t1 + t2 + t3) along A = 4 e(t1).
    const double t2 = -std::atan2(std::sin(at), 2 + std::cos(at));
    curves.push_back([at, t2](double t) { return Joints(t, t2, at); });
    // Two joints at limits, the third free.
    for (const double other : {-kLimit, kLimit}) {
      curves.push_back([at, other](double t) { return Joints(at, other, t); });
      curves.push_back([at, other](double t) { return Joints(at, t, other); });
      curves.push_back([at, other](double t) { return Joints(t, at, other); });
    }
  }
  return curves;
}

/// The joints' configuration as the solver reports it: the links' angles, and E.
std::vector<std::pair<std::string, double>> quantities(const Joints& q) {
  const double a1 = q[0], a2 = q[0] + q[1], a3 = q[0] + q[1] + q[2];
  return {{"link1", a1},
          {"link2", a2},
          {"link3", a3},
          {"E.x", 4 * std::cos(a1) + 2 * std::cos(a2) + std::cos(a3)},
          {"E.y", 4 * std::sin(a1) + 2 * std::sin(a2) + std::sin(a3)}};
}

bool contains(const ResultBox& b, const Joints& q, double margin) {
  for (const auto& [name, value] : quantities(q)) {
    const auto side = b.sides.at(name);
    const bool in = name[0] == 'E' ? singc::testing::value_in(value, side, margin)
                                   : angle_in(value, side, margin);
    if (!in) return false;
  }
  return true;
}

/// The joints at a box's middle: differences of its links' angles.
Joints middle_joints(const ResultBox& b) {
  const double a1 = singc::testing::middle(b, "link1"), a2 = singc::testing::middle(b, "link2"),
               a3 = singc::testing::middle(b, "link3");
  return {a1, std::remainder(a2 - a1, 2 * M_PI), std::remainder(a3 - a2, 2 * M_PI)};
}

}  // namespace

TEST_CASE("the 3R arm's workspace boundary is the stretched arc and the curves of its limits",
          "[end_to_end][workspace]") {
  // Once for every section: Catch2 runs the test case again for each.
  static const auto run =
      singc::testing::run_solver(SINGC_ARM3R_SOLVER, "workspace --sigma 0.05", "arm3R_workspace");
  REQUIRE(run.exit_code == 0);
  REQUIRE(!run.boxes.empty());
  const std::vector<Curve> curves = boundary_curves();

  SECTION("every point of every curve lies in a box") {
    int missed = 0, tried = 0;
    for (const Curve& curve : curves)
      for (int k = 0; k <= 100; ++k, ++tried) {
        const Joints q = curve(-kLimit + 2 * kLimit * k / 100);
        bool found = false;
        for (const ResultBox& b : run.boxes) found = found || contains(b, q, 1e-9);
        if (!found) ++missed;
      }
    INFO(missed << " of " << tried << " points in no box");
    CHECK(missed == 0);
  }

  SECTION("every box is near a curve") {
    // A box is at most sigma wide on each side; its middle is within sigma / 2 of the set in
    // each link angle, so within 2 sigma in each joint (a difference of two), and the curves
    // are sampled every 1.2deg.
    std::vector<Joints> samples;
    for (const Curve& curve : curves)
      for (int k = 0; k <= 100; ++k) samples.push_back(curve(-kLimit + 2 * kLimit * k / 100));
    double farthest = 0;
    for (const ResultBox& b : run.boxes) {
      const Joints q = middle_joints(b);
      double nearest = INFINITY;
      for (const Joints& s : samples)
        nearest = std::min(nearest, (s - q).lpNorm<Eigen::Infinity>());
      farthest = std::max(farthest, nearest);
    }
    INFO("the farthest box middle is " << farthest << " rad from a curve");
    CHECK(farthest < 2 * 0.05 + 0.011);
  }

  SECTION("no box leaves the limits") {
    for (const ResultBox& b : run.boxes)
      for (int j = 0; j < 3; ++j) CHECK(std::abs(middle_joints(b)[j]) < kLimit + 0.05);
  }
}
