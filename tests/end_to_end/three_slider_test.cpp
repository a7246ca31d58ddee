// The 3-slider's configuration space, end to end (method.md section 5): the solver generated
// from examples/three_slider.sym must cover the true curves with boxes, and every box it
// reports must lie within sigma of them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "three_slider_points.hpp"

namespace {

using Point = singc::testing::SliderPoint;

/// Points on the C-space of yA^2 + xC^2 = L1^2, yB^2 + xC^2 = L2^2 (L2 <= L1), every
/// branch: xC = L2 sin t, yB = L2 cos t, yA = +-sqrt(L1^2 - xC^2).
std::vector<Point> curve_points(double L1, double L2, int count) {
  std::vector<Point> points;
  for (int i = 0; i < count; ++i) {
    const double t = 2 * M_PI * i / count;
    const double xC = L2 * std::sin(t), yB = L2 * std::cos(t);
    const double yA = std::sqrt(L1 * L1 - xC * xC);
    points.push_back({yA, yB, xC});
    points.push_back({-yA, yB, xC});
  }
  return points;
}

using singc::testing::inside;

void check_cspace(double L2, double sigma) {
  const std::string args = "cspace --sigma " + std::to_string(sigma) +
                           (L2 == 1.0 ? std::string() : " --param L2=" + std::to_string(L2));
  const auto run = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER, args,
                                              "three_slider_L2_" + std::to_string(L2));
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  REQUIRE(run.columns ==
          std::vector<std::string>{"types", "yA.lo", "yA.hi", "yB.lo", "yB.hi", "xC.lo", "xC.hi"});
  REQUIRE(!run.boxes.empty());
  for (const auto& box : run.boxes) CHECK(box.types == "cspace");

  // Complete: every sampled point of the true set lies in a reported box.
  int missed = 0;
  for (const Point& p : curve_points(1.0, L2, 2000)) {
    bool covered = false;
    for (const auto& box : run.boxes) covered = covered || inside(box, p, 1e-9);
    missed += !covered;
  }
  CHECK(missed == 0);

  // Tight: every box lies within sigma of the true set (a dense sample meets its neighbourhood).
  const auto dense = curve_points(1.0, L2, 40000);
  int stray = 0;
  for (const auto& box : run.boxes) {
    bool near = false;
    for (const Point& p : dense) {
      if (inside(box, p, sigma)) {
        near = true;
        break;
      }
    }
    stray += !near;
  }
  CHECK(stray == 0);
}

}  // namespace

TEST_CASE("the 3-slider's configuration space", "[end-to-end]") {
  SECTION("L1 = L2 = 1: two ellipses crossing at (0, 0, +-1)") {
    check_cspace(1.0, 0.05);
  }
  SECTION("L2 = 0.8: two separate closed curves") {
    check_cspace(0.8, 0.05);
  }
  SECTION("one thread: the same command gives the same boxes in the same order") {
    const auto a = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER,
                                              "cspace --sigma 0.1 --threads 1", "repeat_a");
    const auto b = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER,
                                              "cspace --sigma 0.1 --threads 1", "repeat_b");
    CHECK(singc::testing::read_file(std::string(SINGC_TEST_OUTPUT_DIR) + "/repeat_a.csv") ==
          singc::testing::read_file(std::string(SINGC_TEST_OUTPUT_DIR) + "/repeat_b.csv"));
  }
}

TEST_CASE("threads change the order of the boxes, never the set", "[end-to-end][threads]") {
  for (const std::string set : {"cspace --sigma 0.01", "all --sigma 0.005 --param L2=0.8"}) {
    SECTION(set) {
      std::vector<std::string> rows[2];
      for (int t = 0; t < 2; ++t) {
        const std::string tag = "threads_" + std::to_string(t + 1);
        const auto run = singc::testing::run_solver(
            SINGC_THREE_SLIDER_SOLVER, set + " --threads " + std::to_string(t + 1), tag);
        REQUIRE(run.exit_code == 0);
        rows[t] = singc::testing::split(
            singc::testing::read_file(std::string(SINGC_TEST_OUTPUT_DIR) + "/" + tag + ".csv"),
            '\n');
        std::sort(rows[t].begin(), rows[t].end());
      }
      CHECK(rows[0].size() > 4);
      CHECK(rows[0] == rows[1]);
    }
  }
}

TEST_CASE("the solver's command line rejects bad requests with exit code 2", "[end-to-end]") {
  for (const std::string args : {"nosuchset", "cspace --param L3=2", "cspace --fix zz=1",
                                 "cspace --sigma 0", "cspace --format xml", "cspace --threads 0"}) {
    SECTION(args) {
      const auto run = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER, args, "bad_args");
      CHECK(run.exit_code == 2);
      CHECK(run.stderr_text.rfind("error: ", 0) == 0);
    }
  }
}

TEST_CASE("long runs can be cut short, and say so with exit code 3", "[end-to-end][limits]") {
  const std::string out = std::string(SINGC_TEST_OUTPUT_DIR) + "/cut_short.json";
  SECTION("--max-boxes: a partial result, marked incomplete") {
    const auto run = singc::testing::run_solver(
        SINGC_THREE_SLIDER_SOLVER, "cspace --sigma 0.001 --max-boxes 40 --threads 1", "max_boxes");
    CHECK(run.exit_code == 3);
    CHECK(run.stderr_text.find("incomplete:") != std::string::npos);
    CHECK(run.stderr_text.find(" 40 boxes processed") != std::string::npos);
    CHECK(!run.boxes.empty());
    // A refined box gives many solution boxes, so the count is not bounded by 40: it is a part
    // of the whole run's.
    const auto whole = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER,
                                                  "cspace --sigma 0.001 --threads 1", "whole");
    CHECK(whole.exit_code == 0);
    CHECK(run.boxes.size() * 10 < whole.boxes.size());
  }
  SECTION("SIGTERM: the run stops cleanly and writes its partial result") {
    // A run far too long to finish in a second; TERM after one second.
    const std::string command = std::string("sh -c '") + SINGC_PLANAR_2DOF_SOLVER +
                                " cspace --sigma 0.05 --format json --out " + out +
                                " 2>/dev/null & pid=$!; sleep 1; kill -TERM $pid; wait $pid'";
    const int status = std::system(command.c_str());
    CHECK(WEXITSTATUS(status) == 3);
    const std::string json = singc::testing::read_file(out);
    CHECK(json.find("\"complete\":false}") != std::string::npos);
  }
}
