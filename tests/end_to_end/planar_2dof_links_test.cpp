// The 2-DOF manipulator written as links and joints (examples/planar_2dof_links.sym), end to end:
// its sets against configurations computed independently here (Newton's method on the loop
// equations plus the geometric condition of each set), and against the equation-level
// examples/planar_2dof.sym after mapping the variables (tA -> AB, tB -> BC, tD -> DC, tC -> CG,
// tG -> GF, tE -> EF, x -> G.x, y -> G.y).
//
// By hand, with G locked (the output): C stays on its circles about D and G, so it moves only
// if CG is along DC; B moves with C fixed only if AB is along BC; F stays unless GF is along EF.
// RI (an input moves with G locked) is therefore the C-space where AB || BC, CG || DC or
// GF || EF. RPM (passive joints move with A, E and G locked) needs C to move while B stays: BC,
// DC and CG all along one line, D, B, C and G aligned.
#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>

#include "run_solver.hpp"

namespace {

using singc::testing::angle_in;
using singc::testing::middle;

/// The six link angles AB, BC, DC, CG, GF, EF.
using Angles = Eigen::Matrix<double, 6, 1>;
enum Link { AB, BC, DC, CG, GF, EF };
const char* const kLinkNames[] = {"AB", "BC", "DC", "CG", "GF", "EF"};
const char* const kEquationNames[] = {"tA", "tB", "tD", "tC", "tG", "tE"};

/// The four loop equations of method.md section 5 in the link angles.
Eigen::Vector4d loops(const Angles& t) {
  using std::cos, std::sin;
  return {cos(t[AB]) + cos(t[BC]) - 2 * cos(t[DC]) - 1, sin(t[AB]) + sin(t[BC]) - 2 * sin(t[DC]),
          2 * cos(t[DC]) + 1.5 * cos(t[CG]) + 2 * cos(t[GF]) - 3 * cos(t[EF]) - 1,
          2 * sin(t[DC]) + 1.5 * sin(t[CG]) + 2 * sin(t[GF]) - 3 * sin(t[EF])};
}

/// Two links along one line (either way round).
double aligned(const Angles& t, Link a, Link b) {
  return std::sin(t[a] - t[b]);
}

using Conditions = std::function<Eigen::Matrix<double, 6, 1>(const Angles&)>;

/// Newton's method on six conditions in the six angles, from seeded random starts; the distinct
/// solutions found.
std::vector<Angles> solve(const Conditions& f, int starts) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<Angles> found;
  for (int s = 0; s < starts; ++s) {
    Angles t;
    for (int i = 0; i < 6; ++i) t[i] = angle(rng);
    for (int step = 0; step < 50; ++step) {
      const auto r = f(t);
      if (r.lpNorm<Eigen::Infinity>() < 1e-13) break;
      Eigen::Matrix<double, 6, 6> J;
      for (int j = 0; j < 6; ++j) {
        Angles plus = t, minus = t;
        plus[j] += 1e-7;
        minus[j] -= 1e-7;
        J.col(j) = (f(plus) - f(minus)) / 2e-7;
      }
      t -= J.fullPivLu().solve(r);
    }
    if (!t.allFinite() || f(t).lpNorm<Eigen::Infinity>() > 1e-11) continue;
    for (int i = 0; i < 6; ++i) t[i] = std::remainder(t[i], 2 * M_PI);
    bool seen = false;
    for (const Angles& other : found) seen = seen || (t - other).lpNorm<Eigen::Infinity>() < 1e-6;
    if (!seen) found.push_back(t);
  }
  return found;
}

/// Whether the configuration is in the box (names: the links', or the equations' angles).
bool inside(const singc::testing::ResultBox& box, const Angles& t, const char* const* names,
            double margin) {
  for (int i = 0; i < 6; ++i)
    if (!angle_in(t[i], box.sides.at(names[i]), margin)) return false;
  return true;
}

/// The middle of a box, in the link angles.
Angles middle_angles(const singc::testing::ResultBox& box, const char* const* names) {
  Angles t;
  for (int i = 0; i < 6; ++i) t[i] = middle(box, names[i]);
  return t;
}

double circle_distance(const Angles& a, const Angles& b) {
  double d = 0;
  for (int i = 0; i < 6; ++i) d = std::max(d, std::abs(std::remainder(a[i] - b[i], 2 * M_PI)));
  return d;
}

/// Every box of `a` has a box of `b` within `tolerance` (on the circle, angle by angle).
bool near_each_other(const std::vector<singc::testing::ResultBox>& a, const char* const* a_names,
                     const std::vector<singc::testing::ResultBox>& b, const char* const* b_names,
                     double tolerance) {
  for (const auto& box : a) {
    bool near = false;
    for (const auto& other : b)
      near = near || circle_distance(middle_angles(box, a_names), middle_angles(other, b_names)) <
                         tolerance;
    if (!near) return false;
  }
  return true;
}

/// Checks a set's boxes against the configurations computed by hand: each configuration in a
/// box, each box near a configuration.
void check_against(const singc::testing::Run& run, const std::vector<Angles>& expected,
                   double sigma) {
  REQUIRE(!expected.empty());
  for (const Angles& t : expected) {
    bool covered = false;
    for (const auto& box : run.boxes) covered = covered || inside(box, t, kLinkNames, 1e-7);
    INFO("configuration " << t.transpose());
    CHECK(covered);
  }
  for (const auto& box : run.boxes) {
    bool near = false;
    for (const Angles& t : expected)
      near = near || circle_distance(middle_angles(box, kLinkNames), t) < 2 * sigma;
    CHECK(near);
  }
}

}  // namespace

TEST_CASE("the 2-DOF manipulator as links: RPM at eight aligned configurations",
          "[end-to-end][singular][linkage]") {
  // D, B, C and G on one line: BC and CG along DC.
  const auto expected = solve(
      [](const Angles& t) {
        Eigen::Matrix<double, 6, 1> r;
        r << loops(t), aligned(t, BC, DC), aligned(t, CG, DC);
        return r;
      },
      400);
  CHECK(expected.size() == 8);
  const double sigma = 0.1;
  const auto links = singc::testing::run_solver(SINGC_PLANAR_2DOF_LINKS_SOLVER, "RPM --sigma 0.1",
                                                "planar_links_rpm");
  INFO(links.stderr_text);
  REQUIRE(links.exit_code == 0);
  check_against(links, expected, sigma);

  SECTION("the same boxes as the equation-level manipulator") {
    const auto equations = singc::testing::run_solver(SINGC_PLANAR_2DOF_SOLVER, "RPM --sigma 0.1",
                                                      "planar_links_rpm_equations");
    REQUIRE(equations.exit_code == 0);
    CHECK(near_each_other(links.boxes, kLinkNames, equations.boxes, kEquationNames, 2 * sigma));
    CHECK(near_each_other(equations.boxes, kEquationNames, links.boxes, kLinkNames, 2 * sigma));
  }
}

TEST_CASE("the 2-DOF manipulator as links: IIM is empty", "[end-to-end][singular][linkage]") {
  const auto run = singc::testing::run_solver(SINGC_PLANAR_2DOF_LINKS_SOLVER, "IIM --sigma 0.1",
                                              "planar_links_iim");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  CHECK(run.boxes.empty());
}

TEST_CASE("the 2-DOF manipulator as links: the RI curve, sliced at EF = 2",
          "[end-to-end][singular][linkage]") {
  // Points of each branch of the RI curve in the slice, from Newton's method.
  std::vector<Angles> expected;
  for (const auto& [a, b] : {std::pair{AB, BC}, std::pair{CG, DC}, std::pair{GF, EF}}) {
    const Link first = a, second = b;
    for (const Angles& t : solve(
             [first, second](const Angles& t) {
               Eigen::Matrix<double, 6, 1> r;
               r << loops(t), aligned(t, first, second), t[EF] - 2;
               return r;
             },
             200))
      expected.push_back(t);
  }
  const double sigma = 0.1;
  const auto links = singc::testing::run_solver(
      SINGC_PLANAR_2DOF_LINKS_SOLVER, "RI --sigma 0.1 --fix EF=2", "planar_links_ri_slice");
  INFO(links.stderr_text);
  REQUIRE(links.exit_code == 0);
  check_against(links, expected, sigma);

  SECTION("the same boxes as the equation-level manipulator") {
    const auto equations = singc::testing::run_solver(
        SINGC_PLANAR_2DOF_SOLVER, "RI --sigma 0.1 --fix tE=2", "planar_links_ri_slice_equations");
    REQUIRE(equations.exit_code == 0);
    CHECK(near_each_other(links.boxes, kLinkNames, equations.boxes, kEquationNames, 2 * sigma));
    CHECK(near_each_other(equations.boxes, kEquationNames, links.boxes, kLinkNames, 2 * sigma));
  }
}
