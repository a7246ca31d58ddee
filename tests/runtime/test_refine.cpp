// What certified boxes allow: the LP-free refinement (SolverOptions::refine_certified), whose
// search finds the same set as without it, covers every sampled true solution, and keeps its
// share explored exact (refine_certified() alone keeps every solution of the box it refines);
// and the coarse paving of certified_sigma, which keeps proven boxes up to its width.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <singc/certify.hpp>
#include <singc/solver.hpp>

#include "certify/refine.hpp"
#include "test_models.hpp"

using singc::Box;

namespace {

bool holds(const Box& box, const std::vector<double>& point) {
  for (std::size_t i = 0; i < box.size(); ++i)
    if (!box[i].contains(point[i])) return false;
  return true;
}

/// Whether some box holds the point (every variable, the squares too).
bool covered(const std::vector<Box>& boxes, const std::vector<double>& point) {
  for (const Box& box : boxes)
    if (holds(box, point)) return true;
  return false;
}

/// Whether two boxes overlap on their first `sides` sides, up to `margin`.
bool near(const Box& a, const Box& b, std::size_t sides, double margin) {
  for (std::size_t i = 0; i < sides; ++i)
    if (a[i].lo > b[i].hi + margin || b[i].lo > a[i].hi + margin) return false;
  return true;
}

/// Every one of 1440 sampled solutions of the 3-slider's C-space (L1 1, L2 0.8), all its
/// variables, is in a box.
void check_covers_sampled_points(const std::vector<Box>& boxes) {
  for (int k = 0; k < 720; ++k) {
    const double theta = 2.0 * std::numbers::pi * k / 720;
    for (double sign : {1.0, -1.0}) {
      const std::vector<double> p = singc::test::three_slider_point(1.0, 0.8, theta, sign);
      INFO("theta " << theta << ", sign " << sign);
      CHECK(covered(boxes, p));
    }
  }
}

std::vector<Box> solve(const singc::QuadraticSystem& system, singc::SolverOptions options,
                       singc::SolverStats& stats) {
  std::vector<Box> boxes;
  stats = singc::solve(system, options, [&](const Box& box) { boxes.push_back(box); });
  return boxes;
}

}  // namespace

TEST_CASE("refining certified boxes finds the set of the plain search", "[refine]") {
  const auto system = singc::test::three_slider_cspace(1.0, 0.8);
  singc::SolverOptions plain;
  plain.sigma = 0.01;
  plain.refine_certified = false;
  singc::SolverOptions refined = plain;
  refined.refine_certified = true;
  for (int threads : {1, 2}) {
    SECTION("on " + std::to_string(threads) + " threads") {
      refined.threads = threads;
      singc::SolverStats plain_stats, refined_stats;
      const std::vector<Box> old_boxes = solve(system, plain, plain_stats);
      const std::vector<Box> new_boxes = solve(system, refined, refined_stats);
      // The path is taken, and saves LPs.
      CHECK(refined_stats.refined_boxes > 10);
      CHECK(refined_stats.refined_pieces >= refined_stats.refined_boxes);
      CHECK(refined_stats.lps_solved < plain_stats.lps_solved);
      CHECK(refined_stats.explored.whole());
      // Complete: every sampled solution, all its variables, is in a box.
      check_covers_sampled_points(new_boxes);
      // Box by box: each path's boxes lie next to the other's (the splits differ).
      for (const Box& box : new_boxes) {
        bool found = false;
        for (const Box& other : old_boxes) found = found || near(box, other, 3, 1e-9);
        CHECK(found);
      }
      for (const Box& box : old_boxes) {
        bool found = false;
        for (const Box& other : new_boxes) found = found || near(box, other, 3, 1e-9);
        CHECK(found);
      }
    }
  }
}

TEST_CASE("a refinement keeps every solution of the box it refines", "[refine]") {
  const auto system = singc::test::three_slider_cspace(1.0, 1.0);
  // A piece of the curve yA = yB = sqrt(1 - xC^2) around xC = 0.3, shrunk as the search would
  // give it: wide (0.1) in xC, tight in the rest.
  const double x0 = 0.3, half = 0.05;
  const auto y = [](double x) { return std::sqrt(1.0 - x * x); };
  Box box(system.variables.size());
  box[0] = box[1] = {y(x0 + half) - 1e-9, y(x0 - half) + 1e-9};
  box[2] = {x0 - half, x0 + half};
  box[3] = box[4] = {y(x0 + half) * y(x0 + half) - 1e-9, y(x0 - half) * y(x0 - half) + 1e-9};
  box[5] = {(x0 - half) * (x0 - half) - 1e-9, (x0 + half) * (x0 + half) + 1e-9};
  std::optional<singc::detail::Linearisation> lin;
  REQUIRE(singc::detail::certify_with(system, box, lin).certified);
  const std::vector<int> measured = {0, 1, 2};
  std::vector<Box> solutions;
  const singc::detail::Refinement r = singc::detail::refine_certified(
      system, {box, 3}, *lin, 0.01, 0.0, measured,
      [&solutions](const Box& piece) { solutions.push_back(piece); });
  CHECK(r.left.empty());
  CHECK(r.solutions == solutions.size());
  CHECK(solutions.size() >= 10);  // 0.1 wide in xC, split below 0.01
  for (const Box& piece : solutions) {
    for (const int v : measured) CHECK(piece[std::size_t(v)].width() < 0.01);
    for (std::size_t i = 0; i < box.size(); ++i) {
      CHECK(box[i].lo <= piece[i].lo);  // inside the box refined
      CHECK(piece[i].hi <= box[i].hi);
    }
  }
  for (int k = 0; k <= 1000; ++k) {
    const double x = x0 - half + 2 * half * k / 1000.0;
    const std::vector<double> p = {y(x), y(x), x, 1 - x * x, 1 - x * x, x * x};
    if (!holds(box, p)) continue;
    INFO("xC " << x);
    CHECK(covered(solutions, p));
  }
  // Its share: the solution pieces and those proved empty close the box (depth 3) exactly.
  singc::ExploredShare share = r.explored;
  for (int d = 1; d <= 3; ++d) share.close(d);
  CHECK(share.whole());
}

TEST_CASE("certified boxes are kept up to certified_sigma, the rest split down to sigma",
          "[refine]") {
  const auto system = singc::test::three_slider_cspace(1.0, 0.8);
  singc::SolverOptions fine;
  fine.sigma = 0.005;
  fine.refine_certified = false;  // the rule alone, as the search applies it
  singc::SolverOptions coarse = fine;
  coarse.certified_sigma = 0.1;
  singc::SolverStats fine_stats, coarse_stats;
  const std::vector<Box> fine_boxes = solve(system, fine, fine_stats);
  const std::vector<Box> boxes = solve(system, coarse, coarse_stats);
  const std::vector<int> measured = system.configuration_variables();
  const auto widest = [&measured](const Box& box) {
    double w = 0.0;
    for (int i : measured) w = std::max(w, box[static_cast<std::size_t>(i)].width());
    return w;
  };
  SECTION("a box wider than sigma is one certify() proves, and below certified_sigma") {
    std::size_t wide = 0;
    for (const Box& box : boxes) {
      if (widest(box) < fine.sigma) continue;
      ++wide;
      CHECK(widest(box) < coarse.certified_sigma);
      CHECK(singc::certify(system, box).certified);
    }
    CHECK(wide == coarse_stats.certified_coarse);
    CHECK(wide > 10);
  }
  SECTION("the set is still covered, by far fewer boxes") {
    CHECK(coarse_stats.explored.whole());
    CHECK(boxes.size() * 4 < fine_boxes.size());
    check_covers_sampled_points(boxes);
  }
  SECTION("a certified_sigma of sigma changes nothing") {
    singc::SolverOptions same = fine;
    same.certified_sigma = fine.sigma;
    singc::SolverStats same_stats;
    CHECK(solve(system, same, same_stats).size() == fine_boxes.size());
    CHECK(same_stats.certified_coarse == 0);
  }
}

TEST_CASE("a refinement keeps its certified pieces up to certified_sigma", "[refine]") {
  // Boxes up to 16 sigma are refined, so with certified_sigma at 4 sigma a certified box
  // wider than that is bisected until its pieces are below it, and each piece certify() proves
  // is kept whole there, as the search keeps such boxes.
  const auto system = singc::test::three_slider_cspace(1.0, 0.8);
  singc::SolverOptions options;
  options.sigma = 0.005;
  options.certified_sigma = 0.02;
  options.refine_certified = true;
  singc::SolverStats stats;
  const std::vector<Box> boxes = solve(system, options, stats);
  REQUIRE(stats.refined_boxes > 0);
  const std::vector<int> measured = system.configuration_variables();
  std::size_t wide = 0;
  for (const Box& box : boxes) {
    double w = 0.0;
    for (int i : measured) w = std::max(w, box[static_cast<std::size_t>(i)].width());
    if (w < options.sigma) continue;
    ++wide;
    CHECK(w < options.certified_sigma);
    CHECK(singc::certify(system, box).certified);
  }
  CHECK(wide == stats.certified_coarse);
  CHECK(wide > 10);
  CHECK(stats.explored.whole());
  check_covers_sampled_points(boxes);
}
