// The slider-crank of examples/slider_crank.sym (crank r = 1, rod l = 2, slider on the x axis),
// a linkage with a prismatic joint, end to end. By hand: B = (P, 0) with P = r cos(crank) +
// l cos(rod) and r sin(crank) + l sin(rod) = 0. With the slide locked the crank can still turn
// exactly when crank and rod are aligned (the dead centres, crank and rod angles in {0, pi},
// P = +-(l + r) or +-(l - r)); with the crank locked the slide moves only if the rod is
// perpendicular to the x axis, which l > r forbids: no forward singularity. The slide's range
// [-4, 4] is a limit it never reaches, so its workspace boundary is IO.
#include <catch2/catch.hpp>

#include <cmath>

#include "run_solver.hpp"

namespace {

struct Configuration {
  double crank, rod, P;
};

bool inside(const singc::testing::ResultBox& box, const Configuration& q, double margin) {
  using singc::testing::angle_in;
  return angle_in(q.crank, box.sides.at("crank"), margin) &&
         angle_in(q.rod, box.sides.at("rod"), margin) &&
         singc::testing::value_in(q.P, box.sides.at("P"), margin);
}

}  // namespace

TEST_CASE("the slider-crank's dead centres", "[end-to-end][singular][linkage]") {
  const Configuration centres[] = {{0, 0, 3}, {M_PI, 0, 1}, {M_PI, M_PI, -3}, {0, M_PI, -1}};
  SECTION("the inverse set is the four dead centres") {
    const auto run = singc::testing::run_solver(SINGC_SLIDER_CRANK_SOLVER, "inverse --sigma 0.01",
                                                "slider_crank_inverse");
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    for (const auto& box : run.boxes) {
      bool near = false;
      for (const auto& q : centres) near = near || inside(box, q, 0.02);
      CHECK(near);
    }
    for (const auto& q : centres) {
      bool covered = false;
      for (const auto& box : run.boxes) covered = covered || inside(box, q, 1e-9);
      CHECK(covered);
    }
  }
  SECTION("all labels the dead centres workspace too: the slide's limits are out of reach") {
    // P in [-4, 4], and |P| <= l + r = 3: no configuration is at a limit, so the workspace
    // boundary is IO, the dead centres where P is +-3 or +-1.
    const auto run = singc::testing::run_solver(SINGC_SLIDER_CRANK_SOLVER, "all --sigma 0.01",
                                                "slider_crank_all");
    REQUIRE(run.exit_code == 0);
    REQUIRE(!run.boxes.empty());
    for (const auto& box : run.boxes) {
      INFO(box.types);
      const bool io = box.types.find(";IO") != std::string::npos;
      CHECK(io == (box.types.find(";workspace") != std::string::npos));
      CHECK(box.types.find("workspace") == box.types.rfind("workspace"));  // once, last
    }
    int workspace = 0;
    for (const auto& box : run.boxes) workspace += box.types.ends_with(";workspace") ? 1 : 0;
    CHECK(workspace >= 4);
  }
  SECTION("there is no forward singularity") {
    const auto run = singc::testing::run_solver(SINGC_SLIDER_CRANK_SOLVER, "forward --sigma 0.01",
                                                "slider_crank_forward");
    REQUIRE(run.exit_code == 0);
    CHECK(run.boxes.empty());
  }
}
