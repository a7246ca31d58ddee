// The Stewart-Gough platform as six U-P-S legs (examples/stewart_gough_links.sym) against its
// matrix form: in the constant-orientation slice of docs/results.md (phi = 2, theta = 30,
// psi = 87 deg), on lines of positions, the forward set of the links form must hold every
// configuration where the legs' Plücker lines are dependent (det J = 0, computed here from the
// platform's points), and what it has beyond them must be RPM: a leg along its U joint's first
// axis, vertical, which spins with the platform and its length locked. The legs are reduced to
// distances by default; on a line through a vertical leg, where the full form (--legs full)
// finishes too, every set of the reduced form must be the full form's.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "run_solver.hpp"
#include "zeros.hpp"

namespace {

using singc::testing::ResultBox;
using singc::testing::value_in;
using singc::testing::zeros;

const Eigen::Vector3d kBase[6] = {{10, 1, 0},  {-4, 9, 0},       {-6, 8, 0.5},
                                  {-5, -9, 0}, {-3, -9.5, -0.5}, {9, -3, 0}};
const Eigen::Vector3d kPlatform[6] = {{5, 3, 0},      {3, 5, 0.5}, {-6, 1, 0},
                                      {-5, -2, -0.5}, {2, -6, 0},  {4, -4, 0}};

Eigen::Matrix3d orientation() {
  const double deg = M_PI / 180;
  return (Eigen::AngleAxisd(2 * deg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(30 * deg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(87 * deg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// det of the legs' unit Plücker lines at the platform position p.
double det_lines(const Eigen::Vector3d& p) {
  const Eigen::Matrix3d R = orientation();
  Eigen::Matrix<double, 6, 6> J;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d l = (p + R * kPlatform[i] - kBase[i]).normalized();
    J.row(i) << l.transpose(), kBase[i].cross(l).transpose();
  }
  return J.determinant();
}

bool in_some_box(const std::vector<ResultBox>& boxes, const std::string& side, double v,
                 double margin) {
  for (const ResultBox& b : boxes)
    if (value_in(v, b.sides.at(side), margin)) return true;
  return false;
}

bool near_one_of(const ResultBox& b, const std::string& side, const std::vector<double>& points,
                 double margin) {
  for (const double v : points)
    if (value_in(v, b.sides.at(side), margin)) return true;
  return false;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

TEST_CASE("on vertical lines of positions, the links form's forward set is det J = 0",
          "[end_to_end][stewart_gough_links]") {
  const double lines[][2] = {{10, 5}, {-20, 30}, {30, -25}};
  int zeros_found = 0;
  for (const auto& line : lines) {
    const double x = line[0], y = line[1];
    INFO("x = " << x << ", y = " << y);
    const std::vector<double> roots = zeros([&](double z) { return det_lines({x, y, z}); }, 5, 100);
    zeros_found += int(roots.size());
    const auto run = singc::testing::run_solver(
        SINGC_STEWART_GOUGH_LINKS_Z_SOLVER,
        "forward --sigma 0.1 --param x=" + number(x) + " --param y=" + number(y),
        "stewart_links_z");
    REQUIRE(run.exit_code == 0);
    for (const double z : roots) CHECK(in_some_box(run.boxes, "z", z, 1e-6));
    // No leg is vertical on these lines: nothing beyond det J = 0.
    for (const ResultBox& b : run.boxes) CHECK(near_one_of(b, "z", roots, 0.1));
  }
  CHECK(zeros_found >= 3);
}

TEST_CASE("on a line through a vertical leg, the links form adds that leg's RPM",
          "[end_to_end][stewart_gough_links]") {
  // Leg 1 is vertical where the platform's point 1 is above a_1: that x and y, any z.
  const Eigen::Vector3d above = kBase[0] - orientation() * kPlatform[0];
  const double x = above.x(), y_rpm = above.y(), z = 50;
  const std::string slice = " --param x=" + number(x) + " --param z=" + number(z);
  const std::vector<double> roots = zeros(
      [&](double y) {
        return det_lines({x, y, z});
      },
      -100, 100);
  REQUIRE(!roots.empty());

  SECTION("RPM is the configuration with leg 1 vertical") {
    const auto rpm = singc::testing::run_solver(SINGC_STEWART_GOUGH_LINKS_Y_SOLVER,
                                                "RPM --sigma 0.2" + slice, "stewart_links_rpm");
    REQUIRE(rpm.exit_code == 0);
    REQUIRE(!rpm.boxes.empty());
    CHECK(in_some_box(rpm.boxes, "y", y_rpm, 1e-6));
    for (const ResultBox& b : rpm.boxes) CHECK(value_in(y_rpm, b.sides.at("y"), 1e-6));
  }

  SECTION("the forward set is det J = 0 and that RPM configuration") {
    const auto forward = singc::testing::run_solver(
        SINGC_STEWART_GOUGH_LINKS_Y_SOLVER, "forward --sigma 0.2" + slice, "stewart_links_y");
    REQUIRE(forward.exit_code == 0);
    for (const double y : roots) CHECK(in_some_box(forward.boxes, "y", y, 1e-6));
    CHECK(in_some_box(forward.boxes, "y", y_rpm, 1e-6));
    std::vector<double> expected = roots;
    expected.push_back(y_rpm);
    for (const ResultBox& b : forward.boxes) CHECK(near_one_of(b, "y", expected, 0.2));
  }
}

TEST_CASE("on a line through a vertical leg, the reduced legs give the full form's sets",
          "[end_to_end][stewart_gough_links]") {
  const Eigen::Vector3d above = kBase[0] - orientation() * kPlatform[0];
  const std::string slice = " --sigma 0.2 --param x=" + number(above.x()) + " --param z=50";
  // Each box of one form within sigma of a box of the other, on the slice's one coordinate.
  auto within = [](const std::vector<ResultBox>& boxes, const std::vector<ResultBox>& others) {
    for (const ResultBox& b : boxes) {
      const auto [lo, hi] = b.sides.at("y");
      if (!in_some_box(others, "y", 0.5 * (lo + hi), 0.2 + 0.5 * (hi - lo))) return false;
    }
    return true;
  };
  for (const char* set : {"forward", "inverse", "RI", "RO", "II", "IO", "RPM", "IIM"}) {
    INFO("set " << set);
    const std::string name = set;
    const auto reduced = singc::testing::run_solver(SINGC_STEWART_GOUGH_LINKS_Y_SOLVER,
                                                    name + slice, "legs_reduced_" + name);
    const auto full = singc::testing::run_solver(SINGC_STEWART_GOUGH_LINKS_Y_FULL_SOLVER,
                                                 name + slice, "legs_full_" + name);
    REQUIRE(reduced.exit_code == 0);
    REQUIRE(full.exit_code == 0);
    CHECK(reduced.boxes.empty() == full.boxes.empty());
    CHECK(within(reduced.boxes, full.boxes));
    CHECK(within(full.boxes, reduced.boxes));
  }
}

TEST_CASE("each leg's gimbal lock is a system of its own, in the sets it belongs to",
          "[end_to_end][stewart_gough_links]") {
  const Eigen::Vector3d above = kBase[0] - orientation() * kPlatform[0];
  const std::string slice = " --sigma 0.2 --param x=" + number(above.x()) + " --param z=50";
  SECTION("lock1 is the configuration with leg 1 vertical") {
    const auto lock = singc::testing::run_solver(SINGC_STEWART_GOUGH_LINKS_Y_SOLVER,
                                                 "lock1" + slice, "legs_lock1");
    REQUIRE(lock.exit_code == 0);
    REQUIRE(!lock.boxes.empty());
    for (const ResultBox& b : lock.boxes) CHECK(value_in(above.y(), b.sides.at("y"), 1e-6));
  }
  SECTION("a checkpoint, which holds one search, is refused for a union") {
    const std::string file = singc::testing::output_file("legs_union.checkpoint");
    const auto run = singc::testing::run_solver(SINGC_STEWART_GOUGH_LINKS_Y_SOLVER,
                                                "forward" + slice + " --checkpoint " + file,
                                                "legs_union_checkpoint");
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.stderr_text, Catch::Contains("is a union of systems"));
  }
}
