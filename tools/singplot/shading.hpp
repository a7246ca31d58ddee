// Shading of 3-D plots: the local shape of a set around each box (a piece of surface, of curve,
// or neither) from its neighbours' centres, and a box face's brightness under one light.
#pragma once

#include <array>
#include <vector>

#include "colors.hpp"
#include "plot_transform.hpp"

namespace singplot {

using Mat3 = std::array<Vec3, 3>;

/// The eigen decomposition of a symmetric 3x3 matrix: values ascending, vectors[i] the unit
/// eigenvector of values[i].
struct SymmetricEigen {
  Vec3 values{};
  Mat3 vectors{};
};

/// Cyclic Jacobi rotations: exact to rounding for the small symmetric matrices of PCA.
SymmetricEigen symmetric_eigen(const Mat3& m);

enum class LocalShape { surface, curve, other };

struct LocalFrame {
  LocalShape shape = LocalShape::other;
  Vec3 direction{};  // a surface's unit normal or a curve's unit tangent; unused for other
};

/// The shape of the set of `points` around each of them: the principal axes of the points
/// within about `radius` (one flat variance: a surface; two: a curve; none or too few
/// neighbours: other). Points are binned in a uniform grid of cells of a third of the radius
/// (at most 128 per axis) and every point of a cell takes its cell's frame, so the cost is
/// linear in the number of points.
std::vector<LocalFrame> local_frames(const std::vector<Vec3>& points, double radius);

/// The neighbourhood radius for local_frames in cube units: about 8 pixels, but at least
/// 2.5 boxes (of side `typical_side`, or the drawn minimum) and at most 6, so a neighbourhood
/// holds enough boxes for a stable normal and not so many that it blurs the shape.
double shading_radius(double typical_side, double pixels_per_unit, double min_box_pixels);

/// How a face is lit: its colour times `brightness`, then mixed toward white by `highlight`.
struct Shade {
  double brightness = 1;
  double highlight = 0;
};

/// A colour as lit by `shade`.
Rgb shaded(const Rgb& base, const Shade& shade);

/// The frames of one set's boxes (their centres and largest sides, in cube units) on a page of
/// `pixels_per_unit`: local_frames within the shading_radius of the median side, which a few
/// frame-wide boxes (an unbounded side clamped) do not move. The pictures and the --html page
/// both light their boxes by these.
std::vector<LocalFrame> box_frames(const std::vector<Vec3>& centres, std::vector<double> sides,
                                   double pixels_per_unit, double min_box_pixels);

/// One light at the viewer's upper left, an ambient term and a depth cue (far boxes darker).
class Lighting {
 public:
  explicit Lighting(const View3D& view);

  /// The shade of the visible face normal to `axis` of a box centred at `centre` (cube
  /// coordinates) whose set has `frame` there: Lambert plus ambient brightness and a Blinn-Phong
  /// highlight, both fading with depth. Surfaces and curves are lit by their own normal, a
  /// little modulated by the face's; other boxes by each face's normal.
  Shade face_shade(const LocalFrame& frame, int axis, const Vec3& centre) const;

  /// The unit normal a frame is lit by: a surface's turned toward the viewer; for a curve,
  /// the direction toward the viewer; for `other`, the face's (toward the viewer).
  Vec3 lit_normal(const LocalFrame& frame, int axis) const;

  const Vec3& toward_light() const { return toward_light_; }

 private:
  Vec3 face_normal(int axis) const;

  Vec3 toward_viewer_{}, toward_light_{}, halfway_{};
  double nearest_depth_ = 1;  // of the cube's corners; the farthest is its negative
};

}  // namespace singplot
