// Legs reduced to distances (method.md section 9) against the platform's geometry computed
// here with Eigen: each leg's constraint is |B - a|^2 = P^2, its row of L is its Plücker line
// ((B - p) x d, d) against the twist with -P on its own input, its U's tilt range keeps the
// leg pointing up, and its own singularity is the leg along its U's fixed axis. Legs that
// fix more than a distance keep their joints, and say why.
#include <catch2/catch.hpp>

#include <algorithm>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "ir_helpers.hpp"

namespace {

using singc::testing::example;
using singc::testing::value;
using Values = std::map<std::string, double>;

const Eigen::Vector3d kBase[6] = {{10, 1, 0},  {-4, 9, 0},       {-6, 8, 0.5},
                                  {-5, -9, 0}, {-3, -9.5, -0.5}, {9, -3, 0}};
const Eigen::Vector3d kPlatform[6] = {{5, 3, 0},      {3, 5, 0.5}, {-6, 1, 0},
                                      {-5, -2, -0.5}, {2, -6, 0},  {4, -4, 0}};

Eigen::Matrix3d rotation_zyx(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// A pose and leg lengths at random: the reduced form's relations hold as polynomials, so no
/// assembly is needed for the rows; lengths are set where a test needs them assembled.
Values random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> position(-20, 20), height(10, 40), angle(-1.2, 1.2),
      length(1, 60);
  Values q{{"x", position(rng)}, {"y", position(rng)},  {"z", height(rng)},
           {"phi", angle(rng)},  {"theta", angle(rng)}, {"psi", angle(rng)}};
  for (int i = 1; i <= 6; ++i) q["P" + std::to_string(i)] = length(rng);
  return q;
}

std::string example_text(const std::string& name) {
  std::ifstream in(example(name));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The example with one line replaced.
std::string with_line(std::string text, const std::string& line, const std::string& by) {
  const auto at = text.find(line);
  REQUIRE(at != std::string::npos);
  return text.replace(at, line.size(), by);
}

const singc::ir::Constraint* with_origin(const std::vector<singc::ir::Constraint>& rows,
                                         const std::string& prefix) {
  for (const auto& c : rows)
    if (c.origin.rfind(prefix, 0) == 0) return &c;
  return nullptr;
}

bool any_line_has(const std::vector<singc::ir::LegReading>& legs, const std::string& text) {
  for (const auto& leg : legs)
    if (leg.line.find(text) != std::string::npos) return true;
  return false;
}

/// A random pose of the platform with the mechanism's variables at it, and each leg's vector
/// d_i = B_i - a_i and arm R b_i from the platform's origin, computed here.
struct Pose {
  Values q;
  GiNaC::exmap at;
  Eigen::Vector3d d[6], arm[6];
};

Pose random_pose(const singc::ir::Mechanism& m, std::mt19937& rng) {
  Pose pose{random_pose(rng), {}, {}, {}};
  const Values& q = pose.q;
  pose.at = singc::testing::at_quantities(m, q);
  const Eigen::Vector3d p(q.at("x"), q.at("y"), q.at("z"));
  const Eigen::Matrix3d R = rotation_zyx(q.at("phi"), q.at("theta"), q.at("psi"));
  for (int i = 0; i < 6; ++i) {
    pose.arm[i] = R * kPlatform[i];
    pose.d[i] = p + pose.arm[i] - kBase[i];
  }
  return pose;
}

}  // namespace

TEST_CASE("the Stewart-Gough platform's U-P-S legs are reduced to distances", "[frontend][legs]") {
  const auto m = singc::compile_file(example("stewart_gough_links"));
  std::mt19937 rng(35);

  SECTION("six legs, six distances, the twist and the six slides: no U or S joint is left") {
    CHECK(m.legs.size() == 6);
    for (const auto& leg : m.legs) {
      CHECK(leg.reduced);
      CHECK(leg.line.find("reduced to loop") != std::string::npos);
    }
    CHECK(m.constraints.size() == 6);
    CHECK(m.velocity.columns.size() == 12);
    CHECK(m.velocity.entries.rows() == 6);
    CHECK(m.quantities.size() == 12);  // the pose and P1 ... P6
    CHECK(m.leg_singularities.size() == 6);
    CHECK(m.inequalities.size() == 6);
  }

  SECTION("each constraint is |B_i - a_i|^2 - P_i^2") {
    for (int trial = 0; trial < 5; ++trial) {
      const Pose pose = random_pose(m, rng);
      for (int i = 0; i < 6; ++i) {
        const std::string n = std::to_string(i + 1);
        const auto* c = with_origin(m.constraints, "loop " + n + " distance");
        REQUIRE(c != nullptr);
        const double P = pose.q.at("P" + n);
        const double expected = pose.d[i].squaredNorm() - P * P;
        CHECK(value(c->polynomial, pose.at) == Approx(expected).epsilon(1e-12).margin(1e-9));
      }
    }
  }

  SECTION("each row of L is the leg's line against the twist and -P_i on its own input") {
    for (int trial = 0; trial < 5; ++trial) {
      const Pose pose = random_pose(m, rng);
      for (int i = 0; i < 6; ++i) {
        // d . v_B with v_B = v + w x (B - p): w . ((B - p) x d) + v . d.
        Eigen::Matrix<double, 12, 1> expected = Eigen::Matrix<double, 12, 1>::Zero();
        expected.head<3>() = pose.arm[i].cross(pose.d[i]);
        expected.segment<3>(3) = pose.d[i];
        expected[6 + i] = -pose.q.at("P" + std::to_string(i + 1));
        for (int c = 0; c < 12; ++c)
          CHECK(value(m.velocity.entries(i, c), pose.at) ==
                Approx(expected[c]).epsilon(1e-12).margin(1e-9));
      }
    }
  }

  SECTION("a U's tilt range of [0, 90] deg keeps the leg pointing up: d_z >= 0") {
    for (int trial = 0; trial < 5; ++trial) {
      const Pose pose = random_pose(m, rng);
      for (int i = 0; i < 6; ++i) {
        const auto* c = with_origin(m.inequalities, "loop " + std::to_string(i + 1) + " direction");
        REQUIRE(c != nullptr);
        CHECK(value(c->polynomial, pose.at) == Approx(pose.d[i].z()).epsilon(1e-12).margin(1e-9));
      }
    }
  }

  SECTION("a leg is singular on its own exactly where it is vertical, along its U's fixed axis") {
    const Values q = random_pose(rng);
    const Eigen::Matrix3d R = rotation_zyx(q.at("phi"), q.at("theta"), q.at("psi"));
    for (int i = 0; i < 6; ++i) {
      INFO("leg " << i + 1);
      Values above = q;  // the platform moved so that B_i is above a_i
      const Eigen::Vector3d p = kBase[i] - R * kPlatform[i];
      above["x"] = p.x();
      above["y"] = p.y();
      const auto& lock = m.leg_singularities[std::size_t(i)];
      REQUIRE(!lock.polynomials.empty());
      double at_lock = 0, away = 0;
      for (const auto& g : lock.polynomials) {
        at_lock = std::max(at_lock, std::abs(value(g, singc::testing::at_quantities(m, above))));
        away = std::max(away, std::abs(value(g, singc::testing::at_quantities(m, q))));
      }
      CHECK(at_lock < 1e-9);
      CHECK(away > 1e-3);
    }
  }

  SECTION("fixing a U angle of a reduced leg points to --legs full") {
    try {
      singc::compile_file(example("stewart_gough_links"), {{"U1.1", 0.1}});
      FAIL("no error");
    } catch (const singc::FixError& e) {
      CHECK(std::string(e.what()).find("singc --legs full keeps them") != std::string::npos);
    }
  }

  SECTION("each lock is a system of the C-space alone, an alternative of the sets it is in") {
    const auto system = [&m](const std::string& name) -> const singc::ir::QuadraticSystem* {
      for (const auto& s : m.systems)
        if (s.name == name) return &s;
      return nullptr;
    };
    const std::vector<std::string> locks = {"lock1", "lock2", "lock3", "lock4", "lock5", "lock6"};
    for (const std::string& name : locks) {
      INFO(name);
      const auto* lock = system(name);
      REQUIRE(lock != nullptr);
      CHECK(lock->alternatives.empty());
      for (const auto& v : lock->variables) CHECK(v.kind != singc::VariableKind::unit);
    }
    for (const char* set : {"forward", "inverse", "RPM", "II", "IO"}) {
      INFO(set);
      REQUIRE(system(set) != nullptr);
      CHECK(system(set)->alternatives == locks);
    }
    for (const char* set : {"RI", "RO", "IIM"}) CHECK(system(set)->alternatives.empty());
  }

  SECTION("no workspace: a leg's range is no joint limit, and --legs full has it") {
    for (const auto& s : m.systems) CHECK(s.name != "workspace");
    CHECK(m.absent_workspace.find("--legs full") != std::string::npos);
    const auto full = singc::compile_file(example("stewart_gough_links"), {},
                                          singc::LinkFrames::composed, singc::LegForm::full);
    CHECK(full.absent_workspace.empty());
    CHECK(std::any_of(full.systems.begin(), full.systems.end(),
                      [](const auto& s) { return s.name == "workspace"; }));
  }

  SECTION("--legs full keeps every joint: the paper's 42 columns") {
    const auto full = singc::compile_file(example("stewart_gough_links"), {},
                                          singc::LinkFrames::composed, singc::LegForm::full);
    CHECK(full.velocity.columns.size() == 42);
    CHECK(full.leg_singularities.empty());
    CHECK(full.inequalities.empty());
    CHECK(any_line_has(full.legs, "kept as written, by --legs full"));
  }
}

TEST_CASE("a leg that fixes more than a distance keeps its joints, and says why",
          "[frontend][legs]") {
  const std::string text = example_text("stewart_gough_links");
  const std::string u1 =
      "universal U1: base.A1, lower1.U about (0, 0, 1), (10, 1, 0) in [0deg, 90deg]";

  SECTION("a U whose axes are not perpendicular") {
    const auto m = singc::compile_mechanism(
        with_line(text, u1,
                  "universal U1: base.A1, lower1.U about (0, 0, 1), (10, 1, 1) in [0deg, 90deg]"),
        "skew.sym");
    CHECK(any_line_has(m.legs,
                       "joints U1, P1, S1 (U-P-S leg of lower1, upper1): kept as "
                       "written, since its U's axes are not perpendicular"));
    CHECK(m.leg_singularities.size() == 5);
    CHECK(m.velocity.columns.size() == 12 + 5);  // and U1's two rates and S1's three
  }

  SECTION("a U whose first angle is limited") {
    const auto m = singc::compile_mechanism(
        with_line(text, u1,
                  "universal U1: base.A1, lower1.U about (0, 0, 1) in [-90deg, 90deg], (10, 1, 0) "
                  "in [0deg, 90deg]"),
        "limited.sym");
    CHECK(any_line_has(m.legs, "kept as written, since its U's first angle is limited"));
  }

  SECTION("an S at the base: an S-P-S leg, a distance with no lock and no range") {
    const auto m =
        singc::compile_mechanism(with_line(text, u1, "spherical U1: base.A1, lower1.U"), "sps.sym");
    CHECK(any_line_has(m.legs, "the S-P-S leg lower1, upper1 (joints U1, P1, S1): reduced"));
    CHECK(m.leg_singularities.size() == 5);
    CHECK(m.inequalities.size() == 5);
    CHECK(m.velocity.columns.size() == 12);
  }
}
