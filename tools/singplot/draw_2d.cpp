// 2-D plots: boxes as filled rectangles in the plot area, markers for sets that are points at
// the plot's scale, then the frame, ticks and labels.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "decorations.hpp"
#include "draw.hpp"
#include "markers.hpp"

namespace singplot {
namespace {

/// [a, b] in pixels widened around its centre to at least `min` pixels.
std::pair<double, double> at_least(double a, double b, double min) {
  if (a > b) std::swap(a, b);
  if (b - a >= min) return {a, b};
  const double c = (a + b) / 2;
  return {c - min / 2, c + min / 2};
}

/// Clamps a pixel coordinate so that infinite sides stay drawable.
double clamp_pixel(double v, double lo, double hi) {
  if (std::isnan(v)) return lo;
  return std::clamp(v, lo - 10, hi + 10);
}

/// The rectangle box `b` is drawn as, in pixels: widened to the minimum size and clamped near
/// the plot area.
PixelRect box_rect(const ProjectedBox& b, const Plot& plot, const Transform2D& t) {
  const double x0 = t.area.x, x1 = t.area.x + t.area.width;
  const double y0 = t.area.y, y1 = t.area.y + t.area.height;
  const auto [left, right] =
      at_least(clamp_pixel(t.px(b.sides[0].lo), x0, x1), clamp_pixel(t.px(b.sides[0].hi), x0, x1),
               plot.min_box_pixels);
  const auto [top, bottom] =
      at_least(clamp_pixel(t.py(b.sides[1].hi), y0, y1), clamp_pixel(t.py(b.sides[1].lo), y0, y1),
               plot.min_box_pixels);
  return {left, top, right, bottom};
}

void clip_to_area(cairo_t* cr, const PlotArea& a) {
  cairo_rectangle(cr, a.x, a.y, a.width, a.height);
  cairo_clip(cr);
}

void draw_boxes(cairo_t* cr, const Plot& plot, const Transform2D& t) {
  cairo_save(cr);
  clip_to_area(cr, t.area);
  // Crisp, unblended rectangles: exact colours, and no seams between neighbouring boxes.
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (const ProjectedBox* b : drawing_order(plot.boxes)) {
    const PixelRect r = box_rect(*b, plot, t);
    set_rgb(cr, plot.palette.color(b->deciding));
    cairo_rectangle(cr, r.left, r.top, r.right - r.left, r.bottom - r.top);
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

/// Sets that are points at this scale, as markers over the boxes.
void draw_point_markers(cairo_t* cr, const Plot& plot, const Transform2D& t) {
  std::vector<Footprint> footprints;
  footprints.reserve(plot.boxes.size());
  for (const ProjectedBox& b : plot.boxes) footprints.push_back({box_rect(b, plot, t), b.deciding});
  const auto markers = point_markers(footprints, static_cast<int>(std::ceil(plot.width)),
                                     static_cast<int>(std::ceil(plot.height)));
  cairo_save(cr);
  clip_to_area(cr, t.area);
  draw_markers(cr, markers, plot.palette);
  cairo_restore(cr);
}

/// The polylines of --path: black bars with white joints, over the boxes.
void draw_paths(cairo_t* cr, const Plot& plot, const Transform2D& t) {
  cairo_save(cr);
  clip_to_area(cr, t.area);
  cairo_set_line_width(cr, 3);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& path : plot.paths) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double x = t.px(path[k][0]), y = t.py(path[k][1]);
      k == 0 ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.5);
    for (const auto& p : path) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, t.px(p[0]), t.py(p[1]), 4, 0, 2 * std::numbers::pi);
    }
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 3);
  }
  cairo_restore(cr);
}

void draw_axes(cairo_t* cr, const Plot& plot, const Transform2D& t) {
  const PlotArea& a = t.area;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, a.x - 0.5, a.y - 0.5, a.width + 1, a.height + 1);
  cairo_stroke(cr);
  for (double v : nice_ticks(t.x)) {
    const double x = t.px(v);
    cairo_move_to(cr, x, a.y + a.height + 0.5);
    cairo_line_to(cr, x, a.y + a.height + 6);
    cairo_stroke(cr);
    draw_text(cr, tick_label(v, t.x), x, a.y + a.height + 9, 0.5, 0, 11);
  }
  for (double v : nice_ticks(t.y)) {
    const double y = t.py(v);
    cairo_move_to(cr, a.x - 0.5, y);
    cairo_line_to(cr, a.x - 6, y);
    cairo_stroke(cr);
    draw_text(cr, tick_label(v, t.y), a.x - 9, y, 1, 0.5, 11);
  }
  draw_text(cr, axis_label(plot.axes[0], plot.degrees), a.x + a.width / 2, a.y + a.height + 30, 0.5,
            0, 13);
  cairo_save(cr);
  cairo_translate(cr, 14, a.y + a.height / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  draw_text(cr, axis_label(plot.axes[1], plot.degrees), 0, 0, 0.5, 0, 13);
  cairo_restore(cr);
}

}  // namespace

void draw_2d(cairo_t* cr, const Plot& plot) {
  const Transform2D t{plot.ranges[0], plot.ranges[1], plot_area(plot.width, plot.height)};
  draw_boxes(cr, plot, t);
  draw_point_markers(cr, plot, t);
  draw_paths(cr, plot, t);
  draw_axes(cr, plot, t);
  draw_legend(cr, plot, t.area);
  draw_title(cr, plot);
}

}  // namespace singplot
