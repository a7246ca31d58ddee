// The 2-DOF manipulator's configuration space (method.md section 5), end to end at a coarse
// sigma: the run completes, and configurations assembled by hand from circle intersections lie
// in its boxes.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <random>

#include "run_solver.hpp"

namespace {

using singc::testing::middle;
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

bool inside(const singc::testing::ResultBox& box, const Configuration& q) {
  for (const auto& [name, value] : q) {
    const auto side = box.sides.at(name);
    const bool angle = name[0] == 't';
    if (!(angle ? singc::testing::angle_in(value, side, 1e-9)
                : singc::testing::value_in(value, side, 1e-9)))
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

namespace {

/// Whether two boxes are within `margin` of each other on every side (angles modulo 2 pi).
bool close(const singc::testing::ResultBox& a, const singc::testing::ResultBox& b, double margin) {
  for (const auto& [name, side] : a.sides) {
    const auto other = b.sides.at(name);
    bool overlap = false;
    for (double shift :
         name[0] == 't' ? std::vector<double>{-2 * M_PI, 0.0, 2 * M_PI} : std::vector<double>{0.0})
      overlap = overlap || (side.first - margin <= other.second + shift &&
                            other.first + shift <= side.second + margin);
    if (!overlap) return false;
  }
  return true;
}

/// Groups boxes that chain within `margin` of each other: one group per configuration.
std::vector<std::vector<singc::testing::ResultBox>> clusters(
    const std::vector<singc::testing::ResultBox>& boxes, double margin) {
  std::vector<std::vector<singc::testing::ResultBox>> out;
  for (const auto& box : boxes) {
    std::vector<std::size_t> joined;
    for (std::size_t c = 0; c < out.size(); ++c)
      for (const auto& member : out[c])
        if (close(box, member, margin)) {
          joined.push_back(c);
          break;
        }
    if (joined.empty()) {
      out.push_back({box});
      continue;
    }
    // The box bridges every group it touches: merge them into the first.
    auto& first = out[joined[0]];
    first.push_back(box);
    for (std::size_t k = joined.size(); k-- > 1;) {
      first.insert(first.end(), out[joined[k]].begin(), out[joined[k]].end());
      out.erase(out.begin() + static_cast<long>(joined[k]));
    }
  }
  return out;
}

/// The distance of a - b to the nearest multiple of pi: 0 when two links are aligned.
double misalignment(double a, double b) {
  const double d = std::remainder(a - b, M_PI);
  return std::abs(d);
}

}  // namespace

TEST_CASE("the 2-DOF manipulator's RPM and IIM sets at sigma 0.1", "[end-to-end][singular]") {
  SECTION("RPM: eight configurations, each with links DC, BC and CG aligned") {
    const auto run =
        singc::testing::run_solver(SINGC_PLANAR_2DOF_SOLVER, "RPM --sigma 0.1", "planar_rpm");
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    const auto groups = clusters(run.boxes, 0.1);
    CHECK(groups.size() == 8);
    for (const auto& group : groups) {
      const auto& box = group.front();
      // D, B, C and G on one line: the links of angles tD, tB and tC are parallel.
      CHECK(misalignment(middle(box, "tB"), middle(box, "tD")) < 0.1);
      CHECK(misalignment(middle(box, "tC"), middle(box, "tD")) < 0.1);
    }
    WARN("planar_2dof RPM --sigma 0.1: " << run.boxes.size() << " boxes in " << groups.size()
                                         << " configurations; " << run.stderr_text);
  }
  SECTION("IIM: empty") {
    const auto run =
        singc::testing::run_solver(SINGC_PLANAR_2DOF_SOLVER, "IIM --sigma 0.1", "planar_iim");
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    CHECK(run.boxes.empty());
  }
}

namespace {

/// The six loop equations of examples/planar_2dof.sym at the middle of a box.
double largest_loop_residual(const singc::testing::ResultBox& box) {
  const auto t = [&](const char* name) { return middle(box, name); };
  const double r[6] = {std::cos(t("tA")) + std::cos(t("tB")) - 2 * std::cos(t("tD")) - 1,
                       std::sin(t("tA")) + std::sin(t("tB")) - 2 * std::sin(t("tD")),
                       2 * std::cos(t("tD")) + 1.5 * std::cos(t("tC")) + 2 * std::cos(t("tG")) -
                           3 * std::cos(t("tE")) - 1,
                       2 * std::sin(t("tD")) + 1.5 * std::sin(t("tC")) + 2 * std::sin(t("tG")) -
                           3 * std::sin(t("tE")),
                       t("x") - 2 * std::cos(t("tD")) - 1.5 * std::cos(t("tC")),
                       t("y") - 2 * std::sin(t("tD")) - 1.5 * std::sin(t("tC"))};
  double worst = 0;
  for (double v : r) worst = std::max(worst, std::abs(v));
  return worst;
}

/// Runs a set at sigma 0.1 (with `slice`, e.g. "--fix tE=2"): it completes, finds at least
/// `at_least` boxes, and every box is on the configuration space (its middle satisfies the
/// loop equations up to the box's size times the equations' Lipschitz constant, at most 8).
void check_set(const std::string& set, const std::string& slice, std::size_t at_least) {
  const auto run = singc::testing::run_solver(
      SINGC_PLANAR_2DOF_SOLVER, set + " --sigma 0.1 " + slice, "planar_" + set + "_checked");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  CHECK(run.boxes.size() >= at_least);
  for (const auto& box : run.boxes) CHECK(largest_loop_residual(box) < 8 * 0.1);
  WARN("planar_2dof " << set << " --sigma 0.1 " << slice << ": " << run.stderr_text);
}

}  // namespace

// One test case per set, so that CTest runs them in parallel. RO and II are whole curves
// (about 100 s each); RI and IO take 140 s and 500 s on this machine as whole curves, so the
// suite computes their slice at tE = 2 (points of the curves, about 2 s) and the closing notes
// report the whole runs.
TEST_CASE("the 2-DOF manipulator's RO set at sigma 0.1", "[end-to-end][singular][slow]") {
  check_set("RO", "", 1000);
}
TEST_CASE("the 2-DOF manipulator's II set at sigma 0.1", "[end-to-end][singular][slow]") {
  check_set("II", "", 1000);
}
TEST_CASE("the 2-DOF manipulator's RI set, sliced at tE = 2", "[end-to-end][singular]") {
  check_set("RI", "--fix tE=2", 4);
}
TEST_CASE("the 2-DOF manipulator's IO set, sliced at tE = 2", "[end-to-end][singular]") {
  check_set("IO", "--fix tE=2", 4);
}
