// The set `aspects` end to end, on mechanisms whose aspects are counted by hand: the 2R arm's
// torus of joint angles, cut by its stretched and folded elbow into elbow up and elbow down,
// the crank-rocker's two assembly modes, each a closed curve that its dead centres cut in
// two, and the 3-slider's two ellipses, cut into eight arcs.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "four_bar_points.hpp"
#include "run_solver.hpp"

namespace {

using singc::testing::ResultBox;
using singc::testing::Run;

Run aspects_run(const std::string& solver, const std::string& args, const std::string& tag) {
  const Run run = singc::testing::run_solver(solver, "aspects " + args, tag);
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  REQUIRE(run.columns.back() == "component");
  return run;
}

std::set<int> aspect_ids(const Run& run) {
  std::set<int> ids;
  for (const ResultBox& box : run.boxes)
    if (box.component >= 0) ids.insert(box.component);
  return ids;
}

/// Every box is an aspect box with its region's id, or a box where `boundary` may pass with
/// none.
void check_labels(const Run& run, const std::string& boundary) {
  for (const ResultBox& box : run.boxes) {
    INFO(box.types << " " << box.component);
    CHECK((box.types == "aspect") == (box.component >= 0));
    if (box.component < 0) CHECK(box.types == boundary);
  }
}

/// Whether some angle in [lo, hi] is `t` modulo a whole turn.
bool reaches(double lo, double hi, double t) {
  return std::floor((hi - t) / (2 * M_PI)) >= std::ceil((lo - t) / (2 * M_PI));
}

}  // namespace

TEST_CASE("the 2R arm's aspects are elbow up and elbow down", "[end_to_end][aspects]") {
  // Its quantities are the links' angles; the elbow's angle is fore - upper.
  SECTION("its inverse singularities, the elbow at 0 and at pi, cut the torus in two") {
    const Run run = aspects_run(SINGC_ARM2R_SOLVER, "--sigma 0.2", "aspects_arm2R");
    check_labels(run, "inverse");
    CHECK(aspect_ids(run) == std::set<int>{0, 1});
    // The singular configurations, sampled: the arm stretched (E at 3 from the shoulder) and
    // folded (at 1), at every shoulder angle. None is in an aspect box; each is in a box of the
    // boundary.
    for (const double elbow : {0.0, M_PI}) {
      for (int k = 0; k < 720; ++k) {
        const double upper = -M_PI + 2 * M_PI * (k + 0.5) / 720, fore = upper + elbow;
        const double x = 2 * std::cos(upper) + std::cos(fore),
                     y = 2 * std::sin(upper) + std::sin(fore);
        bool in_boundary = false;
        for (const ResultBox& box : run.boxes) {
          const bool inside = singc::testing::angle_in(upper, box.sides.at("upper"), 0) &&
                              singc::testing::angle_in(fore, box.sides.at("fore"), 0) &&
                              singc::testing::value_in(x, box.sides.at("E.x"), 0) &&
                              singc::testing::value_in(y, box.sides.at("E.y"), 0);
          if (!inside) continue;
          INFO("elbow " << elbow << ", upper " << upper);
          CHECK(box.component < 0);
          in_boundary = true;
        }
        CHECK(in_boundary);
      }
    }
    // Away from the singular elbows, each aspect has one sign of the elbow's sine: elbow up
    // and elbow down are the two aspects.
    std::set<int> up, down;
    for (const ResultBox& box : run.boxes) {
      if (box.component < 0) continue;
      const auto [u_lo, u_hi] = box.sides.at("upper");
      const auto [f_lo, f_hi] = box.sides.at("fore");
      const double lo = f_lo - u_hi, hi = f_hi - u_lo;
      if (reaches(lo, hi, 0.0) || reaches(lo, hi, M_PI)) continue;
      (std::sin(0.5 * (lo + hi)) > 0 ? up : down).insert(box.component);
    }
    CHECK(up.size() == 1);
    CHECK(down.size() == 1);
    CHECK(up != down);
  }
  SECTION("without forward singularities the whole torus is one aspect, across both seams") {
    const Run run =
        aspects_run(SINGC_ARM2R_SOLVER, "--sigma 0.2 --aspects-of forward", "aspects_arm2R_fwd");
    check_labels(run, "forward");
    CHECK(aspect_ids(run) == std::set<int>{0});
    for (const ResultBox& box : run.boxes) CHECK(box.component == 0);
  }
}

TEST_CASE("the crank-rocker's aspects: its assembly modes, cut by the dead centres",
          "[end_to_end][aspects]") {
  SECTION("no forward singularity: each assembly mode is an aspect") {
    const Run run = aspects_run(SINGC_FOUR_BAR_LINKS_SOLVER, "--sigma 0.05", "aspects_4bar");
    check_labels(run, "forward");
    CHECK(aspect_ids(run) == std::set<int>{0, 1});
  }
  SECTION("the two dead centres of each mode cut it into two aspects") {
    const Run run = aspects_run(SINGC_FOUR_BAR_LINKS_SOLVER, "--sigma 0.05 --aspects-of inverse",
                                "aspects_4bar_inverse");
    check_labels(run, "inverse");
    CHECK(aspect_ids(run) == std::set<int>{0, 1, 2, 3});
    for (const singc::testing::Configuration& q : singc::testing::dead_centres()) {
      bool in_boundary = false;
      for (const ResultBox& box : run.boxes) {
        const bool inside = singc::testing::angle_in(q.tA, box.sides.at("crank"), 0) &&
                            singc::testing::angle_in(q.tB, box.sides.at("coupler"), 0) &&
                            singc::testing::angle_in(q.tD, box.sides.at("rocker"), 0);
        if (!inside) continue;
        CHECK(box.component < 0);  // a dead centre is in no aspect
        in_boundary = true;
      }
      CHECK(in_boundary);
    }
  }
}

TEST_CASE("aspects: the boundary is a singularity set, asked of aspects only",
          "[end_to_end][aspects]") {
  const auto exit_code = [](const std::string& args) {
    return singc::testing::run_solver(SINGC_ARM2R_SOLVER, args, "aspects_usage").exit_code;
  };
  CHECK(exit_code("aspects --aspects-of cspace") == 2);
  CHECK(exit_code("aspects --aspects-of nothing") == 2);
  CHECK(exit_code("RI --aspects-of inverse") == 2);
  CHECK(exit_code("aspects --checkpoint aspects.ckpt") == 2);
  // clearance: a configuration is needed, the distance is over free quantities, and its own
  // options belong to it.
  CHECK(exit_code("clearance") == 2);
  CHECK(exit_code("clearance --at upper=0.3,fore=1 --over E.x") == 2);
  CHECK(exit_code("clearance --at upper=0.3,upper=1") == 2);
  CHECK(exit_code("aspects --at upper=0.3") == 2);
  CHECK(exit_code("clearance --at upper=0.3,fore=1 --aspects-of forward") == 2);
  CHECK(exit_code("clearance --at upper=0.3,fore=1 --sigma 0.01") == 0);
}

TEST_CASE("the 3-slider's aspects: two ellipses, each cut into four arcs",
          "[end_to_end][aspects]") {
  // yA^2 + xC^2 = yB^2 + xC^2 = 1: the ellipses yB = yA and yB = -yA, meeting where xC = +-1.
  // Its forward singularities are where xC = 0 and the two crossings (there the passive xC and
  // the output yB can move with the input held): four points on each ellipse, so 8 arcs, each
  // one pattern of the signs of yA, yB and xC.
  const Run run = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER, "aspects --sigma 0.02",
                                             "aspects_3slider");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  // Regions that may be one, from the summary's "may be one: A-B C-D ...", joined.
  std::map<int, int> group;
  for (const int id : aspect_ids(run)) group[id] = id;
  const auto root = [&](int r) {
    while (group.at(r) != r) r = group.at(r);
    return r;
  };
  const std::size_t list = run.stderr_text.find("may be one:");
  if (list != std::string::npos) {
    std::istringstream pairs(run.stderr_text.substr(list + 11));
    int a = 0, b = 0;
    char dash = 0;
    while (pairs >> a >> dash >> b && dash == '-') group[root(b)] = root(a);
  }
  // Each region's boxes (away from the signs' zeros) have one pattern; each group, one arc.
  std::map<int, std::set<int>> patterns;
  for (const ResultBox& box : run.boxes) {
    if (box.component < 0) continue;
    int pattern = 0;
    bool clear = true;
    for (const char* name : {"yA", "yB", "xC"}) {
      const auto [lo, hi] = box.sides.at(name);
      clear = clear && (lo > 0 || hi < 0);
      pattern = 2 * pattern + (lo > 0 ? 1 : 0);
    }
    if (clear) patterns[root(box.component)].insert(pattern);
  }
  CHECK(patterns.size() == 8);
  std::set<int> arcs;
  for (const auto& [g, in_group] : patterns) {
    CHECK(in_group.size() == 1);
    arcs.insert(in_group.begin(), in_group.end());
  }
  CHECK(arcs.size() == 8);
}
