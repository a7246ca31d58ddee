// The pieces of singplot's shaded 3-D pictures and point markers, on inputs made here: the 3x3
// eigen solver, the local shape of point sets, the light, and which box groups get markers.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "markers.hpp"
#include "shading.hpp"

using namespace singplot;

namespace {

Vec3 unit(const Vec3& v) {
  const double n = std::sqrt(dot(v, v));
  return {v[0] / n, v[1] / n, v[2] / n};
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Q diag(d) Q^T for the orthonormal columns q.
Mat3 with_eigen(const Mat3& q, const Vec3& d) {
  Mat3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) m[i][j] += q[k][i] * d[k] * q[k][j];
  return m;
}

/// Points on a grid of spacing h over a square of side `side` in the plane through `origin`
/// spanned by u and v.
std::vector<Vec3> plane_points(const Vec3& origin, const Vec3& u, const Vec3& v, double side,
                               double h) {
  std::vector<Vec3> points;
  for (double a = 0; a <= side; a += h)
    for (double b = 0; b <= side; b += h)
      points.push_back({origin[0] + a * u[0] + b * v[0], origin[1] + a * u[1] + b * v[1],
                        origin[2] + a * u[2] + b * v[2]});
  return points;
}

}  // namespace

TEST_CASE("the 3x3 symmetric eigen solver recovers a known decomposition") {
  // Columns of a rotation: two unit vectors and their cross product.
  const Vec3 a = unit({1, 2, 2}), b = unit({2, -1, 0}), c = cross(a, b);
  const Mat3 q = {a, b, c};
  const SymmetricEigen e = symmetric_eigen(with_eigen(q, {9, 1, 4}));

  SECTION("the eigenvalues, ascending") {
    CHECK(e.values[0] == Approx(1).margin(1e-12));
    CHECK(e.values[1] == Approx(4).margin(1e-12));
    CHECK(e.values[2] == Approx(9).margin(1e-12));
  }
  SECTION("each eigenvector up to sign") {
    CHECK(std::abs(dot(e.vectors[0], b)) == Approx(1).margin(1e-12));
    CHECK(std::abs(dot(e.vectors[1], c)) == Approx(1).margin(1e-12));
    CHECK(std::abs(dot(e.vectors[2], a)) == Approx(1).margin(1e-12));
  }
  SECTION("a diagonal matrix is its own decomposition") {
    const SymmetricEigen d = symmetric_eigen({Vec3{3, 0, 0}, Vec3{0, 2, 0}, Vec3{0, 0, 5}});
    CHECK(d.values == Vec3{2, 3, 5});
    CHECK(std::abs(d.vectors[0][1]) == 1);
  }
}

TEST_CASE("local_frames tells surfaces, curves and lone points apart") {
  SECTION("points of a slanted plane get the plane's normal") {
    const Vec3 u = unit({1, 1, 0}), v = unit({-1, 1, 1});
    const Vec3 normal = unit(cross(u, v));
    const auto points = plane_points({-0.5, -0.5, -0.3}, u, v, 0.8, 0.01);
    const auto frames = local_frames(points, 0.04);
    REQUIRE(frames.size() == points.size());
    for (const LocalFrame& f : frames) {
      REQUIRE(f.shape == LocalShape::surface);
      REQUIRE(std::abs(dot(f.direction, normal)) > 0.999);
    }
  }
  SECTION("points along a slanted line get its tangent") {
    const Vec3 t = unit({1, -2, 0.5});
    std::vector<Vec3> points;
    for (double s = -0.8; s <= 0.8; s += 0.005) points.push_back({s * t[0], s * t[1], s * t[2]});
    for (const LocalFrame& f : local_frames(points, 0.03)) {
      REQUIRE(f.shape == LocalShape::curve);
      REQUIRE(std::abs(dot(f.direction, t)) > 0.999);
    }
  }
  SECTION("a lone point and a filled block are neither") {
    CHECK(local_frames({Vec3{0.1, 0.2, 0.3}}, 0.05).front().shape == LocalShape::other);
    std::vector<Vec3> block;
    for (double x = 0; x < 0.2; x += 0.01)
      for (double y = 0; y < 0.2; y += 0.01)
        for (double z = 0; z < 0.2; z += 0.01) block.push_back({x, y, z});
    CHECK(local_frames(block, 0.04)[4000].shape == LocalShape::other);
  }
  SECTION("a sphere's points get normals along their radius") {
    std::vector<Vec3> points;
    for (int i = 0; i < 4000; ++i) {
      // A Fibonacci sphere: nearly uniform points.
      const double z = 1 - 2 * (i + 0.5) / 4000, r = std::sqrt(1 - z * z);
      const double phi = i * std::numbers::pi * (3 - std::sqrt(5.0));
      points.push_back({r * std::cos(phi), r * std::sin(phi), z});
    }
    const auto frames = local_frames(points, 0.15);
    for (std::size_t i = 0; i < points.size(); ++i) {
      REQUIRE(frames[i].shape == LocalShape::surface);
      REQUIRE(std::abs(dot(frames[i].direction, points[i])) > 0.99);
    }
  }
}

TEST_CASE("the light is at the viewer's upper left and far boxes are darker") {
  const PlotArea area{0, 0, 600, 600};
  const Range r{-1, 1};
  const View3D view({r, r, r}, -60, 30, area);
  const Lighting light(view);
  // The screen directions from the camera's own projection of the axes' ends.
  const auto screen = [&view](const Vec3& p) {
    return std::array<double, 2>{view.px(p), view.py(p)};
  };
  const Vec3 origin{};
  const Vec3 lit = light.toward_light();
  const auto at = screen(origin), toward = screen({lit[0], lit[1], lit[2]});

  SECTION("the light lies left of and above the centre, and in front of it") {
    CHECK(toward[0] < at[0] - 0.3 * view.scale());
    CHECK(toward[1] < at[1] - 0.3 * view.scale());
    CHECK(dot(lit, view.toward_viewer()) > 0.5);
  }
  SECTION("a surface facing the light is brighter than one facing away") {
    const LocalFrame facing{LocalShape::surface, lit};
    const Vec3 away_direction = unit({-lit[0], -lit[1], lit[2] + 2});
    const LocalFrame away{LocalShape::surface, away_direction};
    CHECK(light.face_shade(facing, 2, origin).brightness >
          light.face_shade(away, 2, origin).brightness + 0.2);
  }
  SECTION("the same surface is darker far from the viewer than near") {
    const LocalFrame f{LocalShape::surface, view.toward_viewer()};
    const Vec3 v = view.toward_viewer();
    const Vec3 near_point{0.8 * v[0], 0.8 * v[1], 0.8 * v[2]};
    const Vec3 far_point{-0.8 * v[0], -0.8 * v[1], -0.8 * v[2]};
    CHECK(light.face_shade(f, 0, near_point).brightness >
          light.face_shade(f, 0, far_point).brightness * 1.15);
  }
  SECTION("a surface is lit from its side toward the viewer, whichever way its normal points") {
    const LocalFrame f{LocalShape::surface, lit};
    const LocalFrame flipped{LocalShape::surface, {-lit[0], -lit[1], -lit[2]}};
    CHECK(light.face_shade(f, 1, origin).brightness ==
          light.face_shade(flipped, 1, origin).brightness);
  }
  SECTION("shaded colours stay in range, a highlight mixes toward white") {
    const Rgb red{0.8, 0.13, 0.13};
    const Rgb c = shaded(red, {0.5, 0.2});
    CHECK(c.r == Approx(0.4 + 0.6 * 0.2));
    CHECK(c.g == Approx(0.065 + 0.935 * 0.2));
    CHECK(shaded(red, {1, 0}) == red);
  }
}

TEST_CASE("point markers go to small groups of boxes, not to curves") {
  const auto square = [](double x, double y, double side, std::string_view type) {
    return Footprint{{x, y, x + side, y + side}, type};
  };

  SECTION("a lone cluster of touching boxes gets one marker at its centre") {
    const std::vector<Footprint> boxes = {square(100, 100, 3, "RPM"), square(103, 100, 3, "RPM"),
                                          square(101, 102, 3, "RPM")};
    const auto markers = point_markers(boxes, 400, 300);
    REQUIRE(markers.size() == 1);
    CHECK(markers[0].x == Approx(103));
    CHECK(markers[0].y == Approx(102.5));
    CHECK(markers[0].type == "RPM");
  }
  SECTION("boxes a pixel apart are one group, boxes farther apart two") {
    CHECK(point_markers({square(10, 10, 3, "IIM"), square(14, 10, 3, "IIM")}, 100, 100).size() ==
          1);
    CHECK(point_markers({square(10, 10, 3, "IIM"), square(30, 10, 3, "IIM")}, 100, 100).size() ==
          2);
  }
  SECTION("a chain of small boxes is a curve: no marker on it or on its type's stray pieces") {
    std::vector<Footprint> boxes;
    for (int i = 0; i < 40; ++i) boxes.push_back(square(50 + 2.5 * i, 80 + i, 3, "RI"));
    CHECK(point_markers(boxes, 400, 300).empty());
    boxes.push_back(square(300, 200, 3, "RI"));  // a piece of RI cut off by another type
    CHECK(point_markers(boxes, 400, 300).empty());
  }
  SECTION("a group narrower than the marker gets one, a group as wide none") {
    std::vector<Footprint> boxes;
    for (int i = 0; i < 3; ++i) boxes.push_back(square(50 + 2.5 * i, 80, 3, "RPM"));
    CHECK(point_markers(boxes, 400, 300).size() == 1);  // 8 pixels wide
    boxes.push_back(square(57.5, 80, 3, "RPM"));
    CHECK(point_markers(boxes, 400, 300).empty());  // 10.5 pixels wide
  }
  SECTION("a point on another type's curve gets its marker, drawn in type order") {
    std::vector<Footprint> boxes;
    for (int i = 0; i < 40; ++i) boxes.push_back(square(50 + 2.5 * i, 80, 3, "RI"));
    boxes.push_back(square(80, 80, 3, "IIM"));
    boxes.push_back(square(60, 80, 3, "RPM"));
    const auto markers = point_markers(boxes, 400, 300);
    REQUIRE(markers.size() == 2);
    CHECK(markers[0].type == "RPM");
    CHECK(markers[1].type == "IIM");  // most specific last: on top
  }
  SECTION("boxes off the page get no marker") {
    CHECK(point_markers({square(-50, 10, 3, "RPM"), square(10, 500, 3, "RPM")}, 100, 100).empty());
  }
}
