// What an aspect region and a path claim, checked against computations written here: a region
// is free of its boundary and connected on the C-space, so the sign of the boundary's
// determinant, computed independently at sampled configurations, is one per region, and their
// number is the number of pieces of the torus that sign cuts; a path's waypoints lie on the
// C-space, with the start's sign all the way. On Innocenti and Parenti-Castelli's 3-RPR, a
// C-space with loops, where touching boxes of opposite signs were once merged (the UR5e's
// aspects are checked the same way in ur5e_test.cpp), and on the 2R arm.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "dh_arm.hpp"
#include "run_solver.hpp"

namespace {

using singc::testing::angle_in;
using singc::testing::ResultBox;
using singc::testing::value_in;

/// A configuration of the 3-RPR with leg 1 held at 14.98: its quantities, from leg 1's angle
/// and the platform's, and the sign of the legs' determinant (zero where the three legs meet
/// in a point: the forward singularities).
struct RprConfiguration {
  std::map<std::string, double> quantity;
  double determinant;
  bool within_limits;
};

RprConfiguration rpr_configuration(double leg1, double platform) {
  const Eigen::Vector2d A[3] = {{0, 0}, {15.91, 0}, {0, 10}};
  const Eigen::Vector2d b[3] = {{0, 0}, {17.04, 0}, {13.23727, 16.09648}};
  const Eigen::Vector2d origin = A[0] + 14.98 * Eigen::Vector2d(std::cos(leg1), std::sin(leg1));
  const Eigen::Rotation2Dd turn(platform);
  RprConfiguration q;
  q.within_limits = true;
  Eigen::Matrix3d legs;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d B = origin + turn * b[i], d = B - A[i];
    const double length = d.norm();
    const Eigen::Vector2d u = d / length, r = B - origin;
    legs.row(i) << u.x(), u.y(), r.x() * u.y() - r.y() * u.x();
    q.quantity["leg" + std::to_string(i + 1)] = std::atan2(d.y(), d.x());
    q.quantity["P" + std::to_string(i + 1)] = length;
    q.within_limits = q.within_limits && length >= 1 && length <= 60;
  }
  q.quantity["platform"] = platform;
  q.quantity["B1.x"] = origin.x();
  q.quantity["B1.y"] = origin.y();
  q.determinant = legs.determinant();
  return q;
}

bool in_box(const std::map<std::string, double>& quantity, const ResultBox& box,
            const std::set<std::string>& angles) {
  for (const auto& [name, value] : quantity) {
    const auto side = box.sides.find(name);
    if (side == box.sides.end()) continue;  // a fixed quantity has no column
    if (!(angles.count(name) ? angle_in(value, side->second, 0)
                             : value_in(value, side->second, 1e-9)))
      return false;
  }
  return true;
}

/// The signs seen in each region: sign_of(sample) for every sample in one of its boxes.
template <class Sign>
std::map<int, std::set<int>> signs_by_region(const std::vector<ResultBox>& boxes,
                                             const std::vector<std::map<std::string, double>>& at,
                                             const Sign& sign_of,
                                             const std::set<std::string>& angles) {
  std::map<int, std::set<int>> seen;
  for (std::size_t k = 0; k < at.size(); ++k)
    for (const ResultBox& box : boxes)
      if (box.component >= 0 && in_box(at[k], box, angles)) seen[box.component].insert(sign_of(k));
  return seen;
}

int sign(double v) {
  return v > 0 ? 1 : -1;
}

/// The pieces of the torus of leg 1's and the platform's angles that the sign of the legs'
/// determinant cuts, counted on an n x n grid (neighbours of one sign joined, across the seams
/// too), the configurations outside the legs' limits left out.
int sign_pieces(int n) {
  std::vector<int> cell(std::size_t(n * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const RprConfiguration q =
          rpr_configuration(-M_PI + 2 * M_PI * (i + 0.5) / n, -M_PI + 2 * M_PI * (j + 0.5) / n);
      cell[std::size_t(i * n + j)] = q.within_limits ? sign(q.determinant) : 0;
    }
  std::vector<int> piece(cell.size(), -1);
  int pieces = 0;
  for (std::size_t start = 0; start < cell.size(); ++start) {
    if (cell[start] == 0 || piece[start] >= 0) continue;
    std::vector<std::size_t> stack{start};
    piece[start] = pieces;
    while (!stack.empty()) {
      const int i = int(stack.back()) / n, j = int(stack.back()) % n;
      stack.pop_back();
      for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const auto next = std::size_t(((i + di + n) % n) * n + (j + dj + n) % n);
        if (cell[next] != cell[start] || piece[next] >= 0) continue;
        piece[next] = pieces;
        stack.push_back(next);
      }
    }
    ++pieces;
  }
  return pieces;
}

}  // namespace

TEST_CASE("the 3-RPR's aspect regions each hold one sign of the legs' determinant",
          "[end_to_end][aspects]") {
  const auto run = singc::testing::run_solver(SINGC_INNOCENTI_3RPR_SOLVER, "aspects --sigma 0.05",
                                              "aspects_3rpr");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  // As many regions as pieces of the torus of one sign (the chart over leg 1's angle and the
  // platform's joins boxes through their faces only, so none is split either).
  std::set<int> regions;
  for (const ResultBox& box : run.boxes)
    if (box.component >= 0) regions.insert(box.component);
  CHECK(int(regions.size()) == sign_pieces(400));
  const std::set<std::string> angles{"leg1", "leg2", "leg3", "platform"};
  std::vector<std::map<std::string, double>> at;
  std::vector<double> det;
  for (int i = 0; i < 90; ++i)
    for (int j = 0; j < 90; ++j) {
      const RprConfiguration q =
          rpr_configuration(-M_PI + 2 * M_PI * (i + 0.5) / 90, -M_PI + 2 * M_PI * (j + 0.5) / 90);
      if (!q.within_limits || std::abs(q.determinant) < 1e-9) continue;
      at.push_back(q.quantity);
      det.push_back(q.determinant);
    }
  const auto seen = signs_by_region(
      run.boxes, at, [&](std::size_t k) { return sign(det[k]); }, angles);
  std::set<int> signs;
  for (const auto& [region, in_region] : seen) {
    INFO("region " << region);
    CHECK(in_region.size() == 1);
    signs.insert(in_region.begin(), in_region.end());
  }
  // Not vacuous: samples fall in regions of both signs.
  CHECK(signs == std::set<int>{-1, 1});
  // A singular configuration (the determinant's zero along a line of samples) is in no region.
  for (int i = 0; i < 30; ++i) {
    const double leg1 = -M_PI + 2 * M_PI * (i + 0.5) / 30;
    for (int j = 0; j + 1 < 360; ++j) {
      const double p0 = -M_PI + 2 * M_PI * j / 360, p1 = p0 + 2 * M_PI / 360;
      RprConfiguration lo = rpr_configuration(leg1, p0), hi = rpr_configuration(leg1, p1);
      if (!lo.within_limits || !hi.within_limits || sign(lo.determinant) == sign(hi.determinant))
        continue;
      double a = p0, b = p1;
      for (int k = 0; k < 60; ++k) {
        const double m = 0.5 * (a + b);
        (sign(rpr_configuration(leg1, m).determinant) == sign(lo.determinant) ? a : b) = m;
      }
      const RprConfiguration zero = rpr_configuration(leg1, 0.5 * (a + b));
      for (const ResultBox& box : run.boxes)
        if (in_box(zero.quantity, box, angles)) CHECK(box.component < 0);
    }
  }
}

namespace {

/// Every waypoint of a 3-RPR path: on the C-space (its quantities as rpr_configuration gives
/// them from leg 1's angle and the platform's) and of the determinant's sign `expected`; each
/// next one at most sigma from it in every quantity.
void check_rpr_path(const std::vector<std::map<std::string, double>>& rows, int expected,
                    double sigma) {
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::map<std::string, double>& row = rows[k];
    const RprConfiguration q = rpr_configuration(row.at("leg1"), row.at("platform"));
    INFO("waypoint " << k);
    for (const auto& [name, value] : q.quantity) {
      if (name == "P1") continue;  // held: no column
      const double d = name.starts_with("leg") || name == "platform"
                           ? std::remainder(row.at(name) - value, 2 * M_PI)
                           : row.at(name) - value;
      CHECK(std::abs(d) < 1e-9 * (1 + std::abs(value)));
    }
    CHECK(q.within_limits);
    CHECK(sign(q.determinant) == expected);
    if (k == 0) continue;
    for (const auto& [name, value] : row) CHECK(std::abs(value - rows[k - 1].at(name)) <= sigma);
  }
}

const char* const kModeA = "P2=15.38,P3=12,leg1=2.19,platform=-0.99";
const char* const kModeB = "P2=15.38,P3=12,leg1=-0.09,platform=1.0";
const char* const kModeC = "P2=15.38,P3=12,leg1=-1.95,platform=-0.05";

}  // namespace

TEST_CASE(
    "a 3-RPR's path joins two assembly modes of one pair of leg lengths without a singularity",
    "[end_to_end][path]") {
  using singc::testing::run_solver;
  SECTION("two modes of one determinant sign: a path, on the C-space and of that sign") {
    const auto run = run_solver(
        SINGC_INNOCENTI_3RPR_SOLVER,
        std::string("path --sigma 0.05 --from ") + kModeA + " --to " + kModeB, "path_3rpr");
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    const auto rows = singc::testing::read_table(singc::testing::output_file("path_3rpr"));
    REQUIRE(rows.size() > 2);
    // The ends: the leg lengths given, two configurations far apart (two assembly modes).
    for (const auto* end : {&rows.front(), &rows.back()}) {
      CHECK(std::abs(end->at("P2") - 15.38) < 1e-9);
      CHECK(std::abs(end->at("P3") - 12) < 1e-9);
    }
    CHECK(std::abs(std::remainder(rows.front().at("platform") - rows.back().at("platform"),
                                  2 * M_PI)) > 1.5);
    const int start =
        sign(rpr_configuration(rows.front().at("leg1"), rows.front().at("platform")).determinant);
    check_rpr_path(rows, start, 0.05);
    CHECK_THAT(run.stderr_text, Catch::Contains("waypoints") && Catch::Contains("boxes crossed"));
  }
  SECTION("with --clearance, every waypoint is at least that far from the singular curve") {
    const auto run = run_solver(
        SINGC_INNOCENTI_3RPR_SOLVER,
        std::string("path --sigma 0.05 --clearance 0.1 --from ") + kModeA + " --to " + kModeB,
        "path_3rpr_clear");
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    const auto rows = singc::testing::read_table(singc::testing::output_file("path_3rpr_clear"));
    // The determinant's sign, sampled on a circle of radius 0.1 around each waypoint (over
    // leg 1's angle and the platform's), never changes: no singularity within it.
    for (const auto& row : rows)
      for (int k = 0; k < 24; ++k) {
        const double t = 2 * M_PI * k / 24;
        const RprConfiguration q = rpr_configuration(row.at("leg1") + 0.1 * std::cos(t),
                                                     row.at("platform") + 0.1 * std::sin(t));
        CHECK(sign(q.determinant) ==
              sign(rpr_configuration(row.at("leg1"), row.at("platform")).determinant));
      }
  }
  SECTION("two modes of opposite signs: exit 4, proven apart") {
    const auto run = run_solver(
        SINGC_INNOCENTI_3RPR_SOLVER,
        std::string("path --sigma 0.05 --from ") + kModeA + " --to " + kModeC, "path_3rpr_apart");
    CHECK(run.exit_code == 4);
    CHECK_THAT(run.stderr_text, Catch::Contains("proven apart"));
    CHECK(sign(rpr_configuration(2.19, -0.99).determinant) !=
          sign(rpr_configuration(-1.95, -0.05).determinant));
  }
  SECTION("leg lengths alone fix six configurations: refused, each listed") {
    const auto run = run_solver(SINGC_INNOCENTI_3RPR_SOLVER,
                                "path --sigma 0.05 --from P2=15.38,P3=12 --to leg1=0,platform=0",
                                "path_3rpr_modes");
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.stderr_text, Catch::Contains("6 configurations have these values"));
  }
}

TEST_CASE("a 2R arm's path keeps the sign of sin(fore - upper)", "[end_to_end][path]") {
  using singc::testing::run_solver;
  const auto run =
      run_solver(SINGC_ARM2R_SOLVER, "path --sigma 0.05 --from upper=0,fore=1 --to upper=3,fore=-1",
                 "path_2r");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  const auto rows = singc::testing::read_table(singc::testing::output_file("path_2r"));
  REQUIRE(rows.size() > 2);
  CHECK(rows.front().at("upper") == 0);
  CHECK(std::abs(std::remainder(rows.back().at("fore") + 1, 2 * M_PI)) < 1e-12);
  for (const auto& row : rows) {
    const double upper = row.at("upper"), fore = row.at("fore");
    // The arm's tip from its link lengths (2 and 1), and the elbow's side of the line.
    CHECK(std::abs(row.at("E.x") - 2 * std::cos(upper) - std::cos(fore)) < 1e-12);
    CHECK(std::abs(row.at("E.y") - 2 * std::sin(upper) - std::sin(fore)) < 1e-12);
    CHECK(std::sin(fore - upper) > 0);
  }
  const auto apart =
      run_solver(SINGC_ARM2R_SOLVER,
                 "path --sigma 0.05 --from upper=0,fore=1 --to upper=3,fore=2.5", "path_2r_apart");
  CHECK(apart.exit_code == 4);
  CHECK_THAT(apart.stderr_text, Catch::Contains("proven apart"));
  const auto singular =
      run_solver(SINGC_ARM2R_SOLVER, "path --sigma 0.05 --from upper=0,fore=0 --to upper=3,fore=-1",
                 "path_2r_singular");
  CHECK(singular.exit_code == 2);
  CHECK_THAT(singular.stderr_text, Catch::Contains("may be singular"));
  // The tip's x and the upper arm fix fore up to its sign (cos(fore) = 0.5 here); a value of
  // fore given as well chooses the nearer.
  const auto two =
      run_solver(SINGC_ARM2R_SOLVER,
                 "path --sigma 0.05 --from upper=0,E.x=2.5 --to upper=3,fore=-1", "path_2r_two");
  CHECK(two.exit_code == 2);
  CHECK_THAT(two.stderr_text, Catch::Contains("2 configurations have these values"));
  const auto hinted = run_solver(
      SINGC_ARM2R_SOLVER, "path --sigma 0.05 --from upper=0,E.x=2.5,fore=0.5 --to upper=3,fore=-1",
      "path_2r_hinted");
  REQUIRE(hinted.exit_code == 0);
  const auto first = singc::testing::read_table(singc::testing::output_file("path_2r_hinted"));
  CHECK(std::abs(first.front().at("fore") - M_PI / 3) < 1e-9);
}

TEST_CASE("a path's end off the C-space is refused, not called singular", "[end_to_end][path]") {
  // Leg 3 of the 3-RPR would be 0.0004 long there, below its limit of 1.
  REQUIRE(!rpr_configuration(-0.37561, 1.42069).within_limits);
  const auto run = singc::testing::run_solver(
      SINGC_INNOCENTI_3RPR_SOLVER,
      "path --sigma 0.05 --from leg1=-0.37561,platform=1.42069 --to leg1=0,platform=0",
      "path_3rpr_off");
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.stderr_text, Catch::Contains("no configuration has these values"));
}

TEST_CASE("a 3-RPR's clearance contains the distance to its singular curve found by rays",
          "[end_to_end][clearance]") {
  const double leg1 = 2.1926879801437837, platform = -0.98694883879975848;
  const auto run =
      singc::testing::run_solver(SINGC_INNOCENTI_3RPR_SOLVER,
                                 "clearance --sigma 0.01 --format json --at "
                                 "leg1=2.1926879801437837,platform=-0.98694883879975848",
                                 "clearance_3rpr");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  const auto result = nlohmann::json::parse(
      singc::testing::read_file(singc::testing::output_file("clearance_3rpr")));
  // Along each of 1440 rays from the configuration (over leg 1's angle and the platform's), the
  // first change of the determinant's sign, by bisection: the nearest is the distance, to the
  // rays' spacing.
  const int start = sign(rpr_configuration(leg1, platform).determinant);
  double nearest = 1e9;
  for (int k = 0; k < 1440; ++k) {
    const double a = 2 * M_PI * k / 1440, c = std::cos(a), s = std::sin(a);
    const auto same = [&](double d) {
      return sign(rpr_configuration(leg1 + d * c, platform + d * s).determinant) == start;
    };
    double lo = 0, hi = 0;
    for (double d = 0.005; d < 2; d += 0.005)
      if (!same(d)) {
        lo = d - 0.005, hi = d;
        break;
      }
    if (hi == 0) continue;
    for (int step = 0; step < 50; ++step) (same(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    nearest = std::min(nearest, hi);
  }
  CHECK(result["lower"].get<double>() <= nearest);
  CHECK(nearest <= result["upper"].get<double>() + 1e-3);
  CHECK(result["upper"].get<double>() - result["lower"].get<double>() <= 0.01);
}

TEST_CASE("Wenger's cuspidal 3R: its aspect regions each hold one sign of det J",
          "[end_to_end][aspects]") {
  const singc::testing::DhArm wenger = singc::testing::wenger_3r();
  const auto run =
      singc::testing::run_solver(SINGC_WENGER_3R_SOLVER, "aspects --sigma 0.1", "aspects_wenger");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  const std::set<std::string> angles{"q1", "q2", "q3"};
  // The links of the .sym file are the DH table's: each box holds the DH end point of its
  // angles' middle.
  for (std::size_t b = 0; b < run.boxes.size(); b += 97) {
    const ResultBox& box = run.boxes[b];
    const Eigen::Vector3d q(singc::testing::middle(box, "q1"), singc::testing::middle(box, "q2"),
                            singc::testing::middle(box, "q3"));
    const Eigen::Vector3d p = wenger.tip(q);
    CHECK(value_in(p.x(), box.sides.at("E.x"), 1e-9));
    CHECK(value_in(p.y(), box.sides.at("E.y"), 1e-9));
    CHECK(value_in(p.z(), box.sides.at("E.z"), 1e-9));
  }
  // det J on a grid of n^3 configurations: each box's grid points (its sides' indices, turns
  // wrapped) give its region the signs it holds; one sign per region, both signs seen.
  constexpr int n = 24;
  const double h = 2 * M_PI / n;
  const auto indices = [&](std::pair<double, double> side) {
    std::vector<int> out;
    for (int i = int(std::ceil((side.first + M_PI) / h - 0.5));
         i <= int(std::floor((side.second + M_PI) / h - 0.5)); ++i)
      out.push_back(((i % n) + n) % n);
    return out;
  };
  const auto at = [&](int i) { return -M_PI + h * (i + 0.5); };
  std::map<int, std::set<int>> seen;
  for (const ResultBox& box : run.boxes) {
    if (box.component < 0) continue;
    for (const int i : indices(box.sides.at("q1")))
      for (const int j : indices(box.sides.at("q2")))
        for (const int k : indices(box.sides.at("q3"))) {
          const double det = wenger.determinant({at(i), at(j), at(k)});
          if (std::abs(det) > 1e-6) seen[box.component].insert(sign(det));
        }
  }
  std::set<int> both;
  for (const auto& [region, in_region] : seen) {
    INFO("region " << region);
    CHECK(in_region.size() == 1);
    both.insert(in_region.begin(), in_region.end());
  }
  // Its two aspects (Wenger, 1992), the two signs of det J.
  CHECK(seen.size() == 2);
  CHECK(both == std::set<int>{-1, 1});
}
