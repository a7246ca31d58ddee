// Placing a linkage at a configuration (singc/pose.hpp), for its drawings: the placed joints'
// points agree with the forward kinematics by hand, every joint holds its two links together,
// and links stay rigid from one configuration to another.
#include <catch2/catch.hpp>

#include <singc/frontend.hpp>
#include <singc/pose.hpp>

#include <cmath>
#include <map>
#include <random>
#include <string>

namespace {

using Point = std::array<double, 3>;

std::string example(const std::string& name) {
  return std::string(SINGC_EXAMPLES_DIR) + "/" + name;
}

double distance(const Point& a, const Point& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

Point point(const singc::Pose& pose, const std::string& link, const std::string& name) {
  for (const auto& l : pose.links)
    if (l.name == link)
      for (const auto& p : l.points)
        if (p.name == name) return p.at;
  FAIL("no point " << link << "." << name);
  return {};
}

double quantity(const singc::Pose& pose, const std::string& name) {
  for (const auto& [q, v] : pose.quantities)
    if (q == name) return v;
  FAIL("no quantity " << name);
  return 0;
}

/// Poses from random starts (those from which Newton assembles the linkage).
std::vector<singc::Pose> random_poses(const singc::ir::Mechanism& m, int wanted) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), unit(0, 1);
  std::vector<singc::Pose> poses;
  for (int attempt = 0; attempt < 200 && int(poses.size()) < wanted; ++attempt) {
    std::map<std::string, double> values;
    for (const auto& q : m.quantities) {
      const double lo = m.at_defaults(q.lo), hi = m.at_defaults(q.hi);
      values[q.name] =
          q.kind == singc::QuantityKind::angle ? angle(random) : lo + (hi - lo) * unit(random);
    }
    try {
      poses.push_back(singc::pose_at(m, values));
    } catch (const singc::PoseError&) {
    }
  }
  REQUIRE(int(poses.size()) == wanted);
  return poses;
}

/// Joints that hold a point of one link at a point of the other.
bool holds_points_together(const std::string& kind) {
  return kind == "revolute" || kind == "spherical" || kind == "universal";
}

}  // namespace

TEST_CASE("a placed crank-rocker is where its forward kinematics puts it", "[frontend][pose]") {
  const auto m = singc::compile_file(example("four_bar.sym"));
  // Near a configuration, not on it: the pose closes the loop nearby.
  const singc::Pose pose = singc::pose_at(m, {{"crank", 0.5}, {"coupler", 0.3}, {"rocker", 1.6}});
  const double crank = quantity(pose, "crank"), rocker = quantity(pose, "rocker");
  const Point B = point(pose, "crank", "B"), C = point(pose, "rocker", "C");
  CHECK(B[0] == Approx(std::cos(crank)).margin(1e-9));  // crank a = 1 from A = (0, 0)
  CHECK(B[1] == Approx(std::sin(crank)).margin(1e-9));
  CHECK(C[0] == Approx(3 + 2 * std::cos(rocker)).margin(1e-9));  // rocker c = 2 from D = (3, 0)
  CHECK(C[1] == Approx(2 * std::sin(rocker)).margin(1e-9));
  CHECK(distance(B, C) == Approx(3).margin(1e-9));  // the coupler b = 3 closes the loop
  CHECK(std::abs(crank - 0.5) < 0.3);               // near where it started
  SECTION("the input joint, the output link and the ground are marked") {
    for (const auto& j : pose.joints) CHECK(j.input == (j.name == "JA"));
    for (const auto& l : pose.links) {
      CHECK(l.output == (l.name == "rocker"));
      CHECK(l.ground == (l.name == "frame"));
    }
  }
}

TEST_CASE("placed linkages keep their joints together and their links rigid", "[frontend][pose]") {
  for (const char* file : {"four_bar.sym", "planar_2dof_links.sym", "slider_crank.sym",
                           "three_rpr.sym", "rssr.sym", "three_rps.sym"}) {
    INFO(file);
    const auto m = singc::compile_file(example(file));
    const std::vector<singc::Pose> poses = random_poses(m, 2);
    for (const singc::Pose& pose : poses) {
      for (const auto& j : pose.joints) {
        if (!holds_points_together(j.kind)) continue;
        INFO(j.name);
        const Point a = pose.links[j.link].points[j.point].at;
        const Point b = pose.links[j.other_link].points[j.other_point].at;
        CHECK(distance(a, b) < 1e-8);
      }
    }
    for (std::size_t k = 0; k < poses[0].links.size(); ++k) {
      const auto& first = poses[0].links[k].points;
      const auto& second = poses[1].links[k].points;
      REQUIRE(first.size() == second.size());
      for (std::size_t p = 1; p < first.size(); ++p) {
        INFO(poses[0].links[k].name);
        CHECK(distance(first[p].at, first[0].at) ==
              Approx(distance(second[p].at, second[0].at)).margin(1e-8));
      }
    }
  }
}

TEST_CASE("a pose holds the quantities given and finds the others", "[frontend][pose]") {
  const auto m = singc::compile_file(example("three_rpr.sym"));
  const singc::Pose pose = singc::pose_at(m, {{"platform", 0.2}, {"P.x", 5}, {"P.y", 4}});
  CHECK(quantity(pose, "platform") == 0.2);
  CHECK(quantity(pose, "P.x") == 5);
  const Point P = point(pose, "platform", "P");
  CHECK(P[0] == Approx(5).margin(1e-9));
  CHECK(P[1] == Approx(4).margin(1e-9));
  // Each leg reaches its platform joint from its base.
  CHECK(distance(point(pose, "platform", "B1"), point(pose, "rod1", "B")) < 1e-8);
  CHECK(distance(point(pose, "base", "A1"), point(pose, "leg1", "A")) < 1e-8);
}

TEST_CASE("a pose is of a linkage's own quantities", "[frontend][pose]") {
  const auto m = singc::compile_file(example("four_bar.sym"));
  CHECK_THROWS_WITH(singc::pose_at(m, {{"crank", 0.5}, {"coupler", 0}, {"rocker", 1}, {"x", 1}}),
                    Catch::Contains("has no quantity 'x'"));
  const auto equations = singc::compile_file(example("three_slider.sym"));
  CHECK_THROWS_AS(singc::pose_at(equations, {{"yA", 0}, {"yB", 0}, {"xC", 0}}), singc::PoseError);
}
