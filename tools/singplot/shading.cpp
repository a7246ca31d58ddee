// Local shapes by PCA of box centres binned in a dense uniform grid, and Lambert lighting with
// an ambient term, a highlight and a depth cue, for the shaded boxes of 3-D plots.
#include "shading.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace singplot {
namespace {

// The light comes from the viewer's upper left, 48 degrees off the line of sight (up and left
// 0.8 each for 1 toward the viewer): a surface facing the viewer shows at 0.83 of its colour,
// which leaves room above it (faces turned to the light) and below (turned away).
constexpr double kLightOffset = 0.8;
constexpr double kAmbient = 0.3, kDiffuse = 0.8;
// A white Blinn-Phong highlight, broad enough to show on the large, nearly flat sheets of
// a singularity surface.
constexpr double kSpecular = 0.3, kShininess = 15;
// Surfaces keep a trace of their boxes' faces: this share of a face's brightness comes from
// the face's own orientation.
constexpr double kFaceShare = 0.1;
// The cube's farthest corner is this much darker than its nearest: depth without hiding.
constexpr double kDepthFade = 0.3;
// Variance ratios that make a neighbourhood a curve (one large variance) or a surface (one
// small one). Along and across a strip of length L and width w the variances are in the ratio
// L^2 : w^2, 25 or more for a neighbourhood of 2.5 boxes' radius (shading_radius), so these
// leave room for the staircases that boxes make of slanted surfaces.
constexpr double kCurveRatio = 0.1, kSurfaceRatio = 0.2;
// Fewer boxes than this give no stable plane.
constexpr double kMinNeighbours = 4;
constexpr int kMaxCellsPerAxis = 128;

Vec3 scaled(const Vec3& v, double s) {
  return {v[0] * s, v[1] * s, v[2] * s};
}
Vec3 plus(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 minus(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double norm(const Vec3& v) {
  return std::sqrt(dot(v, v));
}
Vec3 unit(const Vec3& v) {
  return scaled(v, 1 / norm(v));
}

/// Count, sum and sum of outer products of a set of points: enough for their mean and
/// covariance, and additive, so cells combine without revisiting their points.
struct Moments {
  double count = 0;
  Vec3 sum{};
  Mat3 squares{};

  void add(const Vec3& p) {
    count += 1;
    sum = plus(sum, p);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) squares[i][j] += p[i] * p[j];
  }
  void add(const Moments& other) {
    count += other.count;
    sum = plus(sum, other.sum);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) squares[i][j] += other.squares[i][j];
  }
  Vec3 mean() const { return scaled(sum, 1 / count); }
  Mat3 covariance() const {
    const Vec3 m = mean();
    Mat3 c{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c[i][j] = squares[i][j] / count - m[i] * m[j];
    return c;
  }
};

LocalFrame classify(const Moments& neighbourhood) {
  if (neighbourhood.count < kMinNeighbours) return {};
  const SymmetricEigen e = symmetric_eigen(neighbourhood.covariance());
  const double small = std::max(e.values[0], 0.0), middle = std::max(e.values[1], 0.0),
               large = e.values[2];
  if (!(large > 0)) return {};
  if (middle < kCurveRatio * large) return {LocalShape::curve, e.vectors[2]};
  if (small < kSurfaceRatio * middle) return {LocalShape::surface, e.vectors[0]};
  return {};
}

/// A dense grid over the points' bounding box: a cell per slot, created when a point falls in.
class CellGrid {
 public:
  CellGrid(const std::vector<Vec3>& points, double cell_size) : size_(cell_size) {
    lo_ = hi_ = points.front();
    for (const Vec3& p : points)
      for (int k = 0; k < 3; ++k) {
        lo_[k] = std::min(lo_[k], p[k]);
        hi_[k] = std::max(hi_[k], p[k]);
      }
    const double extent = std::max({hi_[0] - lo_[0], hi_[1] - lo_[1], hi_[2] - lo_[2]});
    size_ = std::max(size_, extent / (kMaxCellsPerAxis - 1));
    for (int k = 0; k < 3; ++k) dims_[k] = static_cast<int>((hi_[k] - lo_[k]) / size_) + 1;
    slots_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2], -1);
    point_cells_.reserve(points.size());
    for (const Vec3& p : points) point_cells_.push_back(insert(p));
  }

  const std::vector<Moments>& cells() const { return cells_; }
  /// The cell of each point, in the order given.
  const std::vector<int>& point_cells() const { return point_cells_; }

  /// The moments of every cell whose mean lies within `radius` of cell `c`'s mean.
  Moments neighbourhood(int c, double radius) const {
    const Vec3 centre = cells_[static_cast<std::size_t>(c)].mean();
    const std::array<int, 3>& at = coords_[static_cast<std::size_t>(c)];
    const int reach = static_cast<int>(std::ceil(radius / size_));
    Moments total;
    for (int z = std::max(at[2] - reach, 0); z <= std::min(at[2] + reach, dims_[2] - 1); ++z)
      for (int y = std::max(at[1] - reach, 0); y <= std::min(at[1] + reach, dims_[1] - 1); ++y)
        for (int x = std::max(at[0] - reach, 0); x <= std::min(at[0] + reach, dims_[0] - 1); ++x) {
          const int other = slots_[slot({x, y, z})];
          if (other < 0) continue;
          const Moments& m = cells_[static_cast<std::size_t>(other)];
          if (norm(minus(m.mean(), centre)) <= radius) total.add(m);
        }
    return total;
  }

 private:
  std::size_t slot(const std::array<int, 3>& at) const {
    return (static_cast<std::size_t>(at[2]) * dims_[1] + at[1]) * dims_[0] + at[0];
  }

  int insert(const Vec3& p) {
    std::array<int, 3> at{};
    for (int k = 0; k < 3; ++k)
      at[k] = std::min(static_cast<int>((p[k] - lo_[k]) / size_), dims_[k] - 1);
    int& id = slots_[slot(at)];
    if (id < 0) {
      id = static_cast<int>(cells_.size());
      cells_.emplace_back();
      coords_.push_back(at);
    }
    // Relative to the grid's corner, so the squares keep their precision.
    cells_[static_cast<std::size_t>(id)].add(minus(p, lo_));
    return id;
  }

  double size_;
  Vec3 lo_{}, hi_{};
  std::array<int, 3> dims_{};
  std::vector<int> slots_;
  std::vector<Moments> cells_;
  std::vector<std::array<int, 3>> coords_;
  std::vector<int> point_cells_;
};

}  // namespace

SymmetricEigen symmetric_eigen(const Mat3& m) {
  Mat3 a = m;
  Mat3 v = {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  for (int sweep = 0; sweep < 32; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diagonal = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-30 * diagonal || off == 0) break;
    constexpr std::array<std::array<int, 2>, 3> kPairs = {{{0, 1}, {0, 2}, {1, 2}}};
    for (const auto& pq : kPairs) {
      const int p = pq[0], q = pq[1];
      if (a[p][q] == 0) continue;
      // The rotation that zeroes a[p][q] (Numerical Recipes' jacobi, the smaller angle).
      const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
      const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
      const double c = 1 / std::sqrt(t * t + 1), s = t * c;
      for (int k = 0; k < 3; ++k) {
        const double kp = a[k][p], kq = a[k][q];
        a[k][p] = c * kp - s * kq;
        a[k][q] = s * kp + c * kq;
      }
      for (int k = 0; k < 3; ++k) {
        const double pk = a[p][k], qk = a[q][k];
        a[p][k] = c * pk - s * qk;
        a[q][k] = s * pk + c * qk;
      }
      for (int k = 0; k < 3; ++k) {
        const double kp = v[k][p], kq = v[k][q];
        v[k][p] = c * kp - s * kq;
        v[k][q] = s * kp + c * kq;
      }
    }
  }
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&a](int i, int j) { return a[i][i] < a[j][j]; });
  SymmetricEigen e;
  for (int i = 0; i < 3; ++i) {
    const int col = order[static_cast<std::size_t>(i)];
    e.values[i] = a[col][col];
    e.vectors[i] = {v[0][col], v[1][col], v[2][col]};
  }
  return e;
}

std::vector<LocalFrame> local_frames(const std::vector<Vec3>& points, double radius) {
  std::vector<LocalFrame> frames(points.size());
  if (points.empty() || !(radius > 0)) return frames;
  const CellGrid grid(points, radius / 3);
  std::vector<LocalFrame> cell_frames;
  cell_frames.reserve(grid.cells().size());
  for (std::size_t c = 0; c < grid.cells().size(); ++c)
    cell_frames.push_back(classify(grid.neighbourhood(static_cast<int>(c), radius)));
  for (std::size_t i = 0; i < points.size(); ++i)
    frames[i] = cell_frames[static_cast<std::size_t>(grid.point_cells()[i])];
  return frames;
}

double shading_radius(double typical_side, double pixels_per_unit, double min_box_pixels) {
  const double side = std::max(typical_side, min_box_pixels / pixels_per_unit);
  return std::clamp(8 / pixels_per_unit, 2.5 * side, 6 * side);
}

std::vector<LocalFrame> box_frames(const std::vector<Vec3>& centres, std::vector<double> sides,
                                   double pixels_per_unit, double min_box_pixels) {
  if (sides.empty()) return {};
  const auto middle = sides.begin() + static_cast<long>(sides.size() / 2);
  std::nth_element(sides.begin(), middle, sides.end());
  return local_frames(centres, shading_radius(*middle, pixels_per_unit, min_box_pixels));
}

Lighting::Lighting(const View3D& view) : toward_viewer_(view.toward_viewer()) {
  // The screen's right and up directions in cube coordinates, from how the axes project.
  const Vec3 origin{};
  Vec3 right{}, up{};
  for (int k = 0; k < 3; ++k) {
    Vec3 axis{};
    axis[k] = 1;
    right[k] = (view.px(axis) - view.px(origin)) / view.scale();
    up[k] = (view.py(origin) - view.py(axis)) / view.scale();
  }
  toward_light_ = unit(plus(toward_viewer_, scaled(minus(up, right), kLightOffset)));
  halfway_ = unit(plus(toward_light_, toward_viewer_));
  nearest_depth_ =
      std::abs(toward_viewer_[0]) + std::abs(toward_viewer_[1]) + std::abs(toward_viewer_[2]);
}

Vec3 Lighting::face_normal(int axis) const {
  Vec3 n{};
  n[axis] = toward_viewer_[axis] < 0 ? -1 : 1;
  return n;
}

Vec3 Lighting::lit_normal(const LocalFrame& frame, int axis) const {
  switch (frame.shape) {
    case LocalShape::surface:
      return dot(frame.direction, toward_viewer_) < 0 ? scaled(frame.direction, -1)
                                                      : frame.direction;
    case LocalShape::curve:
      // A curve is a line at the plot's scale, not a tube one could see the sides of (lit as
      // one, its stretches along the light went black): a ribbon facing the viewer, whose
      // shade tells depth only.
      return toward_viewer_;
    case LocalShape::other:
      break;
  }
  return face_normal(axis);
}

Shade Lighting::face_shade(const LocalFrame& frame, int axis, const Vec3& centre) const {
  const Vec3 n = lit_normal(frame, axis);
  double b = kAmbient + kDiffuse * std::max(dot(n, toward_light_), 0.0);
  if (frame.shape != LocalShape::other)
    b *= 1 - kFaceShare + kFaceShare * std::max(dot(face_normal(axis), toward_light_), 0.0);
  const double highlight = kSpecular * std::pow(std::max(dot(n, halfway_), 0.0), kShininess);
  const double far_share =
      std::clamp((nearest_depth_ - dot(centre, toward_viewer_)) / (2 * nearest_depth_), 0.0, 1.0);
  const double fade = 1 - kDepthFade * far_share;
  return {std::clamp(b * fade, 0.0, 1.0), std::clamp(highlight * fade, 0.0, 1.0)};
}

Rgb shaded(const Rgb& base, const Shade& shade) {
  const auto channel = [&shade](double c) {
    return c * shade.brightness + (1 - c * shade.brightness) * shade.highlight;
  };
  return {channel(base.r), channel(base.g), channel(base.b)};
}

}  // namespace singplot
