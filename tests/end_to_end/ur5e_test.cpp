// The UR5e (examples/ur5e.sym) in the slice of docs/results.md: shoulder_pan = 0,
// shoulder_lift = -1, wrist_1 = 0.3, wrist_3 = 0, with elbow and wrist_2 free. A serial arm
// has no forward singularity, no RPM and no IIM; its inverse, RI and IO sets are where its
// Jacobian is singular. Here that Jacobian is computed from the DH table, independently of
// singc, and its zeros (found by bisection along lines of the slice) are checked against the
// boxes both ways.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "run_solver.hpp"
#include "zeros.hpp"

namespace {

using singc::testing::angle_in;
using singc::testing::ResultBox;

/// det J of the UR5e (standard DH), angular over linear velocity of the flange, with
/// shoulder_pan and wrist_3 at 0 (det J does not depend on them).
double det_jacobian(double lift, double elbow, double wrist_1, double wrist_2) {
  const double theta[6] = {0, lift, elbow, wrist_1, wrist_2, 0};
  const double d[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
  const double a[6] = {0, -0.425, -0.3922, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> frames{T};
  for (int i = 0; i < 6; ++i) {
    T.rotate(Eigen::AngleAxisd(theta[i], Eigen::Vector3d::UnitZ()));
    T.translate(Eigen::Vector3d(a[i], 0, d[i]));
    T.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
    frames.push_back(T);
  }
  Eigen::Matrix<double, 6, 6> J;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d z = frames[i].linear().col(2);
    J.col(i) << z, z.cross(T.translation() - frames[i].translation());
  }
  return J.determinant();
}

/// det J in the slice.
double det_jacobian(double elbow, double wrist_2) {
  return det_jacobian(-1, elbow, 0.3, wrist_2);
}

int sign(double v) {
  return v > 0 ? 1 : -1;
}

/// The zeros of f over one turn. The turn starts off the multiples of pi/2, so that a zero at
/// +-pi is inside it, not at its ends.
template <class F>
std::vector<double> zeros(F f) {
  const double start = -M_PI + 0.0123;
  return singc::testing::zeros(f, start, start + 2 * M_PI, 2000);
}

bool in_some_box(const std::vector<ResultBox>& boxes, double elbow, double wrist_2, double m) {
  for (const ResultBox& b : boxes)
    if (angle_in(elbow, b.sides.at("elbow"), m) && angle_in(wrist_2, b.sides.at("wrist_2"), m))
      return true;
  return false;
}

/// Whether det J vanishes within `margin` of the box: a sign change over a grid of it.
bool near_a_zero(const ResultBox& b, double margin) {
  const auto e = b.sides.at("elbow"), w = b.sides.at("wrist_2");
  bool positive = false, negative = false;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) {
      const double x = e.first - margin + (e.second - e.first + 2 * margin) * i / 8;
      const double y = w.first - margin + (w.second - w.first + 2 * margin) * j / 8;
      const double v = det_jacobian(x, y);
      positive = positive || v >= 0;
      negative = negative || v <= 0;
    }
  return positive && negative;
}

/// Whether every quantity of a configuration lies in the box (angles on the circle).
bool in_box(const std::map<std::string, double>& quantity, const ResultBox& box) {
  for (const auto& [name, value] : quantity) {
    const auto side = box.sides.find(name);
    if (side != box.sides.end() && !angle_in(value, side->second, 0)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("the UR5e's inverse singularities are the zeros of its DH Jacobian's determinant",
          "[end_to_end][ur5e]") {
  const std::string solver = SINGC_UR5E_SLICE_SOLVER;
  const auto inverse = singc::testing::run_solver(solver, "inverse --sigma 0.02", "ur5e_inverse");
  REQUIRE(inverse.exit_code == 0);
  REQUIRE(!inverse.boxes.empty());

  SECTION("every zero on a line of the slice lies in an inverse box") {
    int checked = 0;
    for (int k = 0; k < 24; ++k) {
      const double t = -M_PI + (k + 0.5) * 2 * M_PI / 24;
      for (const double w : zeros([&](double w) { return det_jacobian(t, w); })) {
        CHECK(in_some_box(inverse.boxes, t, w, 1e-6));
        ++checked;
      }
      for (const double e : zeros([&](double e) { return det_jacobian(e, t); })) {
        CHECK(in_some_box(inverse.boxes, e, t, 1e-6));
        ++checked;
      }
    }
    // sin(elbow) = 0 and the shoulder give 4 zeros on each line of fixed wrist_2; sin(wrist_2)
    // = 0 gives 2 on each line of fixed elbow.
    CHECK(checked == 24 * (2 + 4));
  }

  SECTION("every inverse box is within 0.02 of a zero") {
    for (const ResultBox& b : inverse.boxes) CHECK(near_a_zero(b, 0.02));
  }

  SECTION("RI is the inverse set; the forward set, RPM and IIM are empty") {
    const auto ri = singc::testing::run_solver(solver, "RI --sigma 0.05", "ur5e_ri");
    REQUIRE(ri.exit_code == 0);
    CHECK(!ri.boxes.empty());
    for (const ResultBox& b : ri.boxes) CHECK(near_a_zero(b, 0.05));
    for (const char* set : {"forward", "RPM", "IIM"}) {
      const auto run = singc::testing::run_solver(solver, std::string(set) + " --sigma 0.05",
                                                  std::string("ur5e_") + set);
      CHECK(run.exit_code == 0);
      CHECK(run.boxes.empty());
    }
  }
}

TEST_CASE("the UR5e's 8 aspects are the signs of its three det J factors",
          "[end_to_end][aspects][ur5e]") {
  const auto run = singc::testing::run_solver(SINGC_UR5E_ASPECTS_SOLVER,
                                              "aspects --sigma 0.2 --threads 2", "aspects_ur5e");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> turn(-M_PI, M_PI);
  std::vector<std::map<std::string, double>> at;
  std::vector<int> factors, det;
  for (int k = 0; k < 4000; ++k) {
    const double lift = turn(random), elbow = turn(random), w1 = turn(random), w2 = turn(random);
    // The factors of method.md section 6: sin(elbow), sin(wrist_2) and the shoulder's
    // a2 cos(lift) + a3 cos(lift + elbow) + d5 sin(lift + elbow + wrist_1).
    const double shoulder = -0.425 * std::cos(lift) - 0.3922 * std::cos(lift + elbow) +
                            0.0997 * std::sin(lift + elbow + w1);
    at.push_back({{"shoulder_pan", 0},
                  {"shoulder_lift", lift},
                  {"elbow", elbow},
                  {"wrist_1", w1},
                  {"wrist_2", w2},
                  {"wrist_3", 0}});
    factors.push_back(4 * (std::sin(elbow) > 0) + 2 * (std::sin(w2) > 0) + (shoulder > 0));
    det.push_back(sign(det_jacobian(lift, elbow, w1, w2)));
  }
  // The factor patterns and det J's signs seen in each region.
  std::map<int, std::set<int>> by_factors, by_det;
  for (std::size_t k = 0; k < at.size(); ++k)
    for (const ResultBox& box : run.boxes)
      if (box.component >= 0 && in_box(at[k], box)) {
        by_factors[box.component].insert(factors[k]);
        by_det[box.component].insert(det[k]);
      }
  CHECK(by_factors.size() == 8);
  std::set<int> patterns;
  for (const auto& [region, in_region] : by_factors) {
    INFO("region " << region);
    CHECK(in_region.size() == 1);
    CHECK(by_det.at(region).size() == 1);  // the Jacobian's own sign, computed from the DH table
    patterns.insert(in_region.begin(), in_region.end());
  }
  CHECK(patterns.size() == 8);  // each region a different pattern: none is two aspects
}

namespace {

/// The distance from (lift, elbow, wrist_1) to the zeros of the shoulder factor, by rays: on
/// each of many directions, the first sign change, bisected (a little above the distance: the
/// nearest point lies between rays).
double shoulder_distance(double lift, double elbow, double wrist_1) {
  const auto f = [](double l, double e, double w) {
    return -0.425 * std::cos(l) - 0.3922 * std::cos(l + e) + 0.0997 * std::sin(l + e + w);
  };
  const double start = f(lift, elbow, wrist_1);
  double nearest = INFINITY;
  const int rays = 20000;
  for (int k = 0; k < rays; ++k) {
    // Directions spread over the sphere (a Fibonacci lattice).
    const double z = 1 - 2 * (k + 0.5) / rays, r = std::sqrt(1 - z * z), t = k * 2.399963229728653;
    const double dx = r * std::cos(t), dy = r * std::sin(t), dz = z;
    const auto at = [&](double s) { return f(lift + s * dx, elbow + s * dy, wrist_1 + s * dz); };
    for (double s = 0.002; s < std::min(nearest, 3.0); s += 0.002) {
      if ((at(s) > 0) == (start > 0)) continue;
      double a = s - 0.002, b = s;
      for (int i = 0; i < 50; ++i) ((at(0.5 * (a + b)) > 0) == (start > 0) ? a : b) = 0.5 * (a + b);
      nearest = std::min(nearest, b);
      break;
    }
  }
  return nearest;
}

/// The distance to the nearest multiple of pi.
double to_multiple_of_pi(double t) {
  const double r = std::fmod(std::abs(t), M_PI);
  return std::min(r, M_PI - r);
}

}  // namespace

TEST_CASE("the UR5e's clearance contains the distance to its det J factors' zeros",
          "[end_to_end][ur5e][clearance]") {
  struct Case {
    double lift, elbow, wrist_1, wrist_2;
  };
  // Nearest the wrist (sin(wrist_2) = 0 at 0.4), then nearest the shoulder.
  for (const Case& c : {Case{-1, 1.2, 0.3, 0.4}, Case{1.3, 0.3, 0.0, 1.5}}) {
    char at[200];
    std::snprintf(at, sizeof at, "shoulder_lift=%.17g,elbow=%.17g,wrist_1=%.17g,wrist_2=%.17g",
                  c.lift, c.elbow, c.wrist_1, c.wrist_2);
    const std::string out = std::string(SINGC_TEST_OUTPUT_DIR) + "/ur5e_clearance.json";
    const std::string command = std::string(SINGC_UR5E_ASPECTS_SOLVER) +
                                " clearance --sigma 0.01 --at " + at + " --format json --out " +
                                out + " 2> /dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    const nlohmann::json result = nlohmann::json::parse(singc::testing::read_file(out));
    const double by_hand = std::min({to_multiple_of_pi(c.elbow), to_multiple_of_pi(c.wrist_2),
                                     shoulder_distance(c.lift, c.elbow, c.wrist_1)});
    const double lower = result["lower"], upper = result["upper"];
    INFO("by hand " << by_hand << ", proven [" << lower << ", " << upper << "]");
    CHECK(lower <= by_hand);
    CHECK(by_hand <= upper + 1e-3);  // the rays' distance is a little above the true one
    CHECK(upper - lower <= 0.01);
    // The nearest configuration found is singular: det J (from the DH table) changes sign
    // within 1e-6 of it.
    const auto& q = result["nearest"];
    const double l = q["shoulder_lift"], e = q["elbow"], w1 = q["wrist_1"], w2 = q["wrist_2"];
    bool positive = false, negative = false;
    for (const double d : {-1e-6, 1e-6})
      for (int axis = 0; axis < 4; ++axis) {
        double p[4] = {l, e, w1, w2};
        p[axis] += d;
        (det_jacobian(p[0], p[1], p[2], p[3]) > 0 ? positive : negative) = true;
      }
    CHECK((positive && negative));
  }
}
