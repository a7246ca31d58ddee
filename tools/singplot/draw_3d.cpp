// 3-D plots: the visible faces of every box, lit by the local shape of its set (shading.hpp)
// and painted far to near (painter's algorithm, boxes sorted by the depth of their centre),
// inside a cube with ticks; sets that are points at the plot's scale get markers on top.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string_view>
#include <utility>

#include "decorations.hpp"
#include "draw.hpp"
#include "markers.hpp"
#include "shading.hpp"

namespace singplot {
namespace {

struct CubeBox {
  Vec3 lo, hi;  // in the unit cube
  const ProjectedBox* source;
  int rank = 0;        // of its deciding type: the layer it is painted in
  double depth = 0;    // of its centre, larger nearer
  LocalFrame frame{};  // the shape of its set around it

  Vec3 centre() const { return {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2}; }
  double largest_side() const { return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}); }
};

/// The box in cube coordinates, each side widened to at least `min_pixels` on screen and
/// infinite sides clamped to the cube.
CubeBox to_cube(const ProjectedBox& b, const View3D& view, double min_pixels) {
  const Vec3 lo = view.normalized({b.sides[0].lo, b.sides[1].lo, b.sides[2].lo});
  const Vec3 hi = view.normalized({b.sides[0].hi, b.sides[1].hi, b.sides[2].hi});
  CubeBox c{lo, hi, &b, type_rank(b.deciding), 0, {}};
  const double min_side = min_pixels / view.scale();
  for (int k = 0; k < 3; ++k) {
    c.lo[k] = std::clamp(std::isnan(c.lo[k]) ? -1.0 : c.lo[k], -1.05, 1.05);
    c.hi[k] = std::clamp(std::isnan(c.hi[k]) ? 1.0 : c.hi[k], -1.05, 1.05);
    if (c.hi[k] - c.lo[k] < min_side) {
      const double m = (c.lo[k] + c.hi[k]) / 2;
      c.lo[k] = m - min_side / 2;
      c.hi[k] = m + min_side / 2;
    }
  }
  c.depth = view.depth(c.centre());
  return c;
}

void path_polygon(cairo_t* cr, const View3D& view, const std::array<Vec3, 4>& corners) {
  cairo_move_to(cr, view.px(corners[0]), view.py(corners[0]));
  for (int i = 1; i < 4; ++i) cairo_line_to(cr, view.px(corners[i]), view.py(corners[i]));
  cairo_close_path(cr);
}

/// The face of box `c` normal to axis k on side `high`, as four corners in order.
std::array<Vec3, 4> face(const CubeBox& c, int k, bool high) {
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  std::array<Vec3, 4> f;
  const double uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    f[i][k] = high ? c.hi[k] : c.lo[k];
    f[i][u] = uv[i][0] ? c.hi[u] : c.lo[u];
    f[i][v] = uv[i][1] ? c.hi[v] : c.lo[v];
  }
  return f;
}

/// The outline of the box's three visible faces: the six corners around the one nearest the
/// viewer, each reached from it by flipping one or two coordinates, in turn.
void path_silhouette(cairo_t* cr, const View3D& view, const CubeBox& c) {
  const Vec3& v = view.toward_viewer();
  Vec3 nearest{};
  for (int k = 0; k < 3; ++k) nearest[k] = v[k] > 0 ? c.hi[k] : c.lo[k];
  constexpr std::array<std::array<bool, 3>, 6> kFlips = {{{true, false, false},
                                                          {true, true, false},
                                                          {false, true, false},
                                                          {false, true, true},
                                                          {false, false, true},
                                                          {true, false, true}}};
  for (std::size_t i = 0; i < kFlips.size(); ++i) {
    Vec3 p = nearest;
    for (int k = 0; k < 3; ++k)
      if (kFlips[i][static_cast<std::size_t>(k)]) p[k] = v[k] > 0 ? c.lo[k] : c.hi[k];
    i == 0 ? cairo_move_to(cr, view.px(p), view.py(p)) : cairo_line_to(cr, view.px(p), view.py(p));
  }
  cairo_close_path(cr);
}

/// Boxes this small on the page show no faces one could tell apart: of a surface or curve,
/// they are drawn as one silhouette in the mean of their faces' shades, six times fewer
/// cairo calls for the large sets such boxes make.
constexpr double kSilhouettePixels = 4.5;

void draw_box(cairo_t* cr, const Plot& plot, const View3D& view, const Lighting& light,
              const CubeBox& c) {
  const Rgb base = plot.palette.color(c.source->deciding);
  // Black would hide its shading: dark colours are drawn as a dark grey, with lighter edges.
  const bool dark = base.r + base.g + base.b < 0.3;
  const Rgb fill = dark ? Rgb{0.3, 0.3, 0.3} : base;
  const Rgb edge = dark ? Rgb{0.6, 0.6, 0.6} : base;
  const Vec3 centre = c.centre();
  if (c.frame.shape != LocalShape::other && c.largest_side() * view.scale() <= kSilhouettePixels) {
    Shade mean{0, 0};
    for (int k = 0; k < 3; ++k) {
      const Shade s = light.face_shade(c.frame, k, centre);
      mean = {mean.brightness + s.brightness / 3, mean.highlight + s.highlight / 3};
    }
    path_silhouette(cr, view, c);
    set_rgb(cr, shaded(fill, mean));
    cairo_fill(cr);
    return;
  }
  for (int k = 0; k < 3; ++k) {
    // Of the two faces normal to axis k, only the one facing the viewer is visible.
    const double facing = view.toward_viewer()[k];
    if (std::abs(facing) < 1e-12) continue;
    const Shade shade = light.face_shade(c.frame, k, centre);
    path_polygon(cr, view, face(c, k, facing > 0));
    set_rgb(cr, shaded(fill, shade));
    cairo_fill_preserve(cr);
    // Edges follow the face's shade, so small boxes keep the shading of their set.
    set_rgb(cr, shaded(edge, shade), 0.8);
    cairo_stroke(cr);
  }
}

/// Each box's frame, from the boxes of its own deciding type: each type is a set of its own.
void assign_frames(std::vector<CubeBox>& boxes, const View3D& view, double min_box_pixels) {
  std::map<std::string_view, std::vector<std::size_t>> by_type;
  for (std::size_t i = 0; i < boxes.size(); ++i) by_type[boxes[i].source->deciding].push_back(i);
  for (const auto& entry : by_type) {
    const std::vector<std::size_t>& members = entry.second;
    std::vector<Vec3> centres;
    std::vector<double> sides;
    centres.reserve(members.size());
    sides.reserve(members.size());
    for (const std::size_t i : members) {
      centres.push_back(boxes[i].centre());
      sides.push_back(boxes[i].largest_side());
    }
    const std::vector<LocalFrame> frames =
        box_frames(centres, std::move(sides), view.scale(), min_box_pixels);
    for (std::size_t j = 0; j < members.size(); ++j) boxes[members[j]].frame = frames[j];
  }
}

/// The boxes' footprints on the page: the bounding rectangles of their corners.
std::vector<Footprint> footprints(const std::vector<CubeBox>& boxes, const View3D& view) {
  std::vector<Footprint> result;
  result.reserve(boxes.size());
  for (const CubeBox& c : boxes) {
    PixelRect r{1e300, 1e300, -1e300, -1e300};
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p = {corner & 1 ? c.hi[0] : c.lo[0], corner & 2 ? c.hi[1] : c.lo[1],
                      corner & 4 ? c.hi[2] : c.lo[2]};
      r = {std::min(r.left, view.px(p)), std::min(r.top, view.py(p)), std::max(r.right, view.px(p)),
           std::max(r.bottom, view.py(p))};
    }
    result.push_back({r, c.source->deciding});
  }
  return result;
}

/// The boxes in cube coordinates with their frames, in the painter's order: one layer per type
/// rank, far boxes first within a layer, and each more specific layer over the previous, so
/// that singularities (which lie on the C-space) are never hidden behind C-space boxes.
std::vector<CubeBox> painting_order(const Plot& plot, const View3D& view) {
  std::vector<CubeBox> boxes;
  boxes.reserve(plot.boxes.size());
  for (const ProjectedBox& b : plot.boxes) boxes.push_back(to_cube(b, view, plot.min_box_pixels));
  assign_frames(boxes, view, plot.min_box_pixels);
  std::stable_sort(boxes.begin(), boxes.end(), [](const CubeBox& a, const CubeBox& b) {
    return a.rank != b.rank ? a.rank < b.rank : a.depth < b.depth;
  });
  return boxes;
}

/// One edge of the cube parallel to axis k, given the other two coordinates (each -1 or 1).
std::array<Vec3, 2> cube_edge(int k, double a, double b) {
  Vec3 p{}, q{};
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  p[k] = -1;
  q[k] = 1;
  p[u] = q[u] = a;
  p[v] = q[v] = b;
  return {p, q};
}

/// The edge carrying axis k's ticks: for the two horizontal axes, the bottom edge nearest the
/// viewer; for the vertical one, the leftmost on screen.
std::array<Vec3, 2> tick_edge(const View3D& view, int k) {
  std::array<Vec3, 2> best{};
  double best_score = -1e300;
  for (double a : {-1.0, 1.0})
    for (double b : {-1.0, 1.0}) {
      const auto e = cube_edge(k, a, b);
      const Vec3 mid = {(e[0][0] + e[1][0]) / 2, (e[0][1] + e[1][1]) / 2, (e[0][2] + e[1][2]) / 2};
      double score;
      if (k == 2) {
        score = -view.px(mid);
      } else {
        if (mid[2] > 0) continue;  // top edges never carry ticks
        score = view.depth(mid);
      }
      if (score > best_score) {
        best_score = score;
        best = e;
      }
    }
  return best;
}

void draw_cube(cairo_t* cr, const View3D& view) {
  cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
  cairo_set_line_width(cr, 0.8);
  for (int k = 0; k < 3; ++k)
    for (double a : {-1.0, 1.0})
      for (double b : {-1.0, 1.0}) {
        const auto e = cube_edge(k, a, b);
        cairo_move_to(cr, view.px(e[0]), view.py(e[0]));
        cairo_line_to(cr, view.px(e[1]), view.py(e[1]));
      }
  cairo_stroke(cr);
}

void draw_ticks(cairo_t* cr, const Plot& plot, const View3D& view, const PlotArea& area) {
  const double cx = area.x + area.width / 2, cy = area.y + area.height / 2;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  for (int k = 0; k < 3; ++k) {
    const auto e = tick_edge(view, k);
    cairo_move_to(cr, view.px(e[0]), view.py(e[0]));
    cairo_line_to(cr, view.px(e[1]), view.py(e[1]));
    cairo_stroke(cr);
    // Labels go outwards: away from the centre of the plot area.
    const double mx = (view.px(e[0]) + view.px(e[1])) / 2 - cx;
    const double my = (view.py(e[0]) + view.py(e[1])) / 2 - cy;
    const double len = std::max(std::hypot(mx, my), 1e-9);
    const double ox = mx / len, oy = my / len;
    const Range& r = plot.ranges[static_cast<std::size_t>(k)];
    for (double v : nice_ticks(r, 5)) {
      Vec3 p = e[0];
      p[k] = 2 * (v - r.lo) / (r.hi - r.lo) - 1;
      const double x = view.px(p), y = view.py(p);
      cairo_move_to(cr, x, y);
      cairo_line_to(cr, x + 5 * ox, y + 5 * oy);
      cairo_stroke(cr);
      draw_text(cr, tick_label(v, r), x + 16 * ox, y + 14 * oy, 0.5, 0.5, 10);
    }
    Vec3 end = e[1];
    end[k] = 1.15;
    draw_text(cr, axis_label(plot.axes[static_cast<std::size_t>(k)], plot.degrees),
              view.px(end) + 30 * ox, view.py(end) + 24 * oy, 0.5, 0.5, 13);
  }
}

}  // namespace

void draw_3d(cairo_t* cr, const Plot& plot) {
  PlotArea area = plot_area(plot.width, plot.height);
  // Room for the tick labels and axis names around the cube.
  area = {area.x + 30, area.y + 25, area.width - 60, area.height - 50};
  const View3D view({plot.ranges[0], plot.ranges[1], plot.ranges[2]}, plot.azimuth, plot.elevation,
                    area);
  draw_cube(cr, view);
  const std::vector<CubeBox> boxes = painting_order(plot, view);
  cairo_set_line_width(cr, 0.4);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const Lighting light(view);
  for (const CubeBox& c : boxes) draw_box(cr, plot, view, light, c);
  draw_markers(cr,
               point_markers(footprints(boxes, view), static_cast<int>(std::ceil(plot.width)),
                             static_cast<int>(std::ceil(plot.height))),
               plot.palette);
  draw_ticks(cr, plot, view, area);
  draw_legend(cr, plot, plot_area(plot.width, plot.height));
  draw_title(cr, plot);
}

}  // namespace singplot
