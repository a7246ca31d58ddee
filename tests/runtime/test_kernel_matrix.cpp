// The kernel matrix test of aspects: M read back from a boundary system's rows, and its proof
// of full rank over a box, checked against the determinant at sampled points of the box.
#include <catch2/catch.hpp>

#include <random>

#include "sets/kernel_matrix.hpp"

namespace {

using singc::Box;
using singc::Interval;
using singc::QuadraticSystem;
using singc::VariableKind;
using singc::detail::KernelMatrix;

/// The boundary system M(x, y) u = 0, ||u|| = 1 with M = [[x, 1], [0, y]] (det M = x y),
/// written as the frontend writes one: products of a unit with a configuration variable.
QuadraticSystem corner_boundary() {
  QuadraticSystem s;
  s.mechanism = "corner";
  s.set = "inverse";
  s.quantities = {{"x", singc::QuantityKind::coordinate, {-2, 2}},
                  {"y", singc::QuantityKind::coordinate, {-2, 2}}};
  s.variables = {{"x", VariableKind::coordinate, 0},  {"y", VariableKind::coordinate, 1},
                 {"u0", VariableKind::unit, -1},      {"u1", VariableKind::unit, -1},
                 {"x*u0", VariableKind::product, -1}, {"y*u1", VariableKind::product, -1},
                 {"u0^2", VariableKind::square, -1},  {"u1^2", VariableKind::square, -1}};
  s.equations = {{{{4, 1.0}, {3, 1.0}}, 0.0},   // x u0 + u1 = 0
                 {{{5, 1.0}}, 0.0},             // y u1 = 0
                 {{{6, 1.0}, {7, 1.0}}, 1.0}};  // u0^2 + u1^2 = 1
  s.products = {{4, 0, 2}, {5, 1, 3}};
  s.squares = {{6, 2}, {7, 3}};
  s.initial_box = {{-2, 2},
                   {-2, 2},
                   {-1, 1},
                   {-1, 1},
                   Interval::entire(),
                   Interval::entire(),
                   Interval::entire(),
                   Interval::entire()};
  singc::propagate_definitions(s, s.initial_box);
  return s;
}

/// The boundary box over x in `x`, y in `y`, its products and squares propagated.
Box over(const QuadraticSystem& s, Interval x, Interval y) {
  Box box = s.initial_box;
  box[0] = x;
  box[1] = y;
  singc::propagate_definitions(s, box);
  return box;
}

}  // namespace

TEST_CASE("the kernel matrix is read back from the boundary's rows", "[aspects][kernel]") {
  const std::optional<KernelMatrix> m = KernelMatrix::of(corner_boundary());
  REQUIRE(m);
  CHECK(m->rows() == 2);  // the norm row is set aside
  CHECK(m->columns() == 2);

  SECTION("a system with a row of units and a constant term has no kernel matrix") {
    QuadraticSystem s = corner_boundary();
    s.equations[1].rhs = 0.5;  // y u1 = 0.5 is not homogeneous in u
    CHECK_FALSE(KernelMatrix::of(s));
  }
}

TEST_CASE("the kernel matrix's full rank is never claimed where det M vanishes",
          "[aspects][kernel]") {
  const QuadraticSystem s = corner_boundary();
  KernelMatrix m = *KernelMatrix::of(s);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> where(-2.0, 2.0), size(0.0, 1.0), share(0.0, 1.0);
  for (const bool centred : {false, true}) {
    if (centred) m.move_with({{-1, -1, 0}, {-1, -1, 1}}, std::vector<bool>(8, false));
    int proven = 0;
    for (int k = 0; k < 3000; ++k) {
      const double x0 = where(random), y0 = where(random);
      const Interval x{x0, x0 + size(random)}, y{y0, y0 + size(random)};
      const Box box = over(s, x, y);
      const Box centre = over(s, x.mid(), y.mid());
      const std::vector<double> radius{0.5 * x.width(), 0.5 * y.width()};
      const bool regular =
          centred ? m.full_rank_over(box, &centre, &radius) : m.full_rank_over(box);
      if (!regular) continue;
      ++proven;
      INFO("x in [" << x.lo << ", " << x.hi << "], y in [" << y.lo << ", " << y.hi << "]");
      // det M = x y: proven regular, the box holds neither x = 0 nor y = 0.
      CHECK_FALSE(x.contains(0.0));
      CHECK_FALSE(y.contains(0.0));
      for (int p = 0; p < 20; ++p) {
        const double px = x.lo + share(random) * x.width(), py = y.lo + share(random) * y.width();
        CHECK(px * py != 0.0);
      }
    }
    // Most boxes away from the axes are proven: the test is not a refusal.
    CHECK(proven > 600);
  }

  SECTION("a box far from the axes is proven, at any width that stays away from them") {
    CHECK(m.full_rank_over(over(s, {0.5, 1.5}, {0.5, 1.9})));
    CHECK(m.full_rank_over(over(s, {-1.9, -0.2}, {0.3, 0.4})));
    CHECK_FALSE(m.full_rank_over(over(s, {-0.1, 0.1}, {0.5, 1.0})));
  }
}
