// Robots read from URDF files (tests/frontend/urdf/, examples/ur5e.urdf) against forward
// kinematics computed here: the test reads each file itself with tinyxml2 and chains Eigen
// transforms, so the tip twist's Jacobian singc derives is checked against an independent
// reading of the same file.
#include <catch2/catch.hpp>

#include <tinyxml2.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "chain_jacobian.hpp"
#include "ir_helpers.hpp"
#include "urdf_kinematics.hpp"

namespace {

using singc::testing::value;

std::string urdf(const std::string& name) {
  return std::string(SINGC_TESTS_DIR) + "/urdf/" + name;
}

using singc::testing::urdf::chain;
using singc::testing::urdf::twist_jacobian;
using UrdfJoint = singc::testing::urdf::Joint;

GiNaC::exmap point(const singc::ir::Mechanism& m, const std::map<std::string, double>& q) {
  return singc::testing::at_quantities(m, q);
}

struct Case {
  std::string file, root, tip;  // root: the file's root link when empty
  std::vector<std::string> outputs;
};

}  // namespace

TEST_CASE("the tip twist's Jacobian is the URDF's forward kinematics differentiated",
          "[frontend][urdf]") {
  const std::vector<Case> cases = {
      {urdf("planar_2r.urdf"), "base", "tool", {"vx", "vy"}},
      {urdf("elbow_3r.urdf"), "base", "tip", {"vx", "vy", "vz"}},
      {urdf("offsets.urdf"), "world", "flange", {"wx", "wy", "vx", "vz"}},
      {urdf("offsets.urdf"), "column", "flange", {"wz", "vx", "vy"}},
      {std::string(SINGC_EXAMPLES_DIR) + "/ur5e.urdf", "world", "tool0", {}}};
  const std::vector<std::string> parts = {"wx", "wy", "wz", "vx", "vy", "vz"};
  std::mt19937 rng(5);
  for (const Case& c : cases) {
    INFO(c.file << " from " << c.root << " to " << c.tip);
    const auto m = singc::compile_urdf(c.file, {c.tip, c.root, c.outputs});
    const std::vector<UrdfJoint> joints = chain(c.file, c.root, c.tip);
    std::vector<std::string> moving;
    for (const UrdfJoint& j : joints)
      if (j.type != "fixed") moving.push_back(j.name);
    REQUIRE(m.velocity.input_count == int(moving.size()));
    for (int k = 0; k < m.velocity.input_count; ++k)
      CHECK(m.velocity.columns[m.velocity.output_count + k].name == moving[k] + "'");
    const std::vector<std::string> rows = c.outputs.empty() ? parts : c.outputs;
    for (int trial = 0; trial < 5; ++trial) {
      std::map<std::string, double> q;
      for (const std::string& name : moving)
        q[name] = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
      if (q.count("lift")) q["lift"] = 0.3 + 0.1 * trial;  // a slide within its limits
      const Eigen::MatrixXd expected = twist_jacobian(joints, q, moving);
      const Eigen::MatrixXd derived = singc::testing::chain_jacobian(m, point(m, q));
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const auto part = std::find(parts.begin(), parts.end(), rows[r]) - parts.begin();
        INFO(rows[r] << " at trial " << trial);
        CHECK((derived.row(Eigen::Index(r)) - expected.row(part)).norm() < 1e-6);
      }
    }
  }
}

TEST_CASE("a URDF chain's joints are its quantities, named and limited as in the file",
          "[frontend][urdf]") {
  const auto ranges = [](const singc::ir::Mechanism& m) {
    std::map<std::string, std::pair<double, double>> out;
    for (const auto& q : m.quantities) out[q.name] = {value(q.lo, {}), value(q.hi, {})};
    return out;
  };

  SECTION("revolute and prismatic joints keep their limits, continuous ones turn all round") {
    const auto m =
        singc::compile_urdf(urdf("offsets.urdf"), {"flange", "", {"wx", "wy", "vx", "vz"}});
    const auto r = ranges(m);
    CHECK(r.size() == 4);  // fixed joints and the finger's joint off the chain are not there
    CHECK(r.at("turn") == std::pair<double, double>(-M_PI, M_PI));
    CHECK(r.at("lift") == std::pair<double, double>(0, 0.8));
    CHECK(r.at("swing") == std::pair<double, double>(-2, 2));
    CHECK(r.at("roll") == std::pair<double, double>(-3, 3));
  }

  SECTION("fewer outputs than joints: a redundant arm, its limits where workspace stops") {
    const auto m = singc::compile_urdf(urdf("offsets.urdf"), {"flange", "", {"vx", "vz"}});
    REQUIRE(m.systems.size() == 2);
    CHECK(m.systems[1].name == "workspace");
    std::vector<std::string> limited;
    for (const auto& limit : m.limits) limited.push_back(limit.name);
    CHECK(limited == std::vector<std::string>{"lift", "swing", "roll"});  // not continuous turn
  }

  SECTION("--root starts the chain at a link inside the tree") {
    const auto m =
        singc::compile_urdf(urdf("offsets.urdf"), {"flange", "column", {"wz", "vx", "vy"}});
    const auto r = ranges(m);
    CHECK(r.size() == 3);
    CHECK(r.count("lift") == 1);
    CHECK(r.count("turn") == 0);
  }

  SECTION("a root off the tip's path is an error") {
    CHECK_THROWS_WITH(singc::compile_urdf(urdf("offsets.urdf"), {"flange", "camera", {}}),
                      Catch::Contains("link 'camera' is not on the path"));
  }

  SECTION("the robot's name, made an identifier, names the mechanism") {
    CHECK(singc::compile_urdf(urdf("planar_2r.urdf"), {"tool", "", {"vx", "vy"}}).name ==
          "planar_2r");
  }
}

TEST_CASE("angles within 1e-9 of a multiple of pi/2 give exact rotations", "[frontend][urdf]") {
  // elbow_3r.urdf turns its shoulder frame by rpy 1.5707963268 and limits its joints at
  // +-3.14159265359: its L has the link lengths 1/2 and 2/5 as coefficients, nothing else.
  const auto m = singc::compile_urdf(urdf("elbow_3r.urdf"), {"tip", "", {"vx", "vy", "vz"}});
  std::set<std::string> coefficients;
  const auto& L = m.velocity.entries;
  for (unsigned r = 0; r < L.rows(); ++r)
    for (unsigned c = 0; c < L.cols(); ++c) {
      const GiNaC::ex e = L(r, c).expand();
      for (std::size_t k = 0; k < (GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1); ++k) {
        const GiNaC::ex term = GiNaC::is_a<GiNaC::add>(e) ? e.op(k) : e;
        GiNaC::ex coefficient = term;
        for (const auto& v : m.configuration) coefficient = coefficient.subs(v.symbol == 1);
        std::ostringstream text;
        text << GiNaC::abs(coefficient);
        coefficients.insert(text.str());
      }
    }
  CHECK(coefficients == std::set<std::string>{"0", "1", "1/2", "2/5"});
  for (const auto& q : m.quantities) CHECK(q.hi == GiNaC::Pi);
}

TEST_CASE("a .sym file closes a loop on a URDF tree", "[frontend][urdf]") {
  // knee.sym pins the rod of knee.urdf to the shank. Here the loop is solved independently:
  // for a motor angle, Newton on the pin's two positions (the xz plane) gives knee and rod_top.
  const auto m = singc::compile_file(urdf("knee.sym"));
  const auto Ry = [](double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()); };
  const auto gap = [&](double motor, const Eigen::Vector2d& kr) {
    const Eigen::Vector3d crank_end =
        Eigen::Vector3d(0.1, 0, -0.1) + Ry(motor) * Eigen::Vector3d(0.1, 0, 0);
    const Eigen::Vector3d rod_pin = crank_end + Ry(motor + kr[1]) * Eigen::Vector3d(-0.1, 0, -0.4);
    const Eigen::Vector3d shank_pin =
        Eigen::Vector3d(0, 0, -0.4) + Ry(kr[0]) * Eigen::Vector3d(0.1, 0, -0.1);
    const Eigen::Vector3d d = rod_pin - shank_pin;
    return Eigen::Vector2d(d.x(), d.z());
  };
  const auto solve = [&](double motor, Eigen::Vector2d kr) {
    for (int step = 0; step < 50; ++step) {
      Eigen::Matrix2d J;
      for (int k = 0; k < 2; ++k) {
        Eigen::Vector2d h = Eigen::Vector2d::Zero();
        h[k] = 1e-7;
        J.col(k) = (gap(motor, kr + h) - gap(motor, kr - h)) / 2e-7;
      }
      kr -= J.inverse() * gap(motor, kr);
    }
    REQUIRE(gap(motor, kr).norm() < 1e-12);
    return kr;
  };
  Eigen::Vector2d kr(0, 0);  // the home pose is assembled
  for (double motor = 0; motor <= 0.3; motor += 0.05) {
    kr = solve(motor, kr);
    const std::map<std::string, double> q = {{"motor", motor}, {"knee", kr[0]}, {"rod_top", kr[1]}};
    INFO("motor " << motor);
    for (const auto& c : m.constraints) CHECK(std::abs(value(c.polynomial, point(m, q))) < 1e-12);
    // The knee's rate per unit of the motor's, from L's kernel and from the solved loop.
    const auto& L = m.velocity.entries;
    Eigen::MatrixXd l(L.rows(), L.cols());
    for (unsigned r = 0; r < L.rows(); ++r)
      for (unsigned c = 0; c < L.cols(); ++c) l(r, c) = value(L(r, c), point(m, q));
    const Eigen::VectorXd kernel = l.fullPivLu().kernel().col(0);
    const double h = 1e-6;
    const double dknee = (solve(motor + h, kr)[0] - solve(motor - h, kr)[0]) / (2 * h);
    CHECK(kernel[0] / kernel[1] == Approx(dknee).epsilon(1e-6));  // columns: knee', motor', ...
  }
}

TEST_CASE("an error in the URDF file a .sym file reads names the URDF file's line",
          "[frontend][urdf]") {
  const std::string sym = std::string(SINGC_TESTS_DIR) + "/bad/inline.sym";
  const std::string text = "mechanism m\nrobot \"../bad_urdf/zero_axis.urdf\"\n";
  try {
    singc::compile_mechanism(text, sym);
    FAIL("a URDF with an axis of length 0 was read");
  } catch (const singc::CompileError& e) {
    CHECK(e.location().file == std::string(SINGC_TESTS_DIR) + "/bad/../bad_urdf/zero_axis.urdf");
    CHECK(e.location().line == 8);
    CHECK(e.message() == "joint 'j' has an axis of length 0");
  }
}
