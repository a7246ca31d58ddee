// Robots read from URDF files, compiled into solvers and run: the UR5e's URDF gives the boxes of
// ur5e.sym in the same slice; the 3R elbow arm's inverse set is where its Jacobian, derived by
// hand, is singular; the four-bar knee closed on a URDF tree has the singular points that its
// geometry, solved here, has.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "run_solver.hpp"
#include "zeros.hpp"

namespace {

using singc::testing::angle_in;
using singc::testing::middle;
using singc::testing::ResultBox;

/// The CSV's rows, sorted: two runs gave the same boxes when these are equal.
std::vector<std::string> rows(const std::string& tag) {
  std::vector<std::string> out = singc::testing::split(
      singc::testing::read_file(std::string(SINGC_TEST_OUTPUT_DIR) + "/" + tag + ".csv"), '\n');
  std::sort(out.begin(), out.end());
  return out;
}

/// det J of elbow_3r.urdf up to sign and scale, by hand: the tip at distance
/// r = 0.5 cos(shoulder) + 0.4 cos(shoulder + elbow) from the waist axis, the forearm turning
/// about the elbow with lever 0.4 sin(elbow) against the upper arm.
double elbow_det(double shoulder, double elbow) {
  return std::sin(elbow) * (0.5 * std::cos(shoulder) + 0.4 * std::cos(shoulder + elbow));
}

bool near_elbow_zero(const ResultBox& b, double margin) {
  return singc::testing::takes_both_signs(elbow_det, b.sides.at("shoulder"), b.sides.at("elbow"),
                                          margin);
}

/// The four-bar knee of knee.urdf and knee.sym in its plane (x, z): the motor at M turns the
/// crank M-C, the rod C-P hangs from it, and P is pinned to the shank, which turns about K.
struct Knee {
  static Eigen::Vector2d turned(double a, const Eigen::Vector2d& v) {
    // A turn about +y takes x towards -z: (x, z) -> (x cos a + z sin a, -x sin a + z cos a).
    return {v.x() * std::cos(a) + v.y() * std::sin(a), -v.x() * std::sin(a) + v.y() * std::cos(a)};
  }
  const Eigen::Vector2d M{0.1, -0.1}, K{0, -0.4};
  Eigen::Vector2d crank(double motor) const { return turned(motor, {0.1, 0}); }
  Eigen::Vector2d rod(double motor, double rod_top) const {
    return turned(motor + rod_top, {-0.1, -0.4});
  }
  Eigen::Vector2d shank(double knee) const { return turned(knee, {0.1, -0.1}); }
  Eigen::Vector2d gap(double knee, double motor, double rod_top) const {
    return M + crank(motor) + rod(motor, rod_top) - (K + shank(knee));
  }
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Newton from a box's middle on the loop and one more equation (three in three unknowns).
template <class F>
Eigen::Vector3d solve_knee(Eigen::Vector3d q, F extra) {
  const Knee knee;
  const auto f = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector2d g = knee.gap(x[0], x[1], x[2]);
    return Eigen::Vector3d(g.x(), g.y(), extra(x));
  };
  for (int step = 0; step < 40; ++step) {
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d h = Eigen::Vector3d::Zero();
      h[k] = 1e-7;
      J.col(k) = (f(q + h) - f(q - h)) / 2e-7;
    }
    q -= J.fullPivLu().solve(f(q));
  }
  REQUIRE(f(q).norm() < 1e-10);
  return q;
}

}  // namespace

TEST_CASE("the UR5e read from its URDF gives the boxes of ur5e.sym", "[end_to_end][urdf]") {
  const auto from_urdf =
      singc::testing::run_solver(SINGC_UR5E_URDF_SLICE_SOLVER, "inverse --sigma 0.05", "ur5e_urdf");
  const auto from_sym =
      singc::testing::run_solver(SINGC_UR5E_SLICE_SOLVER, "inverse --sigma 0.05", "ur5e_sym");
  REQUIRE(from_urdf.exit_code == 0);
  REQUIRE(from_sym.exit_code == 0);
  CHECK(from_urdf.boxes.size() > 100);
  CHECK(rows("ur5e_urdf") == rows("ur5e_sym"));
}

TEST_CASE("the 3R elbow arm's inverse set is where its hand-derived det J vanishes",
          "[end_to_end][urdf]") {
  const auto inverse =
      singc::testing::run_solver(SINGC_ELBOW_3R_SLICE_SOLVER, "inverse --sigma 0.02", "elbow_3r");
  REQUIRE(inverse.exit_code == 0);
  REQUIRE(!inverse.boxes.empty());

  SECTION("every zero on a line of the slice lies in an inverse box") {
    int checked = 0;
    const double start = -M_PI + 0.0123;
    for (int k = 0; k < 24; ++k) {
      const double t = -M_PI + (k + 0.5) * 2 * M_PI / 24;
      for (const double e : singc::testing::zeros([&](double e) { return elbow_det(t, e); }, start,
                                                  start + 2 * M_PI, 4000)) {
        const bool covered =
            std::any_of(inverse.boxes.begin(), inverse.boxes.end(), [&](const ResultBox& b) {
              return angle_in(t, b.sides.at("shoulder"), 1e-6) &&
                     angle_in(e, b.sides.at("elbow"), 1e-6);
            });
        CHECK(covered);
        ++checked;
      }
    }
    CHECK(checked >= 24 * 3);  // sin(elbow) = 0 twice, r = 0 at least once on each line
  }

  SECTION("every inverse box is within 0.02 of a zero") {
    for (const ResultBox& b : inverse.boxes) CHECK(near_elbow_zero(b, 0.02));
  }
}

TEST_CASE("the four-bar knee closed on a URDF tree has its geometry's singular points",
          "[end_to_end][urdf]") {
  const auto all = singc::testing::run_solver(SINGC_KNEE_SOLVER, "all --sigma 0.001", "knee_all");
  REQUIRE(all.exit_code == 0);
  const Knee knee;
  int forward = 0, inverse = 0;
  for (const ResultBox& b : all.boxes) {
    INFO(b.types);
    const Eigen::Vector3d middle_of_box(middle(b, "knee"), middle(b, "motor"),
                                        middle(b, "rod_top"));
    if (b.types.find("forward") != std::string::npos) {
      // With the motor locked the knee moves: the rod and the shank's lever are aligned.
      ++forward;
      const Eigen::Vector3d q = solve_knee(middle_of_box, [&](const Eigen::Vector3d& x) {
        return cross(knee.rod(x[1], x[2]), knee.shank(x[0]));
      });
      CHECK((q - middle_of_box).norm() < 0.01);
    }
    if (b.types.find("inverse") != std::string::npos) {
      // With the knee locked the motor moves: the crank and the rod are aligned.
      ++inverse;
      const Eigen::Vector3d q = solve_knee(middle_of_box, [&](const Eigen::Vector3d& x) {
        return cross(knee.crank(x[1]), knee.rod(x[1], x[2]));
      });
      CHECK((q - middle_of_box).norm() < 0.01);
    }
  }
  // A non-Grashof four-bar (0.1 + 0.412 > 0.316 + 0.141): each alignment twice.
  CHECK(forward == 2);
  CHECK(inverse == 2);
}
