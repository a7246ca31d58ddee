// The shapes of a placed linkage, their frame, and their two renderers (mechanism_sketch.hpp).
#include "mechanism_sketch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "decorations.hpp"

namespace singplot {
namespace {

const Rgb kLink{0.29, 0.35, 0.44};
const Rgb kPlate{0.78, 0.82, 0.88};
const Rgb kOutput{0.84, 0.15, 0.16};
const Rgb kInput{1.0, 0.50, 0.05};
const Rgb kWhite{1, 1, 1};

constexpr double kTitleHeight = 34, kCaptionHeight = 24, kMargin = 30;

double radians(double degrees) {
  return degrees * std::numbers::pi / 180;
}

/// How far toward the viewer a world point is (0 for planar linkages).
double depth_of(const std::array<double, 3>& world, double azimuth, double elevation) {
  const double az = radians(azimuth), el = radians(elevation);
  return world[0] * std::cos(el) * std::cos(az) + world[1] * std::cos(el) * std::sin(az) +
         world[2] * std::sin(el);
}

class Sketcher {
 public:
  Sketcher(const singc::Pose& pose, double azimuth, double elevation)
      : pose_(pose), azimuth_(azimuth), elevation_(elevation) {}

  Sketch run() {
    for (std::size_t k = 0; k < pose_.links.size(); ++k)
      if (!pose_.links[k].ground) link(int(k));
    for (const auto& joint : pose_.joints) this->joint(joint);
    loose_points();
    for (const auto& [link, point] : pose_.output_points)
      sketch_.dots.push_back(
          {at(link, point), 5, kOutput, kOutput, 1.5, depth(link, point) + 1e-5});
    std::stable_sort(sketch_.strokes.begin(), sketch_.strokes.end(),
                     [](const Stroke& a, const Stroke& b) { return a.depth < b.depth; });
    std::stable_sort(sketch_.dots.begin(), sketch_.dots.end(),
                     [](const Dot& a, const Dot& b) { return a.depth < b.depth; });
    caption();
    return sketch_;
  }

 private:
  Point2 at(int link, int point) const {
    return pose_.spatial ? project(world(link, point), azimuth_, elevation_)
                         : Point2{world(link, point)[0], world(link, point)[1]};
  }
  const std::array<double, 3>& world(int link, int point) const {
    return pose_.links[std::size_t(link)].points[std::size_t(point)].at;
  }
  double depth(int link, int point) const {
    return pose_.spatial ? depth_of(world(link, point), azimuth_, elevation_) : 0.0;
  }

  /// A link of two points is a bar; of more, a plate through them in their order.
  void link(int k) {
    const singc::PlacedLink& l = pose_.links[std::size_t(k)];
    if (l.points.empty()) return;
    Stroke s;
    double depth_sum = 0;
    for (std::size_t p = 0; p < l.points.size(); ++p) {
      s.points.push_back(at(k, int(p)));
      depth_sum += depth(k, int(p));
    }
    s.depth = depth_sum / double(l.points.size());
    s.color = l.output ? kOutput : kLink;
    if (l.points.size() >= 3) {
      s.closed = s.filled = true;
      s.fill = kPlate;
      s.width = 2.5;
    } else {
      s.width = 6;
    }
    sketch_.strokes.push_back(s);
    Point2 middle{0, 0};
    for (const Point2& p : s.points) middle = {middle[0] + p[0], middle[1] + p[1]};
    const double n = double(s.points.size());
    label(l.name, {middle[0] / n, middle[1] / n});
  }

  void joint(const singc::ir::DrawnJoint& j) {
    const Point2 first = at(j.link, j.point), second = at(j.other_link, j.other_point);
    const double d = std::max(depth(j.link, j.point), depth(j.other_link, j.other_point)) + 1e-6;
    for (const int side : {j.link, j.other_link})
      if (pose_.links[std::size_t(side)].ground)
        sketch_.marks.push_back({Mark::ground, side == j.link ? first : second, 0});
    if (j.kind == "prismatic" || j.kind == "cylindrical") {
      // The slide runs along the line between its two points.
      const double angle = std::atan2(second[1] - first[1], second[0] - first[0]);
      // The slide as a bar from its first point to its second, its block halfway.
      sketch_.strokes.push_back({{first, second}, kLink, 4, false, false, {}, d - 2e-6});
      const Point2 half{0.5 * (first[0] + second[0]), 0.5 * (first[1] + second[1])};
      sketch_.marks.push_back({Mark::slider, half, angle});
    }
    if (j.input || j.output)
      sketch_.dots.push_back({second, 9, kWhite, j.input ? kInput : kOutput, 3, d});
    const bool solid = j.kind == "spherical" || j.kind == "universal";
    if (j.kind != "prismatic")
      sketch_.dots.push_back({first, 5, solid ? kLink : kWhite, kLink, 1.5, d});
    label(j.name, second);
  }

  /// Names at one point (joints between links that meet there) share one label.
  void label(const std::string& name, const Point2& p) {
    for (Label& l : sketch_.labels)
      if (std::hypot(l.at[0] - p[0], l.at[1] - p[1]) < 1e-9) {
        l.text += ", " + name;
        return;
      }
    sketch_.labels.push_back({name, p});
  }

  /// Points no joint uses (a coupler point, a tool point) as small dots.
  void loose_points() {
    for (std::size_t k = 0; k < pose_.links.size(); ++k) {
      const singc::PlacedLink& l = pose_.links[k];
      if (l.ground) continue;
      for (std::size_t p = 0; p < l.points.size(); ++p) {
        const bool used = std::any_of(pose_.joints.begin(), pose_.joints.end(), [&](const auto& j) {
          return (j.link == int(k) && j.point == int(p)) ||
                 (j.other_link == int(k) && j.other_point == int(p));
        });
        if (!used)
          sketch_.dots.push_back({at(int(k), int(p)), 3, kLink, kLink, 1, depth(int(k), int(p))});
      }
    }
  }

  void caption() {
    for (const auto& [name, value] : pose_.quantities) {
      char text[64];
      std::snprintf(text, sizeof text, "%s%s = %.4g", sketch_.caption.empty() ? "" : ", ",
                    name.c_str(), value);
      sketch_.caption += text;
    }
  }

  const singc::Pose& pose_;
  double azimuth_, elevation_;
  Sketch sketch_;
};

/// The corners of a mark, in pixels around its point.
std::vector<Point2> mark_outline(const Mark& m, const Point2& centre) {
  const auto turned = [&](double x, double y) {
    const double c = std::cos(m.angle), s = std::sin(m.angle);
    return Point2{centre[0] + c * x + s * y, centre[1] - s * x + c * y};
  };
  if (m.kind == Mark::slider) return {turned(-9, -6), turned(9, -6), turned(9, 6), turned(-9, 6)};
  return {centre, {centre[0] - 9, centre[1] + 13}, {centre[0] + 9, centre[1] + 13}};
}

/// The hatch under a ground mark: short slanted strokes below its base.
std::vector<std::pair<Point2, Point2>> hatch(const Point2& c) {
  std::vector<std::pair<Point2, Point2>> lines{{{c[0] - 13, c[1] + 13}, {c[0] + 13, c[1] + 13}}};
  for (double x = -12; x <= 12; x += 6)
    lines.push_back({{c[0] + x, c[1] + 13}, {c[0] + x - 5, c[1] + 19}});
  return lines;
}

void set(cairo_t* cr, const Rgb& c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

void path(cairo_t* cr, const std::vector<Point2>& points, bool closed) {
  for (std::size_t i = 0; i < points.size(); ++i)
    (i == 0 ? cairo_move_to : cairo_line_to)(cr, points[i][0], points[i][1]);
  if (closed) cairo_close_path(cr);
}

std::string svg_points(const std::vector<Point2>& points) {
  std::string text;
  for (const Point2& p : points) {
    char pair[64];
    std::snprintf(pair, sizeof pair, "%s%.2f,%.2f", text.empty() ? "" : " ", p[0], p[1]);
    text += pair;
  }
  return text;
}

/// One frame's shapes as SVG elements.
std::string svg_shapes(const Sketch& sketch, const Frame& frame) {
  std::string svg;
  char buffer[512];
  for (const Stroke& s : sketch.strokes) {
    std::vector<Point2> pixels;
    for (const Point2& p : s.points) pixels.push_back(frame.pixel(p));
    // The points outside the buffer: a stroke has no bound on their number.
    std::snprintf(buffer, sizeof buffer,
                  "\" fill=\"%s\" stroke=\"%s\" stroke-width=\"%.1f\" "
                  "stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n",
                  s.filled ? hex_rgb(s.fill).c_str() : "none", hex_rgb(s.color).c_str(), s.width);
    svg += std::string(s.closed ? "<polygon" : "<polyline") + " points=\"" + svg_points(pixels) +
           buffer;
  }
  for (const Mark& m : sketch.marks) {
    const Point2 c = frame.pixel(m.at);
    std::snprintf(buffer, sizeof buffer,
                  "<polygon points=\"%s\" fill=\"%s\" stroke=\"#333333\" stroke-width=\"1.5\"/>\n",
                  svg_points(mark_outline(m, c)).c_str(),
                  m.kind == Mark::slider ? "#ffffff" : "#dddddd");
    svg += buffer;
    if (m.kind != Mark::ground) continue;
    for (const auto& [a, b] : hatch(c)) {
      std::snprintf(buffer, sizeof buffer,
                    "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#333333\"/>\n",
                    a[0], a[1], b[0], b[1]);
      svg += buffer;
    }
  }
  for (const Dot& d : sketch.dots) {
    const Point2 c = frame.pixel(d.at);
    std::snprintf(buffer, sizeof buffer,
                  "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.1f\" fill=\"%s\" stroke=\"%s\" "
                  "stroke-width=\"%.1f\"/>\n",
                  c[0], c[1], d.radius, hex_rgb(d.fill).c_str(), hex_rgb(d.outline).c_str(),
                  d.outline_width);
    svg += buffer;
  }
  for (const Label& l : sketch.labels) {
    const Point2 c = frame.pixel(l.at);
    std::snprintf(buffer, sizeof buffer,
                  "<text x=\"%.2f\" y=\"%.2f\" font-family=\"sans-serif\" font-size=\"11\" "
                  "fill=\"#555555\">",
                  c[0] + 8, c[1] - 8);
    svg += buffer + escape_markup(l.text) + "</text>\n";
  }
  return svg;
}

}  // namespace

Point2 project(const std::array<double, 3>& world, double azimuth, double elevation) {
  const double az = radians(azimuth), el = radians(elevation);
  const double right = -std::sin(az) * world[0] + std::cos(az) * world[1];
  const double up = -std::sin(el) * std::cos(az) * world[0] -
                    std::sin(el) * std::sin(az) * world[1] + std::cos(el) * world[2];
  return {right, up};
}

Sketch sketch_pose(const singc::Pose& pose, double azimuth, double elevation) {
  return Sketcher(pose, azimuth, elevation).run();
}

Frame fit(const std::vector<Sketch>& sketches, double width, double height) {
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  const auto include = [&](const Point2& p) {
    lo_x = std::min(lo_x, p[0]);
    hi_x = std::max(hi_x, p[0]);
    lo_y = std::min(lo_y, p[1]);
    hi_y = std::max(hi_y, p[1]);
  };
  for (const Sketch& s : sketches) {
    for (const Stroke& stroke : s.strokes)
      for (const Point2& p : stroke.points) include(p);
    for (const Dot& d : s.dots) include(d.at);
    for (const Mark& m : s.marks) include(m.at);
  }
  if (!(lo_x <= hi_x)) return {1, width / 2, height / 2};
  const double area_w = width - 2 * kMargin;
  const double area_h = height - kTitleHeight - kCaptionHeight - 2 * kMargin;
  const double span = std::max({hi_x - lo_x, hi_y - lo_y, 1e-9});
  const double scale = std::min(area_w / std::max(hi_x - lo_x, span * 1e-3),
                                area_h / std::max(hi_y - lo_y, span * 1e-3));
  Frame f;
  f.scale = scale;
  f.x0 = kMargin + area_w / 2 - scale * (lo_x + hi_x) / 2;
  f.y0 = kTitleHeight + kMargin + area_h / 2 + scale * (lo_y + hi_y) / 2;
  return f;
}

void draw_sketch(cairo_t* cr, const Sketch& sketch, const Frame& frame, const std::string& title,
                 double width, double height) {
  set(cr, kWhite);
  cairo_paint(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Stroke& s : sketch.strokes) {
    std::vector<Point2> pixels;
    for (const Point2& p : s.points) pixels.push_back(frame.pixel(p));
    path(cr, pixels, s.closed);
    if (s.filled) {
      set(cr, s.fill);
      cairo_fill_preserve(cr);
    }
    set(cr, s.color);
    cairo_set_line_width(cr, s.width);
    cairo_stroke(cr);
  }
  cairo_set_line_width(cr, 1.5);
  for (const Mark& m : sketch.marks) {
    const Point2 c = frame.pixel(m.at);
    path(cr, mark_outline(m, c), true);
    set(cr, m.kind == Mark::slider ? kWhite : Rgb{0.87, 0.87, 0.87});
    cairo_fill_preserve(cr);
    set(cr, {0.2, 0.2, 0.2});
    cairo_stroke(cr);
    if (m.kind != Mark::ground) continue;
    for (const auto& [a, b] : hatch(c)) path(cr, {a, b}, false);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.5);
  }
  for (const Dot& d : sketch.dots) {
    const Point2 c = frame.pixel(d.at);
    cairo_new_path(cr);
    cairo_arc(cr, c[0], c[1], d.radius, 0, 2 * std::numbers::pi);
    set(cr, d.fill);
    cairo_fill_preserve(cr);
    set(cr, d.outline);
    cairo_set_line_width(cr, d.outline_width);
    cairo_stroke(cr);
  }
  set(cr, {0.33, 0.33, 0.33});
  for (const Label& l : sketch.labels) {
    const Point2 c = frame.pixel(l.at);
    draw_text(cr, l.text, c[0] + 8, c[1] - 8, 0, 1, 11);
  }
  set(cr, {0, 0, 0});
  draw_text(cr, title, width / 2, 12, 0.5, 0, 15);
  draw_text(cr, sketch.caption, width / 2, height - 8, 0.5, 1, 11);
}

namespace {

/// An SVG document's opening: its size, a white page and the title on top.
std::string svg_opening(const std::string& title, double width, double height) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                "viewBox=\"0 0 %.0f %.0f\">\n<rect width=\"100%%\" height=\"100%%\" "
                "fill=\"#ffffff\"/>\n<text x=\"%.1f\" y=\"26\" text-anchor=\"middle\" "
                "font-family=\"sans-serif\" font-size=\"15\">",
                width, height, width, height, width / 2);
  // The text after the buffer: a title or a caption has no bound on its length.
  return buffer + escape_markup(title) + "</text>\n";
}

/// A sketch's caption, under it.
std::string svg_caption(const Sketch& sketch, double width, double height) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\" font-family=\"sans-serif\" "
                "font-size=\"11\">",
                width / 2, height - 10);
  return buffer + escape_markup(sketch.caption) + "</text>\n";
}

}  // namespace

std::string svg_picture(const Sketch& sketch, const Frame& frame, const std::string& title,
                        double width, double height) {
  return svg_opening(title, width, height) + svg_shapes(sketch, frame) +
         svg_caption(sketch, width, height) + "</svg>\n";
}

void write_animated_svg(const std::string& path, const std::vector<Sketch>& frames,
                        const std::string& title, double width, double height, double seconds) {
  if (frames.empty()) throw std::invalid_argument("an animation needs a frame");
  const Frame frame = fit(frames, width, height);
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << svg_opening(title, width, height);
  char buffer[512];
  const double n = double(frames.size()), total = seconds * n;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    // Frame k is shown from k/n to (k+1)/n of the cycle: discrete values at key times.
    const double begin = double(k) / n, end = double(k + 1) / n;
    std::string values, times;
    if (k == 0) {
      values = "inline;none";
      std::snprintf(buffer, sizeof buffer, "0;%.6f", end);
    } else {
      values = "none;inline;none";
      std::snprintf(buffer, sizeof buffer, "0;%.6f;%.6f", begin, std::min(end, 1.0));
    }
    times = buffer;
    if (k + 1 == frames.size() && k > 0) {
      values = "none;inline";
      std::snprintf(buffer, sizeof buffer, "0;%.6f", begin);
      times = buffer;
    }
    out << "<g display=\"" << (k == 0 ? "inline" : "none") << "\">\n";
    std::snprintf(buffer, sizeof buffer,
                  "<animate attributeName=\"display\" values=\"%s\" keyTimes=\"%s\" "
                  "dur=\"%.3fs\" calcMode=\"discrete\" repeatCount=\"indefinite\"/>\n",
                  values.c_str(), times.c_str(), total);
    out << buffer << svg_shapes(frames[k], frame) << svg_caption(frames[k], width, height)
        << "</g>\n";
  }
  out << "</svg>\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace singplot
