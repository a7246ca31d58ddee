// Where things land on the page: the plot area inside the image, the data-to-pixel map of
// 2-D plots and the camera of 3-D plots. Shared by the drawing code and the tests, which map
// known configurations to pixels with exactly these functions.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "projection.hpp"

namespace singplot {

/// Boxes are drawn at least this many pixels wide (around their centre) so that boxes of a
/// small sigma stay visible; the default of --min-box.
inline constexpr double kMinBoxPixels = 3.0;

struct PlotArea {
  double x = 0, y = 0, width = 1, height = 1;  // in pixels (points for SVG and PDF)
};

/// The plot area of a `width` x `height` image: margins for the title (top), tick labels
/// (left, bottom) and the legend (right).
inline PlotArea plot_area(double width, double height) {
  const double left = 75, right = 150, top = 40, bottom = 55;
  return {left, top, std::max(width - left - right, 10.0), std::max(height - top - bottom, 10.0)};
}

/// Data to pixels for 2-D plots: x grows to the right, y upwards.
struct Transform2D {
  Range x, y;
  PlotArea area;

  double px(double v) const { return area.x + (v - x.lo) / (x.hi - x.lo) * area.width; }
  double py(double v) const {
    return area.y + area.height - (v - y.lo) / (y.hi - y.lo) * area.height;
  }
};

using Vec3 = std::array<double, 3>;

inline double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The 3-D camera: an orthographic view of the data ranges scaled to the cube [-1, 1]^3,
/// seen from `azimuth` (about the third axis, from the first) and `elevation` (above the
/// plane of the first two), both in degrees; fitted so that the whole cube fills the area.
class View3D {
 public:
  View3D(const std::array<Range, 3>& ranges, double azimuth_deg, double elevation_deg,
         const PlotArea& area)
      : ranges_(ranges) {
    const double az = azimuth_deg * std::numbers::pi / 180,
                 el = elevation_deg * std::numbers::pi / 180;
    toward_viewer_ = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    right_ = {-std::sin(az), std::cos(az), 0};
    up_ = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
    double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c = {corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0, corner & 4 ? 1.0 : -1.0};
      lo_x = std::min(lo_x, dot(c, right_));
      hi_x = std::max(hi_x, dot(c, right_));
      lo_y = std::min(lo_y, dot(c, up_));
      hi_y = std::max(hi_y, dot(c, up_));
    }
    scale_ = std::min(area.width / (hi_x - lo_x), area.height / (hi_y - lo_y));
    centre_x_ = area.x + area.width / 2 - scale_ * (lo_x + hi_x) / 2;
    centre_y_ = area.y + area.height / 2 + scale_ * (lo_y + hi_y) / 2;
  }

  /// Data coordinates to the unit cube.
  Vec3 normalized(const Vec3& data) const {
    Vec3 n;
    for (int k = 0; k < 3; ++k)
      n[k] = 2 * (data[k] - ranges_[k].lo) / (ranges_[k].hi - ranges_[k].lo) - 1;
    return n;
  }
  /// Unit-cube point to pixels.
  double px(const Vec3& n) const { return centre_x_ + scale_ * dot(n, right_); }
  double py(const Vec3& n) const { return centre_y_ - scale_ * dot(n, up_); }
  /// Larger is nearer the viewer.
  double depth(const Vec3& n) const { return dot(n, toward_viewer_); }
  const Vec3& toward_viewer() const { return toward_viewer_; }
  /// Pixels per unit of the cube.
  double scale() const { return scale_; }

 private:
  std::array<Range, 3> ranges_;
  Vec3 toward_viewer_{}, right_{}, up_{};
  double scale_ = 1, centre_x_ = 0, centre_y_ = 0;
};

}  // namespace singplot
