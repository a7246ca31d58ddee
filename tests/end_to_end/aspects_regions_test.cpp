// What an aspect region claims, checked against computations written here: a region is free
// of its boundary and connected on the C-space, so the sign of the boundary's determinant,
// computed independently at sampled configurations, is one per region. On Innocenti and
// Parenti-Castelli's 3-RPR, a C-space with loops, where touching boxes of opposite signs were
// once merged (the UR5e's aspects are checked the same way in ur5e_test.cpp).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <set>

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

}  // namespace

TEST_CASE("the 3-RPR's aspect regions each hold one sign of the legs' determinant",
          "[end_to_end][aspects]") {
  const auto run =
      singc::testing::run_solver(SINGC_INNOCENTI_3RPR_SOLVER, "aspects --sigma 1", "aspects_3rpr");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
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
