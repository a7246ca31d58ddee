// Sets that are points at the plot's scale, drawn as markers: boxes of one type whose screen
// footprints gather into a group smaller than a marker get a disc at the group's centre.
#pragma once

#include <cairo.h>

#include <string>
#include <string_view>
#include <vector>

#include "colors.hpp"

namespace singplot {

/// A marker's outer diameter, outline included: pixels for PNG, points for SVG and PDF.
inline constexpr double kMarkerDiameter = 9.0;

struct PixelRect {
  double left = 0, top = 0, right = 0, bottom = 0;
};

/// A box as drawn: its rectangle on the page (in 3-D, the bounding rectangle of its drawn
/// faces) and its deciding type, which must outlive the footprint.
struct Footprint {
  PixelRect rect;
  std::string_view type;
};

struct Marker {
  double x = 0, y = 0;  // the centre, in pixels
  std::string type;
};

/// The markers of a page of `width` x `height` pixels. Footprints of one type that overlap or
/// nearly touch (within a pixel) form a group; a group narrower and lower than the marker gets
/// one at its centre. A type with a group wider or higher than four markers is a curve or a
/// surface on this plot, so its other groups are pieces of it cut by other types or by
/// wrapping, and get none. Markers come in drawing order, most specific type last.
std::vector<Marker> point_markers(const std::vector<Footprint>& footprints, int width, int height);

/// Filled discs in the type's colour with a dark outline (a grey one for dark colours, which
/// a dark outline would not set apart).
void draw_markers(cairo_t* cr, const std::vector<Marker>& markers, const Palette& palette);

}  // namespace singplot
