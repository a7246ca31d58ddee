// What `ik` and `cuspidal` claim of 6R arms (singc --frames variables: the tool's frame is the
// pose), checked against the arms' joint axes computed here (screw_arm.hpp): Wenger's 3R with
// a spherical wrist has a witness, two configurations of one pose joined by a path of one sign
// of det J; the UR5e's configurations of a pose each have their own signs of det J's three
// factors, so no two share an aspect; `ik` finds what Newton's method finds from a grid.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "run_solver.hpp"
#include "screw_arm.hpp"

namespace {

using nlohmann::json;
using singc::testing::ScrewArm;
using singc::testing::Vector6d;

int sign(double v) {
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}

Vector6d joints(const json& values, const std::vector<std::string>& names) {
  Vector6d q;
  for (int k = 0; k < 6; ++k) q[k] = values.at(names[std::size_t(k)]).get<double>();
  return q;
}

Vector6d joints(const std::map<std::string, double>& row, const std::vector<std::string>& names) {
  Vector6d q;
  for (int k = 0; k < 6; ++k) q[k] = row.at(names[std::size_t(k)]);
  return q;
}

/// A pose as the solver writes it: LINK.r11 ... LINK.r33 and LINK.x, y, z, as a 4x4 matrix.
Eigen::Matrix4d pose_of(const json& values, const std::string& link) {
  Eigen::Matrix4d G = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      G(i, j) =
          values.at(link + ".r" + std::to_string(i + 1) + std::to_string(j + 1)).get<double>();
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) G(i, 3) = values.at(link + "." + axes[i]).get<double>();
  return G;
}

double angle_gap(const Vector6d& a, const Vector6d& b) {
  double gap = 0;
  for (int k = 0; k < 6; ++k) gap = std::max(gap, std::abs(std::remainder(a[k] - b[k], 2 * M_PI)));
  return gap;
}

std::string pose_option(const Eigen::Matrix4d& G, const std::string& link) {
  std::ostringstream text;
  text.precision(17);
  text << "--at ";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) text << link << ".r" << i + 1 << j + 1 << "=" << G(i, j) << ",";
  text << link << ".x=" << G(0, 3) << "," << link << ".y=" << G(1, 3) << "," << link
       << ".z=" << G(2, 3);
  return text.str();
}

/// The misfit of the motion at q to the pose G: the position's, and the rotation's as the
/// skew part of G_R^T R(q).
Vector6d misfit(const ScrewArm& arm, const Vector6d& q, const Eigen::Matrix4d& G) {
  const Eigen::Matrix4d M = arm.motion(q);
  const Eigen::Matrix3d D = G.block<3, 3>(0, 0).transpose() * M.block<3, 3>(0, 0);
  Vector6d r;
  r.head<3>() = M.block<3, 1>(0, 3) - G.block<3, 1>(0, 3);
  r.tail<3>() << D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1);
  return r;
}

/// Every configuration of the pose that Newton's method finds from a 5^6 grid of starts.
std::vector<Vector6d> newton_solutions(const ScrewArm& arm, const Eigen::Matrix4d& G) {
  std::vector<Vector6d> found;
  constexpr int n = 5;
  for (int start = 0; start < n * n * n * n * n * n; ++start) {
    Vector6d q;
    for (int k = 0, s = start; k < 6; ++k, s /= n) q[k] = -M_PI + 2 * M_PI * (s % n + 0.5) / n;
    for (int step = 0; step < 50; ++step) {
      const Vector6d r = misfit(arm, q, G);
      if (r.norm() < 1e-13) break;
      singc::testing::Matrix6d J;
      for (int k = 0; k < 6; ++k) {
        Vector6d h = Vector6d::Zero();
        h[k] = 1e-7;
        J.col(k) = (misfit(arm, q + h, G) - misfit(arm, q - h, G)) / 2e-7;
      }
      q -= J.colPivHouseholderQr().solve(r);
    }
    // The skew part also vanishes at a half turn from G: the trace tells them apart.
    const Eigen::Matrix3d D = G.block<3, 3>(0, 0).transpose() * arm.motion(q).block<3, 3>(0, 0);
    if (misfit(arm, q, G).norm() > 1e-10 || D.trace() < 1) continue;
    bool seen = false;
    for (const Vector6d& f : found) seen = seen || angle_gap(f, q) < 1e-6;
    if (!seen) found.push_back(q);
  }
  return found;
}

const std::vector<std::string> kWenger = {"q1", "q2", "q3", "q4", "q5", "q6"};
const std::vector<std::string> kUr = {"shoulder_pan", "shoulder_lift", "elbow",
                                      "wrist_1",      "wrist_2",       "wrist_3"};

/// The UR5e's det J factors (examples/ur5e.sym): the elbow, sin(elbow); the wrist,
/// sin(wrist_2); the shoulder, a2 cos(lift) + a3 cos(lift + elbow) + d5 sin(lift + elbow +
/// wrist_1).
std::array<int, 3> ur_factor_signs(const Vector6d& q) {
  const double shoulder = -0.425 * std::cos(q[1]) - 0.3922 * std::cos(q[1] + q[2]) +
                          0.0997 * std::sin(q[1] + q[2] + q[3]);
  return {sign(std::sin(q[2])), sign(std::sin(q[4])), sign(shoulder)};
}

}  // namespace

TEST_CASE("Wenger's 3R with a spherical wrist is cuspidal: a witness joined by a free segment",
          "[end_to_end][cuspidal]") {
  const ScrewArm arm = singc::testing::wenger_6r();
  const auto run =
      singc::testing::run_solver(SINGC_WENGER_6R_SOLVER, "cuspidal --poses 20", "cuspidal_6r");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  const json witness =
      json::parse(singc::testing::read_file(singc::testing::output_file("cuspidal_6r")));
  REQUIRE(witness.at("cuspidal").get<bool>());
  const Eigen::Matrix4d G = pose_of(witness.at("pose"), "l6");
  const Vector6d a = joints(witness.at("configurations")[0], kWenger);
  const Vector6d b = joints(witness.at("configurations")[1], kWenger);

  SECTION("the two configurations reach the pose, its rotation and its origin, and differ") {
    CHECK((arm.motion(a) - G).cwiseAbs().maxCoeff() < 1e-8);
    CHECK((arm.motion(b) - G).cwiseAbs().maxCoeff() < 1e-8);
    CHECK(angle_gap(a, b) > 0.1);
  }
  SECTION("no singularity separates them: det J keeps one sign along the path, densely") {
    const int start = sign(arm.determinant(a));
    REQUIRE(start != 0);
    const json& path = witness.at("path");
    REQUIRE(path.size() > 2);
    CHECK(angle_gap(joints(path.front(), kWenger), a) < 1e-9);
    CHECK(angle_gap(joints(path.back(), kWenger), b) < 1e-9);
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Vector6d q = joints(path[i], kWenger);
      // On the C-space: the tool's frame there is the arm's.
      CHECK((arm.motion(q) - pose_of(path[i], "l6")).cwiseAbs().maxCoeff() < 1e-9);
      if (i == 0) continue;
      const Vector6d p = joints(path[i - 1], kWenger);
      for (int k = 0; k <= 8; ++k) CHECK(sign(arm.determinant(p + (q - p) * (k / 8.0))) == start);
    }
  }
}

TEST_CASE("the UR5e: no witness, each configuration of a pose with signs of its own",
          "[end_to_end][cuspidal]") {
  const ScrewArm arm = singc::testing::ur5e();
  const auto run = singc::testing::run_solver(SINGC_UR5E_FRAMES_SOLVER,
                                              "cuspidal --poses 6 --seed 3", "cuspidal_ur5e");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 5);
  const json result =
      json::parse(singc::testing::read_file(singc::testing::output_file("cuspidal_ur5e")));
  CHECK_FALSE(result.at("cuspidal").get<bool>());
  const json& poses = result.at("poses_without_witness");
  REQUIRE(poses.size() == 6);
  int relative = 0;  // det J's sign against the factors', one for the whole arm
  for (const json& tried : poses) {
    const Eigen::Matrix4d G = pose_of(tried.at("pose"), "wrist3");
    const json& configurations = tried.at("configurations");
    CHECK(configurations.size() >= 2);
    // det J is the three factors' product up to one constant sign, so configurations whose
    // signs differ in a factor lie in different aspects: each has its own, no witness.
    std::set<std::array<int, 3>> seen;
    for (const json& c : configurations) {
      const Vector6d q = joints(c, kUr);
      CHECK((arm.motion(q) - G).cwiseAbs().maxCoeff() < 1e-8);
      const std::array<int, 3> s = ur_factor_signs(q);
      const int r = sign(arm.determinant(q)) * s[0] * s[1] * s[2];
      CHECK(r != 0);
      CHECK((relative == 0 || r == relative));
      relative = r;
      CHECK(seen.insert(s).second);
    }
  }
}

TEST_CASE("ik of a 6R pose: Newton's configurations from a grid, each certified",
          "[end_to_end][cuspidal]") {
  const ScrewArm arm = singc::testing::ur5e();
  Vector6d drawn;
  drawn << 0.3, -1.1, 1.4, -0.6, 0.9, 0.2;
  const Eigen::Matrix4d G = arm.motion(drawn);
  const auto run = singc::testing::run_solver(
      SINGC_UR5E_FRAMES_SOLVER, "ik --threads 2 " + pose_option(G, "wrist3"), "ik_ur5e");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  // Not searched whole: the run says so.
  CHECK_THAT(run.stderr_text, Catch::Contains("not proven every one"));
  const auto rows = singc::testing::read_table(singc::testing::output_file("ik_ur5e"));
  const std::vector<Vector6d> newton = newton_solutions(arm, G);
  REQUIRE(newton.size() == 8);
  REQUIRE(rows.size() == newton.size());
  std::set<std::size_t> matched;
  int relative = 0;
  for (const auto& row : rows) {
    const Vector6d q = joints(row, kUr);
    CHECK(row.at("certified") == 1);
    CHECK(row.at("aspect") == -1);
    // The proven sign of det M is det J's, up to one sign for the whole arm.
    const int r = int(row.at("det_sign")) * sign(arm.determinant(q));
    CHECK(r != 0);
    CHECK((relative == 0 || r == relative));
    relative = r;
    CHECK((arm.motion(q) - G).cwiseAbs().maxCoeff() < 1e-8);
    for (std::size_t k = 0; k < newton.size(); ++k)
      if (angle_gap(newton[k], q) < 1e-6) matched.insert(k);
  }
  CHECK(matched.size() == newton.size());
  // The Newton starts are shared out among the threads; one thread finds the same.
  const auto alone = singc::testing::run_solver(
      SINGC_UR5E_FRAMES_SOLVER, "ik --threads 1 " + pose_option(G, "wrist3"), "ik_ur5e_alone");
  REQUIRE(alone.exit_code == 0);
  CHECK(singc::testing::read_file(singc::testing::output_file("ik_ur5e_alone")) ==
        singc::testing::read_file(singc::testing::output_file("ik_ur5e")));
}

TEST_CASE("a 6R pose whose rotation is none is refused with the reason", "[end_to_end][cuspidal]") {
  Eigen::Matrix4d G = singc::testing::ur5e().motion(Vector6d::Constant(0.4));
  G(0, 0) += 0.01;
  const auto run = singc::testing::run_solver(SINGC_UR5E_FRAMES_SOLVER,
                                              "ik " + pose_option(G, "wrist3"), "ik_ur5e_bad");
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.stderr_text, Catch::Contains("are not a rotation"));
}
