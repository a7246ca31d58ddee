// Ticks, labels, title and legend, common to the 2-D and 3-D plots.
#include "decorations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace singplot {

std::vector<double> nice_ticks(const Range& range, int target) {
  const double span = range.hi - range.lo;
  if (!(span > 0) || !std::isfinite(span)) return {};
  const double raw = span / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(range.lo / step) * step; t <= range.hi + 1e-9 * span; t += step)
    ticks.push_back(std::abs(t) < 1e-9 * span ? 0.0 : t);
  return ticks;
}

std::string tick_label(double value, const Range& range) {
  if (std::abs(value) < 1e-9 * (range.hi - range.lo)) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string axis_label(const Axis& axis, bool degrees) {
  if (!axis.angle) return axis.name;
  return axis.name + (degrees ? " (deg)" : " (rad)");
}

void draw_text(cairo_t* cr, const std::string& text, double x, double y, double ax, double ay,
               double size) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  // Anchor on the ink box, so centred labels look centred whatever their glyphs.
  cairo_move_to(cr, x - e.x_bearing - ax * e.width, y - e.y_bearing - ay * e.height);
  cairo_show_text(cr, text.c_str());
}

void draw_title(cairo_t* cr, const Plot& plot) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  draw_text(cr, plot.title, plot.width / 2, 12, 0.5, 0, 15);
}

void set_rgb(cairo_t* cr, const Rgb& c, double factor) {
  cairo_set_source_rgb(cr, c.r * factor, c.g * factor, c.b * factor);
}

std::vector<const ProjectedBox*> drawing_order(const std::vector<ProjectedBox>& boxes) {
  std::vector<const ProjectedBox*> order;
  for (const ProjectedBox& b : boxes) order.push_back(&b);
  std::stable_sort(order.begin(), order.end(), [](const ProjectedBox* a, const ProjectedBox* b) {
    return type_rank(a->deciding) < type_rank(b->deciding);
  });
  return order;
}

void draw_legend(cairo_t* cr, const Plot& plot, const PlotArea& area) {
  std::set<std::string> present;
  for (const ProjectedBox& b : plot.boxes) present.insert(b.deciding);
  std::vector<std::string> entries(present.begin(), present.end());
  std::stable_sort(entries.begin(), entries.end(), [](const std::string& a, const std::string& b) {
    return type_rank(a) > type_rank(b);  // most specific at the top
  });
  const double x = area.x + area.width + 20;
  double y = area.y + 5;
  for (const std::string& type : entries) {
    set_rgb(cr, plot.palette.color(type));
    cairo_rectangle(cr, x, y, 14, 14);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, type.empty() ? "(no type)" : type, x + 20, y + 7, 0, 0.5);
    y += 22;
  }
  if (plot.boxes.empty()) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, "no boxes", x, y + 7, 0, 0.5);
  }
}

}  // namespace singplot
