// The quadratic reduction keeps the equations: at random points, with every auxiliary set to
// its definition, each linear row equals the polynomial row it came from.
#include <catch2/catch.hpp>

#include "ir_helpers.hpp"

namespace {

using singc::testing::value;

/// Checks every equation of the C-space system against Phi and the circle identities.
void check_reduction(const singc::ir::Mechanism& m, int trials) {
  const auto& system = m.systems.at(0);
  std::mt19937 rng(11);
  for (int trial = 0; trial < trials; ++trial) {
    GiNaC::exmap at = singc::testing::random_configuration(m, rng);
    std::vector<double> x(system.variables.size());
    for (std::size_t i = 0; i < m.configuration.size(); ++i)
      x[i] = value(system.variables[i].symbol, at);
    // Definitions come after what they use, in creation order: evaluate in index order.
    for (std::size_t i = m.configuration.size(); i < x.size(); ++i) {
      for (const auto& d : system.squares)
        if (d.y == int(i)) x[i] = x[d.x] * x[d.x];
      for (const auto& d : system.products)
        if (d.z == int(i)) x[i] = x[d.x] * x[d.y];
    }
    for (std::size_t r = 0; r < system.equations.size(); ++r) {
      const auto& row = system.equations[r];
      double lhs = 0;
      for (const auto& t : row.terms) lhs += value(t.coefficient, at) * x[t.variable];
      const double reduced = lhs - value(row.rhs, at);
      // Rows are Phi first, then one circle identity per angle (zero on the circle).
      const double original =
          r < m.constraints.size() ? value(m.constraints[r].polynomial, at) : 0.0;
      CHECK(reduced == Approx(original).margin(1e-9));
    }
  }
}

}  // namespace

TEST_CASE("quadratic reduction", "[frontend][quadratic]") {
  SECTION("the 3-slider becomes linear rows over the squares") {
    const auto m = singc::compile_file(singc::testing::example("three_slider"));
    const auto& s = m.systems.at(0);
    CHECK(s.name == "cspace");
    CHECK(s.variables.size() == 6);
    CHECK(s.squares.size() == 3);
    CHECK(s.products.empty());
    check_reduction(m, 20);
  }
  SECTION("the 2-DOF manipulator: linear in cos/sin, one circle row per angle") {
    const auto m = singc::compile_file(singc::testing::example("planar_2dof"));
    const auto& s = m.systems.at(0);
    CHECK(s.equations.size() == 6 + 6);
    CHECK(s.squares.size() == 12);
    check_reduction(m, 20);
  }
  SECTION("angle sums, cubes and triple products get chained auxiliaries") {
    const auto m = singc::compile_mechanism(
        "mechanism m\nparameter k = 3\nangle a, b\ncoordinate x in [-2, 2]\n"
        "coordinate y in [-2, 2]\n"
        "constraint k*cos(2*a - b) + x^3 - x*y*sin(a) = 1\n"
        "constraint x^4 + y^2*x^2 + cos(a)*sin(b)*x = k/2\ninput a, b\noutput x, y\n",
        "m.sym");
    const auto& s = m.systems.at(0);
    for (const auto& d : s.squares) CHECK(d.x != d.y);
    for (const auto& d : s.products) CHECK(d.x != d.y);
    check_reduction(m, 50);
  }
  SECTION("every auxiliary is a square or a product of earlier variables") {
    const auto m = singc::compile_file(singc::testing::example("planar_2dof"));
    const auto& s = m.systems.at(0);
    for (const auto& d : s.squares) CHECK(d.x < d.y);
    for (const auto& d : s.products) {
      CHECK(d.x < d.z);
      CHECK(d.y < d.z);
    }
  }
}
