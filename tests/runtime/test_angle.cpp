// Trigonometric enclosures: cos/sin over angle ranges (used by bind) and atan2 over
// (cos, sin) boxes (used to report angles).
#include <singc/angle.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using singc::Interval;
constexpr double pi = std::numbers::pi;

TEST_CASE("cos and sin enclosures contain every sampled value of the range", "[angle]") {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> start(-3 * pi, 3 * pi), width(0.0, 2.5 * pi);
  for (int trial = 0; trial < 2000; ++trial) {
    const double lo = start(rng);
    const Interval range(lo, lo + width(rng) * (trial % 3 == 0 ? 1e-6 : 1.0));
    const Interval c = singc::cos_enclosure(range), s = singc::sin_enclosure(range);
    for (int k = 0; k <= 50; ++k) {
      const double t = range.lo + range.width() * k / 50.0;
      CHECK(c.contains(std::cos(t)));
      CHECK(s.contains(std::sin(t)));
    }
  }
}

TEST_CASE("cos and sin enclosures are tight at multiples of pi/2", "[angle]") {
  SECTION("a half circle centred on 0 reaches cos 1 and sin +-1") {
    const Interval c = singc::cos_enclosure({-pi / 2, pi / 2});
    const Interval s = singc::sin_enclosure({-pi / 2, pi / 2});
    CHECK(c.hi == 1.0);
    CHECK(c.lo == Approx(0.0).margin(1e-14));
    CHECK(s.lo == -1.0);
    CHECK(s.hi == 1.0);
  }
  SECTION("[0, 30deg] stays inside the first quadrant") {
    const Interval c = singc::cos_enclosure({0.0, pi / 6});
    const Interval s = singc::sin_enclosure({0.0, pi / 6});
    CHECK(c.lo == Approx(std::sqrt(3.0) / 2).margin(1e-14));
    CHECK(c.hi == 1.0);
    CHECK(s.lo == Approx(0.0).margin(1e-14));
    CHECK(s.hi == Approx(0.5).margin(1e-14));
  }
  SECTION("a full circle or more is [-1, 1]") {
    for (const Interval range : {Interval(-pi, pi), Interval(0.0, 7.0)}) {
      CHECK(singc::cos_enclosure(range).lo == -1.0);
      CHECK(singc::sin_enclosure(range).hi == 1.0);
    }
  }
}

TEST_CASE("atan2 enclosures of (cos, sin) boxes", "[angle]") {
  SECTION("a box around a point of the circle encloses its angle") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(-pi, pi), half_width(1e-9, 0.3);
    for (int trial = 0; trial < 5000; ++trial) {
      const double t = angle(rng), w = half_width(rng);
      const Interval a = singc::atan2_enclosure({std::cos(t) - w, std::cos(t) + w},
                                                {std::sin(t) - w, std::sin(t) + w});
      REQUIRE(a.lo <= a.hi);
      CHECK(a.lo > -pi);
      CHECK(a.lo <= pi);
      // t itself, or t + 2 pi for a result that runs past pi.
      CHECK((a.contains(t) || a.contains(t + 2 * pi)));
    }
  }
  SECTION("a box straddling the negative x axis runs past pi") {
    const Interval a = singc::atan2_enclosure({-1.01, -0.99}, {-0.01, 0.01});
    CHECK(a.lo == Approx(pi - 0.0101).margin(1e-3));
    CHECK(a.hi == Approx(pi + 0.0101).margin(1e-3));
    CHECK(a.contains(pi));
  }
  SECTION("a box straddling the positive x axis is around zero") {
    const Interval a = singc::atan2_enclosure({0.99, 1.01}, {-0.01, 0.01});
    CHECK(a.lo < 0.0);
    CHECK(a.hi > 0.0);
    CHECK(a.hi < 0.02);
  }
  SECTION("a box touching the negative x axis from below has no negative zero problem") {
    const Interval a = singc::atan2_enclosure({-1.01, -0.99}, {-0.01, -0.0});
    CHECK(a.lo <= pi);
    CHECK(a.lo > pi - 1e-9);
    CHECK(a.hi > pi);
  }
  SECTION("a box containing the origin is the whole circle") {
    const Interval a = singc::atan2_enclosure({-0.1, 0.1}, {-0.1, 0.1});
    CHECK(a.lo == -pi);
    CHECK(a.hi == pi);
  }
}
