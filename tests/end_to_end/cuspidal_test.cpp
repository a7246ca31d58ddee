// What `ik` and `cuspidal` claim, checked against the arms' DH tables computed here
// (dh_arm.hpp): a witness's two configurations reach one pose and a path of one sign of det J
// joins them (Wenger's orthogonal 3R, cuspidal); a pose's configurations are every solution
// that Newton's method finds from a dense grid of starts; the elbow 3R, whose det J factors
// into an elbow and a shoulder term, has each configuration in the aspect of its signs.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "dh_arm.hpp"
#include "run_solver.hpp"

namespace {

using nlohmann::json;
using singc::testing::DhArm;

int sign(double v) {
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}

Eigen::Vector3d angles(const json& configuration) {
  return {configuration.at("q1").get<double>(), configuration.at("q2").get<double>(),
          configuration.at("q3").get<double>()};
}

/// The end point E of a pose or a configuration.
Eigen::Vector3d end_point(const json& values) {
  return {values.at("E.x").get<double>(), values.at("E.y").get<double>(),
          values.at("E.z").get<double>()};
}

Eigen::Vector3d angles(const std::map<std::string, double>& row) {
  return {row.at("q1"), row.at("q2"), row.at("q3")};
}

/// The largest difference of two configurations' angles, on the circle.
double angle_gap(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  double gap = 0;
  for (int k = 0; k < 3; ++k) gap = std::max(gap, std::abs(std::remainder(a[k] - b[k], 2 * M_PI)));
  return gap;
}

/// Every configuration of the pose that Newton's method on the DH table finds from a 16^3 grid
/// of starts (angles mod 2 pi, joined within 1e-6).
std::vector<Eigen::Vector3d> newton_solutions(const DhArm& arm, const Eigen::Vector3d& pose) {
  std::vector<Eigen::Vector3d> found;
  constexpr int n = 16;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        Eigen::Vector3d q(-M_PI + 2 * M_PI * (i + 0.5) / n, -M_PI + 2 * M_PI * (j + 0.5) / n,
                          -M_PI + 2 * M_PI * (k + 0.5) / n);
        for (int step = 0; step < 40; ++step) {
          const Eigen::Vector3d r = arm.tip(q) - pose;
          if (r.norm() < 1e-13) break;
          q -= arm.jacobian(q).colPivHouseholderQr().solve(r);
        }
        if ((arm.tip(q) - pose).norm() > 1e-10) continue;
        bool seen = false;
        for (const Eigen::Vector3d& f : found) seen = seen || angle_gap(f, q) < 1e-6;
        if (!seen) found.push_back(q);
      }
  return found;
}

std::string pose_option(const Eigen::Vector3d& p) {
  std::ostringstream text;
  text.precision(17);
  text << "--at E.x=" << p.x() << ",E.y=" << p.y() << ",E.z=" << p.z();
  return text.str();
}

}  // namespace

TEST_CASE("Wenger's 3R is cuspidal: two configurations of one pose in one aspect, joined",
          "[end_to_end][cuspidal]") {
  const DhArm wenger = singc::testing::wenger_3r();
  const auto run = singc::testing::run_solver(SINGC_WENGER_3R_SOLVER,
                                              "cuspidal --sigma 0.1 --seed 1", "cuspidal_wenger");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  const json witness =
      json::parse(singc::testing::read_file(singc::testing::output_file("cuspidal_wenger")));
  REQUIRE(witness.at("cuspidal").get<bool>());
  const Eigen::Vector3d p = end_point(witness.at("pose"));
  const Eigen::Vector3d a = angles(witness.at("configurations")[0]);
  const Eigen::Vector3d b = angles(witness.at("configurations")[1]);

  SECTION("the two configurations reach the pose and differ") {
    CHECK((wenger.tip(a) - p).norm() < 1e-8);
    CHECK((wenger.tip(b) - p).norm() < 1e-8);
    CHECK(angle_gap(a, b) > 0.1);
  }
  SECTION("no singularity separates them: det J keeps one sign along the path") {
    const int start = sign(wenger.determinant(a));
    REQUIRE(start != 0);
    const json& path = witness.at("path");
    REQUIRE(path.size() > 2);
    CHECK(angle_gap(angles(path.front()), a) < 1e-9);
    CHECK(angle_gap(angles(path.back()), b) < 1e-9);
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Eigen::Vector3d q = angles(path[i]);
      // On the C-space: its end point is the DH table's.
      CHECK((wenger.tip(q) - end_point(path[i])).norm() < 1e-9);
      const double det = wenger.determinant(q);
      CHECK(sign(det) == start);
      // Continuous: consecutive waypoints at most sigma apart in every angle.
      if (i > 0) CHECK((q - angles(path[i - 1])).cwiseAbs().maxCoeff() <= 0.1 + 1e-12);
    }
  }
}

TEST_CASE("ik lists every configuration of a pose, certified, each with its aspect",
          "[end_to_end][cuspidal]") {
  const DhArm wenger = singc::testing::wenger_3r();
  const Eigen::Vector3d drawn(0.3, -1.0, 0.7);
  const Eigen::Vector3d pose = wenger.tip(drawn);
  const auto run = singc::testing::run_solver(SINGC_WENGER_3R_SOLVER,
                                              "ik --sigma 0.1 " + pose_option(pose), "ik_wenger");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.stderr_text, Catch::Contains("proven every one"));
  const auto rows = singc::testing::read_table(singc::testing::output_file("ik_wenger"));
  const std::vector<Eigen::Vector3d> newton = newton_solutions(wenger, pose);
  // The pose's solutions are Newton's from every start, each once.
  REQUIRE(rows.size() == newton.size());
  std::set<std::size_t> matched;
  int relative = 0;  // the sign of det M against det J's, one for the whole arm
  for (const auto& row : rows) {
    const Eigen::Vector3d q = angles(row);
    CHECK(row.at("certified") == 1);
    CHECK((wenger.tip(q) - pose).norm() < 1e-8);
    for (std::size_t k = 0; k < newton.size(); ++k)
      if (angle_gap(newton[k], q) < 1e-6) matched.insert(k);
    if (row.at("det_sign") != 0) {
      const int r = int(row.at("det_sign")) * sign(wenger.determinant(q));
      CHECK((relative == 0 || r == relative));
      relative = r;
    }
  }
  CHECK(matched.size() == newton.size());
  // The drawn configuration is one of them.
  bool has_drawn = false;
  for (const auto& row : rows) has_drawn = has_drawn || angle_gap(angles(row), drawn) < 1e-6;
  CHECK(has_drawn);
  // Its two aspects are det J's signs: configurations in one aspect have one sign.
  for (const auto& x : rows)
    for (const auto& y : rows)
      if (x.at("aspect") >= 0 && x.at("aspect") == y.at("aspect"))
        CHECK(sign(wenger.determinant(angles(x))) == sign(wenger.determinant(angles(y))));
}

TEST_CASE("a pose that is not one is refused with the reason", "[end_to_end][cuspidal]") {
  const auto missing = singc::testing::run_solver(SINGC_WENGER_3R_SOLVER,
                                                  "ik --sigma 0.2 --at E.x=1,E.y=2", "ik_missing");
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.stderr_text, Catch::Contains("E.z is missing"));
  const auto angle = singc::testing::run_solver(
      SINGC_WENGER_3R_SOLVER, "ik --sigma 0.2 --at E.x=1,E.y=2,E.z=0.5,q1=0", "ik_angle");
  CHECK(angle.exit_code == 2);
  CHECK_THAT(angle.stderr_text, Catch::Contains("q1 is not a pose quantity"));
  const auto no_poses =
      singc::testing::run_solver(SINGC_WENGER_3R_SOLVER, "cuspidal --poses 0", "cuspidal_no_poses");
  CHECK(no_poses.exit_code == 2);
}

TEST_CASE("the elbow 3R: no witness in 1000 poses, each configuration in the aspect of its signs",
          "[end_to_end][cuspidal]") {
  const DhArm elbow = singc::testing::elbow_3r();
  const auto run = singc::testing::run_solver(
      SINGC_ELBOW_3R_SOLVER, "cuspidal --sigma 0.05 --poses 1000 --seed 7", "cuspidal_elbow");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 5);
  const json result =
      json::parse(singc::testing::read_file(singc::testing::output_file("cuspidal_elbow")));
  CHECK_FALSE(result.at("cuspidal").get<bool>());
  const json& poses = result.at("poses_without_witness");
  REQUIRE(poses.size() == 1000);
  // det J = a2 a3 sin q3 (a2 cos q2 + a3 cos(q2 + q3)) up to sign: the elbow's term and the
  // shoulder's (the end point's signed distance from the first axis). Each aspect holds one
  // pair of their signs, and each pair one aspect.
  std::map<int, std::set<std::pair<int, int>>> signs_of_aspect;
  std::map<std::pair<int, int>, std::set<int>> aspects_of_signs;
  std::size_t located = 0, every_one = 0;
  for (const json& tried : poses) {
    CHECK(tried.at("proven").get<bool>());
    const json& configurations = tried.at("configurations");
    const std::vector<int> aspects = tried.at("aspects").get<std::vector<int>>();
    // Four configurations for a pose off the singularities: Newton's from every start agree.
    CHECK(configurations.size() == 4);
    std::set<int> distinct;
    std::size_t here = 0;
    for (std::size_t k = 0; k < configurations.size(); ++k) {
      const Eigen::Vector3d q = angles(configurations[k]);
      CHECK((elbow.tip(q) - end_point(tried.at("pose"))).norm() < 1e-8);
      if (aspects[k] < 0) continue;
      ++here;
      CHECK(distinct.insert(aspects[k]).second);  // an aspect of its own
      const std::pair<int, int> s(sign(std::sin(q[2])),
                                  sign(std::cos(q[1]) + std::cos(q[1] + q[2])));
      signs_of_aspect[aspects[k]].insert(s);
      aspects_of_signs[s].insert(aspects[k]);
    }
    located += here;
    every_one += here == configurations.size();
  }
  CHECK(signs_of_aspect.size() == 4);
  for (const auto& [aspect, pairs] : signs_of_aspect) CHECK(pairs.size() == 1);
  for (const auto& [pair, aspects] : aspects_of_signs) CHECK(aspects.size() == 1);
  // Most configurations lie in boxes the paving proved free at this sigma.
  CHECK(located >= 3700);
  CHECK(every_one >= 900);
}
