// The crank-rocker of examples/four_bar_equations.sym and of examples/four_bar.sym, the same
// mechanism written as links and joints (crank a = 1, coupler b = 3, rocker c = 2, ground
// d = 3), end to end. Both must give the same sets. By hand: L_O = [[-a sin tA, -b sin tB], [a cos
// tA, b cos tB]] has det -ab sin(tA - tB), so the inverse singularities are the dead-centre
// positions where crank and coupler align (extended: |AC| = a + b = 4; folded: |AC| = b - a =
// 2), two assembly modes each. L_I has det bc sin(tD - tB), and coupler and rocker never align
// in a Grashof crank-rocker driven by its crank: no forward singularity. At the dead centres
// the kernel of L_O moves the input (RI) and the output column is not in the span of the
// others (IO); the passive column never vanishes (no RPM) and L keeps rank 2 (no IIM).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

#include "four_bar_points.hpp"
#include "run_solver.hpp"

namespace {

using singc::testing::Configuration;
using singc::testing::dead_centres;

/// A solver of the crank-rocker and its names for the crank, coupler and rocker angles.
struct FourBar {
  std::string solver, tag;
  std::string crank, coupler, rocker;
};

const FourBar kEquations{SINGC_FOUR_BAR_SOLVER, "four_bar_equations", "tA", "tB", "tD"};
const FourBar kLinks{SINGC_FOUR_BAR_LINKS_SOLVER, "four_bar_links", "crank", "coupler", "rocker"};

bool inside(const FourBar& m, const singc::testing::ResultBox& box, const Configuration& q,
            double margin) {
  return singc::testing::angle_in(q.tA, box.sides.at(m.crank), margin) &&
         singc::testing::angle_in(q.tB, box.sides.at(m.coupler), margin) &&
         singc::testing::angle_in(q.tD, box.sides.at(m.rocker), margin);
}

constexpr double kSigma = 0.01;

singc::testing::Run run(const FourBar& m, const std::string& set) {
  return singc::testing::run_solver(m.solver, set + " --sigma " + std::to_string(kSigma),
                                    m.tag + "_" + set);
}

}  // namespace

TEST_CASE("the crank-rocker's dead-centre positions", "[end-to-end][singular]") {
  const auto centres = dead_centres();
  const FourBar& m = *GENERATE(&kEquations, &kLinks);
  INFO("the crank-rocker written " << (&m == &kLinks ? "as links and joints" : "as equations"));
  SECTION("the inverse set is the four dead-centre configurations") {
    const auto result = run(m, "inverse");
    INFO(result.stderr_text);
    REQUIRE(result.exit_code == 0);
    REQUIRE(!result.boxes.empty());
    for (const auto& box : result.boxes) {
      bool near = false;
      // Angles: a box side of sigma in cos/sin is about sigma in angle, a little more.
      for (const auto& q : centres) near = near || inside(m, box, q, 2 * kSigma);
      CHECK(near);
    }
    for (const auto& q : centres) {
      bool covered = false;
      for (const auto& box : result.boxes) covered = covered || inside(m, box, q, 1e-9);
      CHECK(covered);
    }
  }
  SECTION("there is no forward singularity") {
    const auto result = run(m, "forward");
    REQUIRE(result.exit_code == 0);
    CHECK(result.boxes.empty());
  }
  SECTION("`all` types every dead centre as inverse, RI and IO") {
    const auto result = run(m, "all");
    INFO(result.stderr_text);
    REQUIRE(result.exit_code == 0);
    for (const auto& box : result.boxes) CHECK(box.types == "inverse;RI;IO");
    for (const auto& q : centres) {
      bool covered = false;
      for (const auto& box : result.boxes) covered = covered || inside(m, box, q, 1e-9);
      CHECK(covered);
    }
  }
}
