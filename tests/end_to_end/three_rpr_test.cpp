// The 3-RPR of examples/three_rpr.sym at a fixed orientation, end to end: its workspace
// boundary against the circles derived here. With the platform held at angle 0, leg i's length
// is |P - C_i| with C_i = A_i - b_i (A_i its ground pivot, b_i its platform pivot from P), and
// the legs' rates move P in every direction while no leg is at a limit. So P cannot move in
// some direction exactly where a leg is at 4 or 8 with the others within [4, 8]: on arcs of
// the circles about C_i of radius 4 and 8.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>

#include "run_solver.hpp"

namespace {

using singc::testing::ResultBox;
using Point = Eigen::Vector2d;

const Point kGround[3] = {{0, 0}, {10, 0}, {5, 10}};
const Point kPlatform[3] = {{-1, -0.5}, {1, -0.5}, {0, 1}};
constexpr double kShortest = 4, kLongest = 8;

/// The configuration at P, as the solver reports it: each leg's angle and length, and P.
std::vector<std::pair<std::string, double>> quantities(const Point& p) {
  std::vector<std::pair<std::string, double>> q;
  for (int i = 0; i < 3; ++i) {
    const Point leg = p + kPlatform[i] - kGround[i];
    q.emplace_back("leg" + std::to_string(i + 1), std::atan2(leg.y(), leg.x()));
    q.emplace_back("P" + std::to_string(i + 1), leg.norm());
  }
  q.emplace_back("P.x", p.x());
  q.emplace_back("P.y", p.y());
  return q;
}

bool contains(const ResultBox& b, const Point& p, double margin) {
  for (const auto& [name, value] : quantities(p)) {
    const auto side = b.sides.at(name);
    const bool in = name.rfind("leg", 0) == 0 ? singc::testing::angle_in(value, side, margin)
                                              : singc::testing::value_in(value, side, margin);
    if (!in) return false;
  }
  return true;
}

/// Points of the arcs: each leg at each limit, the other legs within theirs.
std::vector<Point> boundary_points(int per_circle) {
  std::vector<Point> points;
  for (int i = 0; i < 3; ++i)
    for (const double length : {kShortest, kLongest})
      for (int k = 0; k < per_circle; ++k) {
        const double a = 2 * M_PI * k / per_circle;
        const Point p = kGround[i] - kPlatform[i] + length * Point(std::cos(a), std::sin(a));
        bool inside = true;
        for (int j = 0; j < 3; ++j) {
          const double l = (p + kPlatform[j] - kGround[j]).norm();
          inside = inside && (j == i || (kShortest < l && l < kLongest));
        }
        if (inside) points.push_back(p);
      }
  return points;
}

}  // namespace

TEST_CASE("the 3-RPR's workspace at a fixed orientation is bounded by its legs' limit circles",
          "[end_to_end][workspace]") {
  static const auto run = singc::testing::run_solver(
      SINGC_THREE_RPR_SLICE_SOLVER, "workspace --sigma 0.05", "three_rpr_workspace");
  REQUIRE(run.exit_code == 0);
  REQUIRE(!run.boxes.empty());

  SECTION("every point of every arc lies in a box") {
    const std::vector<Point> points = boundary_points(720);
    REQUIRE(points.size() > 200);
    int missed = 0;
    for (const Point& p : points) {
      bool found = false;
      for (const ResultBox& b : run.boxes) found = found || contains(b, p, 1e-9);
      if (!found) ++missed;
    }
    INFO(missed << " of " << points.size() << " points in no box");
    CHECK(missed == 0);
  }

  SECTION("every box is near an arc") {
    // The arcs sampled every 0.5deg are at most 0.035 apart; a box is at most sigma wide.
    const std::vector<Point> points = boundary_points(720);
    double farthest = 0;
    for (const ResultBox& b : run.boxes) {
      const Point middle(singc::testing::middle(b, "P.x"), singc::testing::middle(b, "P.y"));
      double nearest = INFINITY;
      for (const Point& p : points) nearest = std::min(nearest, (p - middle).norm());
      farthest = std::max(farthest, nearest);
    }
    INFO("the farthest box middle is " << farthest << " from an arc");
    CHECK(farthest < 0.05 + 0.035);
  }
}
