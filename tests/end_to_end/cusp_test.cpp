// The set `cusp` of a 3R positioning arm, checked against the arms' DH tables computed here
// (dh_arm.hpp): Newton's method on det J = 0 and on det J's derivative along its kernel finds
// the cusp configurations with the first joint at 0. Wenger's 3R has four, each in a box of the
// set and each box around one; a generic arm drawn at random has none, and the set is empty
// (so `cuspidal` says it is not cuspidal); the elbow 3R, not generic, has boxes only where both
// factors of its det J vanish.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "dh_arm.hpp"
#include "run_solver.hpp"

namespace {

using singc::testing::DhArm;

/// adj(J) w for a fixed w: a kernel vector of J wherever det J = 0 (J adj(J) = det J I), and
/// smooth in the joints, where one from a decomposition may change sign. Zero where w is
/// orthogonal to the left kernel, or where J has rank 1.
Eigen::Vector3d kernel_direction(const Eigen::Matrix3d& J) {
  const Eigen::Vector3d w(0.3, 0.5, 0.8);
  const Eigen::Vector3d r0 = J.row(0), r1 = J.row(1), r2 = J.row(2);
  return w[0] * r1.cross(r2) + w[1] * r2.cross(r0) + w[2] * r0.cross(r1);
}

/// (det J, det J's derivative along the unit kernel direction) at (0, q2, q3): both vanish at a
/// cusp configuration, where the kernel is tangent to the singular set.
Eigen::Vector2d cusp_residual(const DhArm& arm, const Eigen::Vector2d& q23) {
  const Eigen::Vector3d q(0, q23[0], q23[1]);
  const Eigen::Matrix3d J = arm.axis_jacobian(q);
  const Eigen::Vector3d v = kernel_direction(J).normalized();
  constexpr double h = 1e-5;
  const double along =
      (arm.axis_jacobian(q + h * v).determinant() - arm.axis_jacobian(q - h * v).determinant()) /
      (2 * h);
  return {J.determinant(), along};
}

double angle_gap(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::max(std::abs(std::remainder(a[0] - b[0], 2 * M_PI)),
                  std::abs(std::remainder(a[1] - b[1], 2 * M_PI)));
}

/// Every cusp configuration (q2, q3) with q1 = 0 that Newton's method reaches from a 24^2 grid
/// of starts, but those with the tip on the first axis (there the first joint alone is the
/// kernel, tangent to the singular set as it turns the whole arm) and the false roots where
/// adj(J) w = 0.
std::vector<Eigen::Vector2d> newton_cusps(const DhArm& arm) {
  std::vector<Eigen::Vector2d> found;
  constexpr int n = 24;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Eigen::Vector2d q(-M_PI + 2 * M_PI * (i + 0.5) / n, -M_PI + 2 * M_PI * (j + 0.5) / n);
      for (int step = 0; step < 50; ++step) {
        const Eigen::Vector2d r = cusp_residual(arm, q);
        if (r.norm() < 1e-11) break;
        Eigen::Matrix2d D;
        for (int k = 0; k < 2; ++k) {
          Eigen::Vector2d e = Eigen::Vector2d::Zero();
          e[k] = 1e-7;
          D.col(k) = (cusp_residual(arm, q + e) - cusp_residual(arm, q - e)) / 2e-7;
        }
        q -= D.colPivHouseholderQr().solve(r);
      }
      if (!q.allFinite() || cusp_residual(arm, q).norm() > 1e-9) continue;
      const Eigen::Vector3d configuration(0, q[0], q[1]);
      const Eigen::Vector3d tip = arm.tip(configuration);
      if (std::hypot(tip.x(), tip.y()) < 1e-6) continue;
      if (kernel_direction(arm.axis_jacobian(configuration)).norm() < 1e-6) continue;
      bool seen = false;
      for (const Eigen::Vector2d& f : found) seen = seen || angle_gap(f, q) < 1e-6;
      if (!seen) found.push_back(q);
    }
  return found;
}

bool holds(const singc::testing::ResultBox& box, const Eigen::Vector2d& q23, double margin) {
  return singc::testing::angle_in(0.0, box.sides.at("q1"), margin) &&
         singc::testing::angle_in(q23[0], box.sides.at("q2"), margin) &&
         singc::testing::angle_in(q23[1], box.sides.at("q3"), margin);
}

}  // namespace

TEST_CASE("Wenger's 3R has four cusp points: each in a box of the set cusp, each box around one",
          "[end_to_end][cusp]") {
  const DhArm wenger = singc::testing::wenger_3r();
  const std::vector<Eigen::Vector2d> cusps = newton_cusps(wenger);
  // Four, as in the classification of orthogonal 3R arms (Baili, Wenger and Chablat 2004).
  REQUIRE(cusps.size() == 4);
  const auto run =
      singc::testing::run_solver(SINGC_WENGER_3R_SOLVER, "cusp --sigma 0.01", "cusp_wenger");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  // Newton's points are within about 1e-9 of the true ones; the boxes are as narrow.
  constexpr double margin = 1e-7;
  SECTION("no cusp configuration is lost") {
    for (const Eigen::Vector2d& c : cusps) {
      bool inside = false;
      for (const auto& box : run.boxes) inside = inside || holds(box, c, margin);
      CHECK(inside);
    }
  }
  SECTION("every box holds a cusp configuration, and its end point") {
    REQUIRE(run.boxes.size() == cusps.size());
    for (const auto& box : run.boxes) {
      int held = 0;
      for (const Eigen::Vector2d& c : cusps) {
        if (!holds(box, c, margin)) continue;
        ++held;
        const Eigen::Vector3d tip = wenger.tip({0, c[0], c[1]});
        CHECK(singc::testing::value_in(tip.x(), box.sides.at("E.x"), margin));
        CHECK(singc::testing::value_in(tip.y(), box.sides.at("E.y"), margin));
        CHECK(singc::testing::value_in(tip.z(), box.sides.at("E.z"), margin));
      }
      CHECK(held == 1);
    }
  }
}

TEST_CASE("a generic 3R drawn at random has no cusp point, and cuspidal says it is not cuspidal",
          "[end_to_end][cusp]") {
  CHECK(newton_cusps(singc::testing::generic_3r()).empty());
  SECTION("the set cusp is empty, its search complete") {
    const auto run =
        singc::testing::run_solver(SINGC_GENERIC_3R_SOLVER, "cusp --sigma 0.05", "cusp_generic");
    INFO(run.stderr_text);
    CHECK(run.exit_code == 0);  // 3 would be a search stopped early
    CHECK(run.boxes.empty());
    CHECK(run.stderr_text.find("explored 1\n") != std::string::npos);
  }
  SECTION("cuspidal finds no witness and reports no cusp point") {
    const auto run = singc::testing::run_solver(
        SINGC_GENERIC_3R_SOLVER, "cuspidal --sigma 0.1 --poses 20", "cuspidal_generic");
    INFO(run.stderr_text);
    CHECK(run.exit_code == 5);
    const nlohmann::json out = nlohmann::json::parse(
        singc::testing::read_file(singc::testing::output_file("cuspidal_generic")));
    CHECK_FALSE(out.at("cuspidal").get<bool>());
    CHECK(out.at("cusp_points").at("complete").get<bool>());
    CHECK(out.at("cusp_points").at("boxes").empty());
  }
}

TEST_CASE("the elbow 3R, not generic, has cusp boxes only where both factors of det J vanish",
          "[end_to_end][cusp]") {
  const auto run =
      singc::testing::run_solver(SINGC_ELBOW_3R_SOLVER, "cusp --sigma 0.1", "cusp_elbow");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  REQUIRE(!run.boxes.empty());
  // det J = sin q3 (cos q2 + cos(q2 + q3)) up to a constant: the elbow stretched or folded,
  // and the tip on the first axis. Where both vanish det J's gradient does, and every
  // direction is "tangent": these are no cusps, and the cusp test does not apply.
  double elbow = 0, shoulder = 0;
  for (const auto& box : run.boxes) {
    const double q2 = singc::testing::middle(box, "q2"), q3 = singc::testing::middle(box, "q3");
    elbow = std::max(elbow, std::abs(std::sin(q3)));
    shoulder = std::max(shoulder, std::abs(std::cos(q2) + std::cos(q2 + q3)));
  }
  CHECK(elbow < 0.1);
  CHECK(shoulder < 0.2);
}

TEST_CASE("an arm that is not a 3R positioning arm has no set cusp, and is told why",
          "[end_to_end][cusp]") {
  const auto run = singc::testing::run_solver(SINGC_ARM2R_SOLVER, "cusp", "cusp_arm2R");
  CHECK(run.exit_code == 2);
  CHECK(run.stderr_text.find("no set 'cusp' for arm2R: it is built for 3R positioning arms") !=
        std::string::npos);
}

TEST_CASE("the set cusp holds its first joint at 0 itself, so --fix is refused",
          "[end_to_end][cusp]") {
  const auto run =
      singc::testing::run_solver(SINGC_WENGER_3R_SOLVER, "cusp --fix q1=0.3", "cusp_fixed");
  CHECK(run.exit_code == 2);
  CHECK(run.stderr_text.find("--fix does not apply to the set cusp") != std::string::npos);
}
