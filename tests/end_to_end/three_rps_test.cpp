// The 3-RPS platform of examples/three_rps.sym in the slice P2 = 2, P3 = 2.5 (the C-space is a
// curve, its forward singularities isolated), against a condition derived here: with the leg
// lengths d_i locked, the platform's pose (p, R) satisfies six equations, each leg in the plane
// of its revolute joint, (p + R b_i - a_i) . u_i = 0, and of its length,
// |p + R b_i - a_i|^2 = d_i^2. The platform can move with the legs locked where their Jacobian
// in the pose is singular: the forward singularities. Points of it are found by Newton's
// method on the six equations and that Jacobian's determinant, over the pose and d_1. With
// the centre's velocity locked the platform can only turn, and each leg's plane equation then
// reads (omega x R b_i) . u_i = 0: it turns (an inverse singularity) where the three vectors
// R b_i x u_i are dependent, which happens nowhere on this curve.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "run_solver.hpp"

namespace {

using singc::testing::angle_in;
using singc::testing::ResultBox;
using singc::testing::value_in;
using Vector7 = Eigen::Matrix<double, 7, 1>;  // x, y, z, phi, theta, psi, d1

struct ThreeRps {
  Eigen::Vector3d a[3], b[3], u[3];
  double d2 = 2, d3 = 2.5;
  ThreeRps() {
    for (int i = 0; i < 3; ++i) {
      const double t = M_PI / 2 + 2 * M_PI * i / 3;
      a[i] = 2 * Eigen::Vector3d(std::cos(t), std::sin(t), 0);
      b[i] = Eigen::Vector3d(std::cos(t), std::sin(t), 0);
      u[i] = Eigen::Vector3d(-std::sin(t), std::cos(t), 0);
    }
  }
  static Eigen::Matrix3d rotation(double phi, double theta, double psi) {
    return (Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
  Eigen::Vector3d leg(const Vector7& v, int i) const {
    return v.head<3>() + rotation(v[3], v[4], v[5]) * b[i] - a[i];
  }
  Eigen::Matrix<double, 6, 1> closure(const Vector7& v) const {
    const double d[3] = {v[6], d2, d3};
    Eigen::Matrix<double, 6, 1> g;
    for (int i = 0; i < 3; ++i) {
      g[2 * i] = leg(v, i).dot(u[i]);
      g[2 * i + 1] = leg(v, i).squaredNorm() - d[i] * d[i];
    }
    return g;
  }
  /// The closure's Jacobian in the pose (central differences).
  Eigen::Matrix<double, 6, 6> pose_jacobian(const Vector7& v) const {
    Eigen::Matrix<double, 6, 6> j;
    for (int k = 0; k < 6; ++k) {
      Vector7 step = Vector7::Zero();
      step[k] = 1e-6;
      j.col(k) = (closure(v + step) - closure(v - step)) / 2e-6;
    }
    return j;
  }
  Vector7 conditions(const Vector7& v) const {
    Vector7 out;
    out << closure(v), pose_jacobian(v).determinant();
    return out;
  }
  /// Inside the example's ranges, every leg pointing upwards.
  bool admissible(const Vector7& v) const {
    if (std::abs(v[0]) > 3 || std::abs(v[1]) > 3 || v[2] < 0.2 || v[2] > 5) return false;
    for (int k = 3; k < 6; ++k)
      if (std::abs(v[k]) > M_PI / 2) return false;
    for (int i = 0; i < 3; ++i)
      if (leg(v, i).z() <= 0) return false;
    return v[6] >= 0.2 && v[6] <= 6;
  }
};

std::vector<Vector7> forward_singularities() {
  const ThreeRps m;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Vector7> out;
  for (int start = 0; start < 400; ++start) {
    Vector7 v;
    v << 0.5 * unit(rng), 0.5 * unit(rng), 2.5 + 2 * unit(rng), 0.6 * unit(rng), 0.6 * unit(rng),
        0.6 * unit(rng), 2.5 + 2 * unit(rng);
    for (int step = 0; step < 40; ++step) {
      Eigen::Matrix<double, 7, 7> j;
      for (int k = 0; k < 7; ++k) {
        Vector7 h = Vector7::Zero();
        h[k] = 1e-5;
        j.col(k) = (m.conditions(v + h) - m.conditions(v - h)) / 2e-5;
      }
      v -= j.colPivHouseholderQr().solve(m.conditions(v));
    }
    if (!v.allFinite() || m.conditions(v).norm() > 1e-8 || !m.admissible(v)) continue;
    bool seen = false;
    for (const auto& p : out) seen = seen || (p - v).norm() < 1e-5;
    if (!seen) out.push_back(v);
  }
  return out;
}

/// Points of the curve: Newton's method on the closure over the pose, for d1 on a grid.
std::vector<Vector7> curve_points() {
  const ThreeRps m;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Vector7> out;
  for (int k = 0; k <= 58; ++k)
    for (int start = 0; start < 6; ++start) {
      Vector7 v;
      v << 0.5 * unit(rng), 0.5 * unit(rng), 2.5 + 2 * unit(rng), 0.6 * unit(rng), 0.6 * unit(rng),
          0.6 * unit(rng), 0.2 + 0.1 * k;
      for (int step = 0; step < 40; ++step)
        v.head<6>() -= m.pose_jacobian(v).colPivHouseholderQr().solve(m.closure(v));
      if (v.allFinite() && m.closure(v).norm() < 1e-9 && m.admissible(v)) out.push_back(v);
    }
  return out;
}

bool contains(const ResultBox& b, const Vector7& v, double m) {
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (!value_in(v[k], b.sides.at(names[k]), m)) return false;
  const char* angles[] = {"phi", "theta", "psi"};
  for (int k = 0; k < 3; ++k)
    if (!angle_in(v[3 + k], b.sides.at(angles[k]), m)) return false;
  return value_in(v[6], b.sides.at("P1"), m);
}

}  // namespace

TEST_CASE("the 3-RPS's forward singularities are where the locked legs let the platform move",
          "[end_to_end][three_rps]") {
  const std::vector<Vector7> points = forward_singularities();
  REQUIRE(!points.empty());
  const auto run =
      singc::testing::run_solver(SINGC_THREE_RPS_SLICE_SOLVER, "forward --sigma 0.05", "three_rps");
  REQUIRE(run.exit_code == 0);
  for (const Vector7& v : points) {
    bool found = false;
    for (const ResultBox& b : run.boxes) found = found || contains(b, v, 1e-6);
    CHECK(found);
  }
  for (const ResultBox& b : run.boxes) {
    bool near = false;
    for (const Vector7& v : points) near = near || contains(b, v, 0.05);
    CHECK(near);
  }
}

TEST_CASE("the 3-RPS slice has no inverse singularity", "[end_to_end][three_rps]") {
  const ThreeRps m;
  const std::vector<Vector7> points = curve_points();
  REQUIRE(points.size() > 50);
  double smallest = 1e9;
  for (const Vector7& v : points) {
    const Eigen::Matrix3d R = ThreeRps::rotation(v[3], v[4], v[5]);
    Eigen::Matrix3d turns;
    for (int i = 0; i < 3; ++i) turns.row(i) = (R * m.b[i]).cross(m.u[i]).transpose();
    smallest = std::min(smallest, std::abs(turns.determinant()));
  }
  CHECK(smallest > 0.01);
  for (const char* set : {"inverse", "RI", "IO"}) {
    const auto run =
        singc::testing::run_solver(SINGC_THREE_RPS_SLICE_SOLVER, std::string(set) + " --sigma 0.02",
                                   std::string("three_rps_") + set);
    CHECK(run.exit_code == 0);
    CHECK(run.boxes.empty());
  }
}
