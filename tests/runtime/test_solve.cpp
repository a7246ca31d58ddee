// solve(): branch-and-prune finds box approximations that cover the solution set and stay
// close to it, for an isolated-point system and for the 3-slider's C-space curves.
#include "test_models.hpp"

#include <singc/solver.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using singc::Box;

namespace {

std::vector<Box> solve_all(const singc::QuadraticSystem& system, double sigma,
                           singc::SolverStats* stats_out = nullptr, bool refine = true) {
  std::vector<Box> boxes;
  singc::SolverOptions options;
  options.sigma = sigma;
  options.refine_certified = refine;
  const singc::SolverStats stats =
      singc::solve(system, options, [&boxes](const Box& box) { boxes.push_back(box); });
  CHECK(stats.solution_boxes == boxes.size());
  if (stats_out != nullptr) *stats_out = stats;
  return boxes;
}

/// Euclidean distance from a point to the primary sides (the first point.size()) of a box.
double distance(const Box& box, const std::vector<double>& point) {
  double sum = 0.0;
  for (std::size_t i = 0; i < point.size(); ++i) {
    const double d = std::max({box[i].lo - point[i], point[i] - box[i].hi, 0.0});
    sum += d * d;
  }
  return std::sqrt(sum);
}

bool in_some_box(const std::vector<Box>& boxes, const std::vector<double>& point) {
  for (const Box& box : boxes) {
    if (distance(box, point) == 0.0) return true;
  }
  return false;
}

/// Points (yA, yB, xC) densely along both branches of the 3-slider curves.
std::vector<std::vector<double>> slider_curve(double L1, double L2, int count) {
  std::vector<std::vector<double>> points;
  for (int k = 0; k < count; ++k) {
    const double theta = 2.0 * std::numbers::pi * k / count;
    for (double sign : {1.0, -1.0}) {
      std::vector<double> p = singc::test::three_slider_point(L1, L2, theta, sign);
      p.resize(3);
      points.push_back(p);
    }
  }
  return points;
}

void check_covers_and_hugs(const std::vector<Box>& boxes,
                           const std::vector<std::vector<double>>& curve, double sigma) {
  for (const std::vector<double>& p : curve) CHECK(in_some_box(boxes, p));
  for (const Box& box : boxes) {
    double nearest = INFINITY;
    for (const std::vector<double>& p : curve) nearest = std::min(nearest, distance(box, p));
    CHECK(nearest < sigma);
  }
}

singc::QuadraticSystem bind_slider(double L1, double L2) {
  const singc::Model& model = singc::test::three_slider();
  return singc::bind(model, model.systems[0], singc::Binding{{L1, L2}, 1e-4, {}});
}

}  // namespace

TEST_CASE("a 0-dimensional system is isolated to sigma", "[solve]") {
  const double sigma = 1e-4, r = std::sqrt(0.5);
  const std::vector<std::vector<double>> roots = {{r, r}, {-r, -r}};
  const std::vector<Box> boxes = solve_all(singc::test::circle_line(0.0), sigma);
  REQUIRE(!boxes.empty());
  for (const Box& box : boxes) {
    CHECK(box[0].width() < sigma);
    CHECK(box[1].width() < sigma);
    CHECK(std::min(distance(box, roots[0]), distance(box, roots[1])) < sigma);
  }
  for (const std::vector<double>& root : roots) CHECK(in_some_box(boxes, root));
}

TEST_CASE("a system without solutions gives no boxes", "[solve]") {
  singc::SolverStats stats;
  CHECK(solve_all(singc::test::circle_line(4.0), 1e-3, &stats).empty());
  CHECK(stats.empty_boxes == stats.boxes_processed);
}

TEST_CASE("the 3-slider C-space is covered by boxes close to its curves", "[solve]") {
  const double sigma = 0.05;
  SECTION("L1 = L2 = 1: two ellipses crossing at (0, 0, +-1)") {
    singc::SolverStats stats;
    const std::vector<Box> boxes = solve_all(bind_slider(1.0, 1.0), sigma, &stats);
    CHECK(boxes.size() > 50);
    check_covers_and_hugs(boxes, slider_curve(1.0, 1.0, 2000), sigma);
    CHECK(stats.lps_solved > 0);
    SECTION("without the refinement, each box processed is found empty, kept or split") {
      singc::SolverStats plain;
      solve_all(bind_slider(1.0, 1.0), sigma, &plain, false);
      CHECK(plain.refined_boxes == 0);
      CHECK(plain.boxes_processed == plain.solution_boxes + plain.empty_boxes + plain.splits);
    }

    SECTION("solving again gives the identical sequence of boxes") {
      const std::vector<Box> again = solve_all(bind_slider(1.0, 1.0), sigma);
      REQUIRE(again.size() == boxes.size());
      bool identical = true;
      for (std::size_t b = 0; b < boxes.size(); ++b) {
        for (std::size_t i = 0; i < boxes[b].size(); ++i) {
          identical =
              identical && boxes[b][i].lo == again[b][i].lo && boxes[b][i].hi == again[b][i].hi;
        }
      }
      CHECK(identical);
    }
  }
  SECTION("L1 = 1, L2 = 0.8: two closed curves") {
    const std::vector<Box> boxes = solve_all(bind_slider(1.0, 0.8), sigma);
    check_covers_and_hugs(boxes, slider_curve(1.0, 0.8, 2000), sigma);
  }
}

TEST_CASE("solve reports progress at the requested interval", "[solve]") {
  singc::SolverOptions options;
  options.sigma = 1e-2;
  options.progress_interval = 0.0;  // every box
  std::size_t calls = 0, last_processed = 0;
  const singc::SolverStats stats = singc::solve(
      singc::test::circle_line(0.0), options, [](const Box&) {},
      [&](const singc::SolverStats& so_far, std::size_t open_boxes) {
        ++calls;
        CHECK(so_far.boxes_processed > last_processed);
        CHECK(open_boxes < 100);  // depth-first: one pending sibling per level
        last_processed = so_far.boxes_processed;
      });
  CHECK(calls == stats.boxes_processed);
}
