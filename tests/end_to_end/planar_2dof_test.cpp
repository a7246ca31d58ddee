// The 2-DOF manipulator's configuration space (method.md section 5), end to end at a coarse
// sigma: the run completes, and configurations assembled by hand from circle intersections lie
// in its boxes.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <random>

#include "run_solver.hpp"

namespace {

using Vec = std::complex<double>;

/// The intersections of the circles |z - a| = ra and |z - b| = rb.
std::vector<Vec> circle_intersections(Vec a, double ra, Vec b, double rb) {
  const double d = std::abs(b - a);
  if (d == 0 || d > ra + rb || d < std::abs(ra - rb)) return {};
  const double along = (ra * ra - rb * rb + d * d) / (2 * d);
  const double h = std::sqrt(std::max(0.0, ra * ra - along * along));
  const Vec u = (b - a) / d;
  const Vec foot = a + along * u;
  return {foot + h * u * Vec(0, 1), foot - h * u * Vec(0, 1)};
}

/// One assembled configuration: the six angles and G = (x, y).
using Configuration = std::map<std::string, double>;

/// Every assembly for the inputs tA, tE (up to four): B from tA, C on the circles about B and
/// D, F from tE, G on the circles about C and F (link lengths of method.md section 5).
std::vector<Configuration> assemble(double tA, double tE) {
  const Vec A(-1, 0), D(0, 0), E(1, 0);
  const Vec B = A + std::polar(1.0, tA);
  const Vec F = E + std::polar(3.0, tE);
  std::vector<Configuration> out;
  for (const Vec C : circle_intersections(B, 1.0, D, 2.0))
    for (const Vec G : circle_intersections(C, 1.5, F, 2.0))
      out.push_back({{"tA", tA},
                     {"tB", std::arg(C - B)},
                     {"tD", std::arg(C - D)},
                     {"tC", std::arg(G - C)},
                     {"tG", std::arg(F - G)},
                     {"tE", tE},
                     {"x", G.real()},
                     {"y", G.imag()}});
  return out;
}

bool angle_inside(double t, std::pair<double, double> side) {
  for (double shift : {-2 * M_PI, 0.0, 2 * M_PI})
    if (side.first - 1e-9 <= t + shift && t + shift <= side.second + 1e-9) return true;
  return false;
}

bool inside(const singc::testing::ResultBox& box, const Configuration& q) {
  for (const auto& [name, value] : q) {
    const auto side = box.sides.at(name);
    const bool angle = name[0] == 't';
    if (angle ? !angle_inside(value, side)
              : (value < side.first - 1e-9 || value > side.second + 1e-9))
      return false;
  }
  return true;
}

}  // namespace

TEST_CASE("the 2-DOF manipulator's configuration space at sigma 0.5", "[end-to-end][slow]") {
  const auto run =
      singc::testing::run_solver(SINGC_PLANAR_2DOF_SOLVER, "cspace --sigma 0.5", "planar_2dof");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  REQUIRE(!run.boxes.empty());
  WARN("planar_2dof cspace --sigma 0.5: " << run.boxes.size()
                                          << " boxes; solver summary: " << run.stderr_text);

  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int assembled = 0, missed = 0;
  while (assembled < 200) {
    for (const auto& q : assemble(angle(rng), angle(rng))) {
      ++assembled;
      bool covered = false;
      for (const auto& box : run.boxes) covered = covered || inside(box, q);
      missed += !covered;
    }
  }
  CHECK(missed == 0);
}
