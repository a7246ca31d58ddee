// The collection of real robots' URDF files (tests/frontend/urdf/robots/, written as xacro
// writes them: see its README) read for every chain its manifest names: each compiles, its
// inputs are the manifest's joints, and its Jacobian is the file's forward kinematics
// differentiated, as the test reads the file itself (urdf_kinematics.hpp).
#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <sstream>

#include "chain_jacobian.hpp"
#include "ir_helpers.hpp"
#include "urdf_kinematics.hpp"

namespace {

/// One line of chains.txt: FILE ROOT TIP OUTPUTS MOVING_JOINTS ("-" for the tree's root and
/// for all six outputs).
struct Chain {
  std::string file, root, tip;
  std::vector<std::string> outputs, joints;
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

std::vector<Chain> manifest() {
  std::ifstream in(std::string(SINGC_TESTS_DIR) + "/urdf/robots/chains.txt");
  std::vector<Chain> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    Chain c;
    std::string outputs, joints;
    words >> c.file >> c.root >> c.tip >> outputs >> joints;
    if (c.root == "-") c.root.clear();
    if (outputs != "-") c.outputs = split(outputs);
    c.joints = split(joints);
    out.push_back(c);
  }
  return out;
}

/// The twist rows singc's outputs are, of wx, wy, wz, vx, vy, vz.
std::vector<int> rows_of(const std::vector<std::string>& outputs) {
  static const std::vector<std::string> parts = {"wx", "wy", "wz", "vx", "vy", "vz"};
  if (outputs.empty()) return {0, 1, 2, 3, 4, 5};
  std::vector<int> out;
  for (const std::string& o : outputs)
    out.push_back(int(std::find(parts.begin(), parts.end(), o) - parts.begin()));
  return out;
}

}  // namespace

TEST_CASE("every chain of the robots' collection compiles and moves as its file says",
          "[frontend][urdf][robots]") {
  const std::vector<Chain> chains = manifest();
  REQUIRE(chains.size() >= 30);
  std::mt19937 rng(11);
  for (const Chain& c : chains) {
    INFO(c.file << " from " << (c.root.empty() ? "its root" : c.root) << " to " << c.tip);
    const std::string path = std::string(SINGC_TESTS_DIR) + "/urdf/robots/" + c.file;
    const auto m = singc::compile_urdf(path, {c.tip, c.root, c.outputs});
    std::vector<std::string> inputs;
    for (int k = 0; k < m.velocity.input_count; ++k)
      inputs.push_back(m.velocity.columns[m.velocity.output_count + k].name);
    std::vector<std::string> expected;
    for (const std::string& j : c.joints) expected.push_back(j + "'");
    CHECK(inputs == expected);
    if (inputs != expected) continue;

    // The outputs are the tip twist's, over the independent joints' rates.
    const auto joints = singc::testing::urdf::chain(path, c.root, c.tip);
    const std::vector<int> rows = rows_of(c.outputs);
    for (int trial = 0; trial < 2; ++trial) {
      std::map<std::string, double> q;
      for (const auto& quantity : m.quantities) {
        const double lo = std::max(singc::testing::value(quantity.lo, {}), -3.0);
        const double hi = std::min(singc::testing::value(quantity.hi, {}), 3.0);
        q[quantity.name] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      const Eigen::MatrixXd derived =
          singc::testing::chain_jacobian(m, singc::testing::at_quantities(m, q));
      const Eigen::MatrixXd file = singc::testing::urdf::twist_jacobian(joints, q, c.joints);
      // The test reads the file's numbers as written; singc reads 1.5708 as pi/2 (a multiple
      // of pi/2 to the digits written, 3.7e-6 off): up to 2e-5 here (Gen3, xArm, the PTU).
      for (std::size_t r = 0; r < rows.size(); ++r) {
        INFO("row " << rows[r] << ", trial " << trial);
        CHECK((derived.row(Eigen::Index(r)) - file.row(rows[r])).norm() < 1e-4);
      }
    }
  }
}
