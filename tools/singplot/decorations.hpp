// What 2-D and 3-D plots share around the boxes: text, tick positions, axis labels, the
// title and the legend.
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "draw.hpp"
#include "plot_transform.hpp"

namespace singplot {

/// About `target` round tick values (1, 2 or 5 times a power of ten apart) inside `range`.
std::vector<double> nice_ticks(const Range& range, int target = 6);

/// A tick value as text: short, and exactly "0" near zero.
std::string tick_label(double value, const Range& range);

/// The axis name with its unit for angles: "tA (deg)" or "tA (rad)".
std::string axis_label(const Axis& axis, bool degrees);

/// Draws `text` with its anchor point at (x, y); ax and ay in [0, 1] place the anchor from
/// the text's left and top (0.5, 0.5 centres it).
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double ax, double ay,
               double size = 12);

void draw_title(cairo_t* cr, const Plot& plot);

/// One swatch per deciding type present, most specific last, right of the plot area.
void draw_legend(cairo_t* cr, const Plot& plot, const PlotArea& area);

void set_rgb(cairo_t* cr, const Rgb& c, double factor = 1.0);

/// The boxes in drawing order: by type rank (most specific on top), stable otherwise.
std::vector<const ProjectedBox*> drawing_order(const std::vector<ProjectedBox>& boxes);

}  // namespace singplot
