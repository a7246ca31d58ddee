// Drawing a projected set with cairo: one Plot (axes, boxes, ranges, colours, camera) to a
// PNG, SVG or PDF file, the format chosen by the file's extension.
#pragma once

#include <cairo.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "colors.hpp"
#include "plot_transform.hpp"
#include "projection.hpp"

namespace singplot {

struct Plot {
  std::vector<Axis> axes;  // 2: a filled-box plot; 3: shaded boxes from (azimuth, elevation)
  std::vector<ProjectedBox> boxes;
  std::array<Range, 3> ranges{};  // per axis, in display units
  bool degrees = false;
  std::string title;
  Palette palette;
  double azimuth = -60, elevation = 30;   // degrees
  double width = 800, height = 600;       // pixels for PNG, points for SVG and PDF
  double min_box_pixels = kMinBoxPixels;  // smaller boxes are widened around their centre
  std::vector<std::vector<std::array<double, 2>>> paths;  // 2-D only: polylines over the boxes
};

/// The formats write_plot understands, by extension: "png", "svg", "pdf"; "" otherwise.
std::string plot_format(const std::string& path);

/// Draws `plot` into `path`. Throws InputError for an unknown extension and
/// std::runtime_error when cairo cannot write the file.
void write_plot(const Plot& plot, const std::string& path);

/// Creates a PNG, SVG or PDF surface of width x height for `path` (by its extension), lets
/// `draw` paint it and writes the file. Throws as write_plot does.
void write_surface(const std::string& path, double width, double height,
                   const std::function<void(cairo_t*)>& draw);

/// Draws onto a cairo context whose surface is plot.width x plot.height.
void draw_plot(cairo_t* cr, const Plot& plot);
void draw_2d(cairo_t* cr, const Plot& plot);
void draw_3d(cairo_t* cr, const Plot& plot);

}  // namespace singplot
