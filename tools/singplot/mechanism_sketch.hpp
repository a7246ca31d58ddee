// A linkage at one configuration as flat shapes (`singplot --mechanism`): bars and plates for
// the links, circles for the joints, hatched marks for the ground, the inputs and outputs
// highlighted; planar linkages in their plane, spatial ones projected from a viewpoint. The
// shapes are in the mechanism's units; a Frame maps them to the picture, and two renderers
// draw them: cairo (PNG, SVG, PDF) and a hand-written SVG for animations.
#pragma once

#include <cairo.h>

#include <array>
#include <string>
#include <vector>

#include <singc/pose.hpp>

#include "colors.hpp"

namespace singplot {

using Point2 = std::array<double, 2>;

/// An open or closed polyline, perhaps filled; widths in pixels.
struct Stroke {
  std::vector<Point2> points;
  Rgb color;
  double width = 2;
  bool closed = false;
  bool filled = false;  // with `fill`, under the outline
  Rgb fill;
  double depth = 0;  // larger is nearer the viewer: drawn later
};

/// A circle of a radius in pixels at a point.
struct Dot {
  Point2 at{};
  double radius = 4;
  Rgb fill, outline;
  double outline_width = 1.5;
  double depth = 0;
};

/// A symbol drawn at a fixed size in pixels: the ground under a pivot, a prismatic joint's
/// slider block along its line (angle in radians in the picture plane).
struct Mark {
  enum Kind { ground, slider } kind = ground;
  Point2 at{};
  double angle = 0;
};

/// A name beside a point, offset by a few pixels.
struct Label {
  std::string text;
  Point2 at{};
};

struct Sketch {
  std::vector<Stroke> strokes;
  std::vector<Dot> dots;
  std::vector<Mark> marks;
  std::vector<Label> labels;
  std::string caption;  // the configuration, "crank = 0.5, ..."
};

/// The shapes of a pose, seen from (azimuth, elevation) in degrees if it is spatial (as
/// singplot's 3-D plots see their axes), in its plane if planar.
Sketch sketch_pose(const singc::Pose& pose, double azimuth, double elevation);

/// The orthographic projection of sketch_pose: world point to the picture plane.
Point2 project(const std::array<double, 3>& world, double azimuth, double elevation);

/// Mechanism units to pixels, the same scale on both axes.
struct Frame {
  double scale = 1, x0 = 0, y0 = 0;
  Point2 pixel(const Point2& p) const { return {x0 + scale * p[0], y0 - scale * p[1]}; }
};

/// The frame that fits every sketch's shapes into width x height with a margin, below a title
/// line: one scale for all frames of an animation.
Frame fit(const std::vector<Sketch>& sketches, double width, double height);

/// Draws a sketch (with the title and its caption) on a cairo context of width x height.
void draw_sketch(cairo_t* cr, const Sketch& sketch, const Frame& frame, const std::string& title,
                 double width, double height);

/// One sketch as a standalone SVG document of width x height, the title on top and the
/// caption below: an animation's frame on its own (the --html page's mechanism panel).
std::string svg_picture(const Sketch& sketch, const Frame& frame, const std::string& title,
                        double width, double height);

/// One SVG file whose frames show one after another, `seconds` each, repeating (SMIL
/// animation, shown by browsers).
void write_animated_svg(const std::string& path, const std::vector<Sketch>& frames,
                        const std::string& title, double width, double height, double seconds);

}  // namespace singplot
