// Connected components of boxes: touching boxes join, angles wrap at the seam, and the sweep
// gives what comparing every pair gives.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <random>

#include <singc/components.hpp>

namespace {

using singc::connected_components;
using singc::Interval;
using Boxes = std::vector<std::vector<Interval>>;

/// Components by comparing every pair, the way the definition reads.
std::vector<int> by_every_pair(const Boxes& boxes, const std::vector<bool>& angle, double tol) {
  auto touch = [&](const std::vector<Interval>& a, const std::vector<Interval>& b) {
    for (std::size_t k = 0; k < angle.size(); ++k) {
      bool met = false;
      for (const double shift :
           angle[k] ? std::vector<double>{-2 * M_PI, 0, 2 * M_PI} : std::vector<double>{0})
        met = met || (a[k].lo - tol <= b[k].hi + shift && b[k].lo + shift - tol <= a[k].hi);
      if (!met) return false;
    }
    return true;
  };
  std::vector<int> id(boxes.size(), -1);
  int next = 0;
  for (std::size_t s = 0; s < boxes.size(); ++s) {
    if (id[s] >= 0) continue;
    id[s] = next;
    std::vector<std::size_t> stack{s};
    while (!stack.empty()) {
      const std::size_t b = stack.back();
      stack.pop_back();
      for (std::size_t o = 0; o < boxes.size(); ++o)
        if (id[o] < 0 && touch(boxes[b], boxes[o])) {
          id[o] = next;
          stack.push_back(o);
        }
    }
    ++next;
  }
  return id;
}

}  // namespace

TEST_CASE("boxes that touch are one component", "[components]") {
  const std::vector<bool> coordinates{false, false};
  SECTION("apart, touching, and chained") {
    const Boxes boxes = {
        {{0, 1}, {0, 1}}, {{1, 2}, {0.5, 1.5}}, {{5, 6}, {5, 6}}, {{2, 3}, {1.5, 2}}};
    CHECK(connected_components(boxes, coordinates, 0) == std::vector<int>{0, 0, 1, 0});
  }
  SECTION("overlapping on one side only is not touching") {
    const Boxes boxes = {{{0, 1}, {0, 1}}, {{0, 1}, {2, 3}}};
    CHECK(connected_components(boxes, coordinates, 0) == std::vector<int>{0, 1});
  }
  SECTION("a gap below the tolerance joins, one above it does not") {
    const Boxes boxes = {{{0, 1}, {0, 1}}, {{1.001, 2}, {0, 1}}};
    CHECK(connected_components(boxes, coordinates, 1e-6) == std::vector<int>{0, 1});
    CHECK(connected_components(boxes, coordinates, 1e-2) == std::vector<int>{0, 0});
  }
  SECTION("no boxes, no components") {
    CHECK(connected_components({}, coordinates, 0).empty());
  }
}

TEST_CASE("an angle's boxes join across the seam at pi", "[components]") {
  // A piece crossing the negative x axis: one box reported beyond pi, one below -pi + ...
  const Boxes boxes = {{{3.0, 3.2}}, {{-3.1, -2.9}}, {{0, 0.1}}};
  CHECK(connected_components(boxes, {true}, 0) == std::vector<int>{0, 0, 1});
  SECTION("with a coordinate to sweep along, too") {
    const Boxes with_x = {{{3.0, 3.2}, {0, 1}}, {{-3.1, -2.9}, {1, 2}}, {{0, 0.1}, {1, 2}}};
    CHECK(connected_components(with_x, {true, false}, 0) == std::vector<int>{0, 0, 1});
  }
}

TEST_CASE("the sweep finds the components every pair does", "[components]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> at(-M_PI, M_PI), width(0.0, 0.4);
  for (const std::vector<bool>& angle :
       {std::vector<bool>{false, false}, std::vector<bool>{true, false},
        std::vector<bool>{true, true}, std::vector<bool>{false, true, false}}) {
    for (int trial = 0; trial < 20; ++trial) {
      Boxes boxes(200);
      for (auto& box : boxes)
        for (std::size_t k = 0; k < angle.size(); ++k) {
          const double lo = at(rng);
          box.push_back({lo, lo + width(rng)});  // an angle's hi may pass pi, as reported
        }
      for (const double tol : {0.0, 0.05})
        CHECK(connected_components(boxes, angle, tol) == by_every_pair(boxes, angle, tol));
    }
  }
}
