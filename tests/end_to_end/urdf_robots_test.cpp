// Real robots' URDF files (tests/frontend/urdf/robots/), compiled into solvers and run: the
// Kinova Jaco 2's inverse set in a slice of its off-centre joints 2 and 3 against det J of the
// file's forward kinematics, read here independently (urdf_kinematics.hpp); the Franka Panda to
// its flange past its hand's mimic fingers; a 2R arm whose names are not identifiers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "run_solver.hpp"
#include "urdf_kinematics.hpp"
#include "zeros.hpp"

namespace {

using singc::testing::angle_in;
using singc::testing::ResultBox;

const std::string kJaco =
    std::string(SINGC_TESTS_DIR) + "/frontend/urdf/robots/kinova_j2n6s300.urdf";
const std::string kJoint = "j2n6s300_joint_";

/// det J of the Jaco 2's tip twist in the solver's slice (joints 1, 4, 5, 6 fixed as the
/// solver was compiled), from the file by central differences.
class JacoSlice {
 public:
  JacoSlice() : chain_(singc::testing::urdf::chain(kJaco, "", "j2n6s300_end_effector")) {}

  double det(double q2, double q3) const {
    const std::map<std::string, double> q = {{kJoint + "1", 0},   {kJoint + "2", q2},
                                             {kJoint + "3", q3},  {kJoint + "4", 0.5},
                                             {kJoint + "5", 1.2}, {kJoint + "6", 0.3}};
    std::vector<std::string> names;
    for (int k = 1; k <= 6; ++k) names.push_back(kJoint + std::to_string(k));
    return singc::testing::urdf::twist_jacobian(chain_, q, names).determinant();
  }

  /// Whether det J takes both signs on the box grown by `margin`.
  bool changes_sign(const ResultBox& b, double margin) const {
    return singc::testing::takes_both_signs([this](double q2, double q3) { return det(q2, q3); },
                                            b.sides.at(kJoint + "2"), b.sides.at(kJoint + "3"),
                                            margin);
  }

 private:
  std::vector<singc::testing::urdf::Joint> chain_;
};

}  // namespace

TEST_CASE("the Jaco 2's inverse set in a slice is where det J of its file vanishes",
          "[end_to_end][urdf]") {
  // Joint 2 turns in [0.820304748437, 5.46288055874], joint 3 in [0.331612557879, 5.9515727493],
  // both ranges off centre; the file turns frames by pi written 3.14159265359.
  const auto inverse =
      singc::testing::run_solver(SINGC_JACO2_SLICE_SOLVER, "inverse --sigma 0.02", "jaco2_inverse");
  REQUIRE(inverse.exit_code == 0);
  REQUIRE(inverse.boxes.size() > 50);
  const JacoSlice slice;

  SECTION("every zero of det J on a line of the slice lies in an inverse box") {
    int checked = 0;
    for (int k = 0; k < 24; ++k) {
      const double q2 = 0.8203 + (k + 0.5) * (5.4628 - 0.8203) / 24;
      for (const double q3 : singc::testing::zeros([&](double q) { return slice.det(q2, q); },
                                                   0.3317, 5.9515, 3000)) {
        INFO("joint 2 at " << q2 << ", joint 3 at " << q3);
        CHECK(std::any_of(inverse.boxes.begin(), inverse.boxes.end(), [&](const ResultBox& b) {
          return angle_in(q2, b.sides.at(kJoint + "2"), 1e-6) &&
                 angle_in(q3, b.sides.at(kJoint + "3"), 1e-6);
        }));
        ++checked;
      }
    }
    CHECK(checked >= 24);
  }

  SECTION("det J changes sign near every inverse box, inside the joints' limits") {
    // Within sigma of all but a few boxes, and of every box within 2 sigma: along the fold
    // near (3.1, 3.02), where det J stays below 1e-4 (its largest values are about 0.04) over a
    // strip, boxes of width sigma that the relaxations cannot refute lie up to 2 sigma off.
    std::size_t within_sigma = 0;
    for (const ResultBox& b : inverse.boxes) {
      within_sigma += slice.changes_sign(b, 0.02);
      CHECK(slice.changes_sign(b, 0.04));
      const double q2 = singc::testing::middle(b, kJoint + "2");
      CHECK((q2 > 0.82 - 0.02 || q2 < 5.4629 - 2 * M_PI + 0.02));  // outside (-0.82, 0.82)
    }
    CHECK(within_sigma >= inverse.boxes.size() * 99 / 100);
  }
}

TEST_CASE("the Franka Panda compiles to its flange past its hand's mimic fingers",
          "[end_to_end][urdf]") {
  // Seven joints, six outputs: a redundant arm, whose solver has cspace and workspace.
  const auto run = singc::testing::run_solver(SINGC_PANDA_FLANGE_SOLVER,
                                              "cspace --sigma 1 --max-boxes 20", "panda_cspace");
  CHECK(run.exit_code == 3);  // stopped at --max-boxes, as asked
  std::vector<std::string> expected;
  for (int k = 1; k <= 7; ++k)
    for (const char* side : {".lo", ".hi"})
      expected.push_back("panda_joint" + std::to_string(k) + side);
  expected.insert(expected.begin(), "types");
  CHECK(run.columns == expected);
}

TEST_CASE("a robot whose names are not identifiers gives a solver with identifier columns",
          "[end_to_end][urdf]") {
  const auto inverse = singc::testing::run_solver(SINGC_ODD_NAMES_2R_SOLVER, "inverse --sigma 0.01",
                                                  "odd_names_inverse");
  REQUIRE(inverse.exit_code == 0);
  CHECK(inverse.columns == std::vector<std::string>{"types", "shoulder_pitch__A_.lo",
                                                    "shoulder_pitch__A_.hi", "Ellbogen____.lo",
                                                    "Ellbogen____.hi"});
  REQUIRE(!inverse.boxes.empty());
  for (const ResultBox& b : inverse.boxes) {
    // det J = 0.8 sin(elbow): stretched or folded.
    const auto elbow = b.sides.at("Ellbogen____");
    CHECK((angle_in(0, elbow, 0.01) || angle_in(M_PI, elbow, 0.01)));
  }
}
