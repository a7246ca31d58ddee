// The set `cusp`: built for 3R positioning arms only, the first joint held at 0, and its rows
// zero at a cusp configuration of Wenger's 3R found here (Newton's method on det J and on its
// derivative along the kernel, with the Jacobian from the joints' axes at home).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "ir_helpers.hpp"

namespace {

std::string mechanism(const std::string& name) {
  return std::string(SINGC_TESTS_DIR) + "/../end_to_end/mechanisms/" + name + ".sym";
}

const singc::ir::QuadraticSystem* find(const singc::ir::Mechanism& m, const std::string& name) {
  for (const auto& s : m.systems)
    if (s.name == name) return &s;
  return nullptr;
}

/// Wenger's 3R (wenger_3r.sym): each joint's axis and a point of it at home, and the tip.
struct Wenger {
  std::array<Eigen::Vector3d, 3> axes{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0),
                                      Eigen::Vector3d(0, 0, 1)};
  std::array<Eigen::Vector3d, 3> points{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                        Eigen::Vector3d(3, 1, 0)};
  Eigen::Vector3d tip_at_home{4.5, 1, 0};

  /// The tip and the Jacobian of its position at the joint angles q (product of turns).
  std::pair<Eigen::Vector3d, Eigen::Matrix3d> at(const Eigen::Vector3d& q) const {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    std::array<Eigen::Vector3d, 3> axis, point;
    for (int k = 0; k < 3; ++k) {
      axis[k] = motion.linear() * axes[k];
      point[k] = motion * points[k];
      const Eigen::Isometry3d turn = Eigen::Translation3d(points[k]) *
                                     Eigen::AngleAxisd(q[k], axes[k]) *
                                     Eigen::Translation3d(-points[k]);
      motion = motion * turn;
    }
    const Eigen::Vector3d tip = motion * tip_at_home;
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) J.col(k) = axis[k].cross(tip - point[k]);
    return {tip, J};
  }
};

/// A unit right kernel vector of a rank-2 J and a unit left one (the last singular vectors).
std::pair<Eigen::Vector3d, Eigen::Vector3d> kernels(const Eigen::Matrix3d& J) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return {svd.matrixV().col(2), svd.matrixU().col(2)};
}

/// The configuration variables, x, u and d at q (x, u signed to meet the sign rows), by name.
std::map<std::string, double> cusp_point(const Wenger& arm, const Eigen::Vector3d& q) {
  const auto [tip, J] = arm.at(q);
  auto [x, u] = kernels(J);
  if (x[0] + x[1] / 11 + x[2] / 13 < 0) x = -x;
  if (u[0] + u[1] / 11 + u[2] / 13 < 0) u = -u;
  // d = (d/dt L_O) x along the motion x, by central differences: L_O is -J, since L's rows
  // read E' - J q' = 0.
  constexpr double h = 1e-6;
  const Eigen::Vector3d d = -(arm.at(q + h * x).second - arm.at(q - h * x).second) / (2 * h) * x;
  std::map<std::string, double> values;
  for (int k = 0; k < 3; ++k) {
    const std::string n = std::to_string(k + 1);
    values["q" + n] = q[k];
    values["q" + n + "'"] = x[k];
    values["u" + n] = u[k];
    values["d" + n] = d[k];
  }
  values["E.x"] = tip.x();
  values["E.y"] = tip.y();
  values["E.z"] = tip.z();
  return values;
}

}  // namespace

TEST_CASE("the set cusp is built for 3R positioning arms only", "[frontend][cusp]") {
  SECTION("Wenger's 3R has it, last, with its first joint held at 0") {
    const auto m = singc::compile_file(mechanism("wenger_3r"));
    REQUIRE(m.systems.back().name == "cusp");
    const auto& rows = m.systems.back().equations;
    CHECK(std::count_if(rows.begin(), rows.end(), [](const singc::ir::LinearRow& r) {
            return r.origin.find("q1 = 0") == 0;
          }) == 2);
    const auto& inequalities = m.systems.back().inequalities;
    CHECK(std::any_of(inequalities.begin(), inequalities.end(), [](const auto& r) {
      return r.origin.find("||x without q1'||^2 >= epsilon") == 0;
    }));
  }
  SECTION("a planar 2R arm, a slice and a mechanism with passive joints have none") {
    CHECK(find(singc::compile_file(singc::testing::example("arm2R")), "cusp") == nullptr);
    CHECK(find(singc::compile_file(singc::testing::example("four_bar")), "cusp") == nullptr);
    singc::Fix q2;
    q2.quantity = "q2";
    q2.value = 0.5;
    CHECK(find(singc::compile_file(mechanism("wenger_3r"), {q2}), "cusp") == nullptr);
  }
  SECTION("a matrix may not take its name") {
    CHECK_THROWS_WITH(
        singc::compile_mechanism("mechanism m\ncoordinate x, y in [-2, 2]\n"
                                 "matrix cusp = rows((x, 1), (1, y))\nsingular cusp\n",
                                 "m.sym"),
        Catch::Contains("'cusp' is the name of a built-in set"));
  }
}

TEST_CASE("the rows of the set cusp vanish at a cusp configuration of Wenger's 3R",
          "[frontend][cusp]") {
  const Wenger arm;
  // Newton's method on (det J, det J's derivative along the kernel) at q1 = 0, from near the
  // cusp at q2 = -1.37, q3 = -3.0.
  const auto residual = [&arm](const Eigen::Vector2d& q23) {
    const Eigen::Vector3d q(0, q23[0], q23[1]);
    const Eigen::Matrix3d J = arm.at(q).second;
    const Eigen::Vector3d x = kernels(J).first;
    constexpr double h = 1e-5;
    return Eigen::Vector2d(J.determinant(), (arm.at(q + h * x).second.determinant() -
                                             arm.at(q - h * x).second.determinant()) /
                                                (2 * h));
  };
  Eigen::Vector2d q23(-1.4, -3.0);
  for (int step = 0; step < 30; ++step) {
    Eigen::Matrix2d D;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e[k] = 1e-7;
      D.col(k) = (residual(q23 + e) - residual(q23 - e)) / 2e-7;
    }
    q23 -= D.colPivHouseholderQr().solve(residual(q23));
  }
  REQUIRE(residual(q23).norm() < 1e-9);

  const auto m = singc::compile_file(mechanism("wenger_3r"));
  const singc::ir::QuadraticSystem& cusp = m.systems.back();
  const std::map<std::string, double> point = cusp_point(arm, {0, q23[0], q23[1]});
  // Every variable's value: the primary ones from the point, the squares and products from
  // their definitions (in order: each is defined from earlier ones).
  std::vector<double> values(cusp.variables.size(), NAN);
  const GiNaC::exmap at = singc::testing::at_quantities(m, point);
  for (std::size_t i = 0; i < cusp.variables.size(); ++i) {
    const auto& v = cusp.variables[i];
    if (i < m.configuration.size())
      values[i] = singc::testing::value(v.symbol, at);
    else if (point.count(v.name))
      values[i] = point.at(v.name);
  }
  for (int pass = 0; pass < 8; ++pass) {
    for (const auto& s : cusp.squares) values[s.y] = values[s.x] * values[s.x];
    for (const auto& p : cusp.products) values[p.z] = values[p.x] * values[p.y];
  }
  for (const auto& row : cusp.equations) {
    double sum = -singc::testing::value(row.rhs, {});
    for (const auto& t : row.terms)
      sum += singc::testing::value(t.coefficient, {}) * values[t.variable];
    INFO(row.origin);
    CHECK(std::abs(sum) < 1e-6);
  }
  for (const auto& row : cusp.inequalities) {
    double sum = -singc::testing::value(row.rhs.subs(GiNaC::exmap{{m.epsilon, 1e-4}}), {});
    for (const auto& t : row.terms)
      sum += singc::testing::value(t.coefficient, {}) * values[t.variable];
    INFO(row.origin);
    CHECK(sum >= -1e-9);
  }
}
