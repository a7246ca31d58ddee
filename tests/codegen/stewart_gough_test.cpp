// The Stewart-Gough platform (examples/stewart_gough.sym, constant-orientation slice) against
// an independent computation of its legs' Plücker lines with Eigen: the generated solver's J
// agrees with it at random poses, and the points where its determinant vanishes, found by
// Newton's method, lie in boxes of a coarse run.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include <singc/frontend.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include "stewart_gough_model.hpp"

namespace {

constexpr double kDegree = M_PI / 180;

/// The example's geometry, written again here: base points a_i, platform points b_i.
const Eigen::Vector3d kBase[6] = {{10, 1, 0},  {-4, 9, 0},       {-6, 8, 0.5},
                                  {-5, -9, 0}, {-3, -9.5, -0.5}, {9, -3, 0}};
const Eigen::Vector3d kPlatform[6] = {{5, 3, 0},      {3, 5, 0.5}, {-6, 1, 0},
                                      {-5, -2, -0.5}, {2, -6, 0},  {4, -4, 0}};

struct Pose {
  Eigen::Vector3d p;
  double phi, theta, psi;
};

Eigen::Matrix3d rotation(const Pose& pose) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(pose.phi, Eigen::Vector3d::UnitZ()) *
          AngleAxisd(pose.theta, Eigen::Vector3d::UnitY()) *
          AngleAxisd(pose.psi, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Row i: the unit Plücker line of leg i, its direction n and its moment B x n about the
/// origin, taken at the platform point B (the .sym file takes it at the base point).
Eigen::Matrix<double, 6, 6> plucker_lines(const Pose& pose) {
  Eigen::Matrix<double, 6, 6> lines;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d B = pose.p + rotation(pose) * kPlatform[i];
    const Eigen::Vector3d n = (B - kBase[i]).normalized();
    lines.row(i) << n.transpose(), B.cross(n).transpose();
  }
  return lines;
}

/// det over the product of the rows' norms (Hadamard's ratio, in [-1, 1]): the same zero set,
/// on a scale that does not grow with the moments' size far from the origin.
double normalized_det(const Eigen::Matrix<double, 6, 6>& lines) {
  return lines.determinant() / lines.rowwise().norm().prod();
}

double leg_length(const Pose& pose, int i) {
  return (pose.p + rotation(pose) * kPlatform[i] - kBase[i]).norm();
}

/// The solver's J system (the slice's only set), with the fixed angles as its parameters.
singc::QuadraticSystem j_system(const Pose& pose) {
  const singc::Model& model = stewart_gough_mechanism::model();
  REQUIRE(model.system_count == 1);
  REQUIRE(std::string(model.parameter_names[0]) == "phi");
  singc::Binding binding;
  binding.parameters = {pose.phi, pose.theta, pose.psi};
  return singc::bind(model, model.systems[0], binding);
}

/// J x as the generated evaluation computes it: the residuals of the rows "row i of J x = 0"
/// at (p, x), with every square and product variable set to its definition.
Eigen::Matrix<double, 6, 1> generated_j_times(const singc::QuadraticSystem& s,
                                              const Eigen::Vector3d& p,
                                              const Eigen::Matrix<double, 6, 1>& x) {
  std::vector<double> point(s.variables.size(), 0.0);
  for (int k = 0; k < 3; ++k) point[k] = p[k];
  for (int j = 0; j < 6; ++j) point[3 + j] = x[j];
  for (const singc::Square& d : s.squares) point[d.y] = point[d.x] * point[d.x];
  for (const singc::Product& d : s.products) point[d.z] = point[d.x] * point[d.y];
  std::vector<double> r(s.kernels->residual_count());
  s.kernels->evaluate(point.data(), s.parameters.data(), r.data());
  Eigen::Matrix<double, 6, 1> out;
  for (int i = 0; i < 6; ++i) out[i] = r[i];
  return out;
}

}  // namespace

TEST_CASE("Stewart-Gough: the generated J is the legs' Plücker lines", "[codegen][spatial]") {
  const auto m = singc::compile_file(std::string(SINGC_EXAMPLES_DIR) + "/stewart_gough.sym",
                                     {{"phi", 0}, {"theta", 0}, {"psi", 0}});
  REQUIRE(m.systems.size() == 1);
  for (int i = 0; i < 6; ++i)
    REQUIRE(m.systems[0].equations[i].origin.rfind("row " + std::to_string(i + 1) + " of J", 0) ==
            0);
  REQUIRE(m.systems[0].variables[0].name == "x");
  REQUIRE(m.systems[0].variables[3].name == "J.x1");

  std::mt19937 rng(11);
  // Poses over the base, where the legs are far from parallel (far away they all point at
  // the platform and the lines are nearly dependent).
  std::uniform_real_distribution<double> across(-20, 20), above(5, 30),
      angle(-90 * kDegree, 90 * kDegree);
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Pose pose{{across(rng), across(rng), above(rng)}, angle(rng), angle(rng), angle(rng)};
    const auto lines = plucker_lines(pose);
    // Away from the set: the unit lines are far from dependent.
    if (std::abs(normalized_det(lines)) < 1e-4) continue;
    ++checked;
    const singc::QuadraticSystem s = j_system(pose);
    for (int j = 0; j < 6; ++j) {
      const Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Unit(j);
      const Eigen::Matrix<double, 6, 1> column = generated_j_times(s, pose.p, e);
      // The .sym file's row i is the unit line times the leg's length.
      for (int i = 0; i < 6; ++i)
        CHECK(column[i] == Approx(leg_length(pose, i) * lines(i, j)).margin(1e-9));
    }
  }
  CHECK(checked >= 20);
}

TEST_CASE("Stewart-Gough: sampled points of det J = 0 lie in the boxes of a coarse run",
          "[codegen][spatial]") {
  const Pose orientation{{0, 0, 0}, 2 * kDegree, 30 * kDegree, 87 * kDegree};
  auto det = [&](const Eigen::Vector3d& p) {
    Pose pose = orientation;
    pose.p = p;
    return normalized_det(plucker_lines(pose));
  };
  // Newton's minimum-norm steps on the one equation det = 0, from random positions.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> position(-100, 100);
  std::vector<Eigen::Vector3d> points;
  for (int trial = 0; trial < 200 && points.size() < 30; ++trial) {
    Eigen::Vector3d p(position(rng), position(rng), position(rng));
    for (int step = 0; step < 60 && std::abs(det(p)) > 1e-13; ++step) {
      Eigen::Vector3d gradient;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d h = 1e-6 * Eigen::Vector3d::Unit(k);
        gradient[k] = (det(p + h) - det(p - h)) / 2e-6;
      }
      p -= det(p) / gradient.squaredNorm() * gradient;
    }
    if (std::abs(det(p)) < 1e-12 && p.cwiseAbs().maxCoeff() < 100) points.push_back(p);
  }
  REQUIRE(points.size() >= 20);

  singc::SolverOptions options;
  options.sigma = 20;
  std::vector<singc::Box> boxes;
  singc::solve(j_system(orientation), options, [&](const singc::Box& b) { boxes.push_back(b); });
  for (const Eigen::Vector3d& p : points) {
    bool covered = false;
    for (const auto& b : boxes) {
      bool inside = true;
      for (int k = 0; k < 3; ++k)
        inside = inside && p[k] >= b[k].lo - 1e-7 && p[k] <= b[k].hi + 1e-7;
      covered = covered || inside;
    }
    INFO("p = " << p.transpose());
    CHECK(covered);
  }
}
