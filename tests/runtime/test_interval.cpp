// Interval arithmetic: every operation encloses the exact results of its operands' points.
#include <singc/interval.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using singc::Interval;

namespace {

/// A random interval: sometimes thin, sometimes wide, of either sign or straddling zero.
Interval random_interval(std::mt19937& rng) {
  std::uniform_real_distribution<double> centre(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 1);
  const double c = centre(rng);
  const double w =
      std::pow(10.0, exponent(rng)) * std::uniform_real_distribution<double>(0, 1)(rng);
  return {c - w, c + w};
}

double sample(const Interval& x, std::mt19937& rng) {
  return std::uniform_real_distribution<double>(x.lo, x.hi)(rng);
}

}  // namespace

TEST_CASE("interval operations contain the results at sampled points", "[interval]") {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20000; ++trial) {
    const Interval a = random_interval(rng), b = random_interval(rng);
    const double x = sample(a, rng), y = sample(b, rng);
    // long double products and sums are closer to exact than the double results being checked.
    const long double lx = x, ly = y;
    CHECK((a + b).contains(static_cast<double>(lx + ly)));
    CHECK((a - b).contains(static_cast<double>(lx - ly)));
    CHECK((a * b).contains(static_cast<double>(lx * ly)));
    CHECK(sqr(a).contains(static_cast<double>(lx * lx)));
    CHECK((-a).contains(-x));
  }
}

TEST_CASE("sqr of an interval straddling zero starts at zero", "[interval]") {
  const Interval s = sqr(Interval(-2.0, 1.0));
  CHECK(s.lo == 0.0);
  CHECK(s.hi >= 4.0);
  CHECK(s.hi < 4.0 + 1e-12);
  // x * x cannot know both factors are the same point, so it is wider.
  CHECK((Interval(-2.0, 1.0) * Interval(-2.0, 1.0)).lo < 0.0);
}

TEST_CASE("interval results are rounded outward", "[interval]") {
  const Interval third = Interval(1.0) * Interval(1.0 / 3.0);
  CHECK(third.lo < 1.0 / 3.0);
  CHECK(third.hi > 1.0 / 3.0);
  SECTION("a product with an unbounded side and zero is the whole line") {
    const Interval p = Interval(0.0, 1.0) * singc::Interval::entire();
    CHECK(p.lo == -INFINITY);
    CHECK(p.hi == INFINITY);
  }
  SECTION("hull and intersect") {
    CHECK(singc::intersect(Interval(0, 1), Interval(2, 3)).is_empty());
    const Interval h = singc::hull(Interval::empty(), Interval(2, 3));
    CHECK(h.lo == 2.0);
    CHECK(h.hi == 3.0);
  }
}

TEST_CASE("Outward rounding steps exactly one ulp, as std::nextafter does", "[interval]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double values[] = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.1,
                           -3.7e-300,
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           inf,
                           -inf,
                           12345.678e200};
  for (double v : values) {
    INFO("v = " << v);
    CHECK(singc::rounding::up(v) == std::nextafter(v, inf));
    CHECK(singc::rounding::down(v) == std::nextafter(v, -inf));
  }
  CHECK(std::isnan(singc::rounding::up(std::nan(""))));
  CHECK(std::isnan(singc::rounding::down(std::nan(""))));
}
