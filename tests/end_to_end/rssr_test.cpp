// The spatial RSSR of examples/rssr.sym, end to end, against its singularity conditions
// derived here: with f(A, R) = |C(R) - B(A)|^2 - l^2 the coupler's closure, the crank's rate A'
// and the rocker's R' satisfy f_A A' + f_R R' = 0 on the C-space f = 0. So the forward
// singularities (R' free with A' locked) are f = f_R = 0 and the inverse ones f = f_A = 0;
// both are isolated configurations, found here by Newton's method from a grid of starts.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>

#include "run_solver.hpp"

namespace {

using singc::testing::angle_in;
using singc::testing::ResultBox;

struct Rssr {
  double r = 1, s = 2, h = 3, e = 1;
  Eigen::Vector3d B(double A) const { return {r * std::cos(A), r * std::sin(A), 0}; }
  Eigen::Vector3d C(double R) const { return {0, h + s * std::cos(R), e + s * std::sin(R)}; }
  double f(double A, double R) const {
    const double l2 = r * r + (h + s) * (h + s) + e * e;  // the coupler, at home
    return (C(R) - B(A)).squaredNorm() - l2;
  }
};

/// Solutions of f = 0 and the derivative of f along `along` (0: A, 1: R) = 0.
std::vector<Eigen::Vector2d> singular(int along) {
  const Rssr m;
  auto F = [&](const Eigen::Vector2d& q) {
    const double h = 1e-6;
    Eigen::Vector2d dq = Eigen::Vector2d::Zero();
    dq[along] = h;
    return Eigen::Vector2d(
        m.f(q[0], q[1]),
        (m.f(q[0] + dq[0], q[1] + dq[1]) - m.f(q[0] - dq[0], q[1] - dq[1])) / (2 * h));
  };
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j) {
      Eigen::Vector2d q(-M_PI + 2 * M_PI * i / 24, -M_PI + 2 * M_PI * j / 24);
      for (int step = 0; step < 50; ++step) {
        Eigen::Matrix2d J;
        for (int k = 0; k < 2; ++k) {
          Eigen::Vector2d d = Eigen::Vector2d::Zero();
          d[k] = 1e-5;
          J.col(k) = (F(q + d) - F(q - d)) / 2e-5;
        }
        q -= J.colPivHouseholderQr().solve(F(q));
      }
      if (F(q).norm() > 1e-8) continue;
      for (double& t : q) t = std::remainder(t, 2 * M_PI);
      bool seen = false;
      for (const auto& p : out) seen = seen || (p - q).norm() < 1e-6;
      if (!seen) out.push_back(q);
    }
  return out;
}

bool in_some_box(const std::vector<ResultBox>& boxes, const Eigen::Vector2d& q, double m) {
  for (const ResultBox& b : boxes)
    if (angle_in(q[0], b.sides.at("A"), m) && angle_in(q[1], b.sides.at("R"), m)) return true;
  return false;
}

bool near_one_of(const ResultBox& b, const std::vector<Eigen::Vector2d>& points, double m) {
  for (const auto& q : points)
    if (angle_in(q[0], b.sides.at("A"), m) && angle_in(q[1], b.sides.at("R"), m)) return true;
  return false;
}

}  // namespace

TEST_CASE("the RSSR's singularities are where its closure stops fixing one of the rates",
          "[end_to_end][rssr]") {
  const std::string solver = SINGC_RSSR_SOLVER;
  const std::vector<Eigen::Vector2d> forward = singular(1), inverse = singular(0);
  REQUIRE(forward.size() == 2);
  REQUIRE(inverse.size() == 2);

  for (const auto& [set, points] : {std::pair{"forward", forward}, std::pair{"inverse", inverse}}) {
    INFO(set);
    const auto run = singc::testing::run_solver(solver, std::string(set) + " --sigma 0.01",
                                                std::string("rssr_") + set);
    REQUIRE(run.exit_code == 0);
    for (const auto& q : points) CHECK(in_some_box(run.boxes, q, 1e-6));
    for (const ResultBox& b : run.boxes) CHECK(near_one_of(b, points, 1e-6));
  }

  SECTION("all labels them RO and II (forward) or RI and IO (inverse); no RPM, no IIM") {
    const auto all = singc::testing::run_solver(solver, "all --sigma 0.01", "rssr_all");
    REQUIRE(all.exit_code == 0);
    REQUIRE(all.boxes.size() == 4);
    for (const ResultBox& b : all.boxes) {
      const bool is_forward = near_one_of(b, forward, 1e-6);
      CHECK(is_forward != near_one_of(b, inverse, 1e-6));
      CHECK(b.types == (is_forward ? "forward;RO;II" : "inverse;RI;IO"));
    }
  }
}
