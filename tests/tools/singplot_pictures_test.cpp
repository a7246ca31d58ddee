// singplot's pictures: the 3-slider's singular configurations land where they should, in the
// paper's colours and as markers, 3-D sets are shaded by their own surface, and every format
// it writes is a valid file.
#include <catch2/catch.hpp>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

#include "cairo_handles.hpp"
#include "colors.hpp"
#include "markers.hpp"
#include "plot_transform.hpp"
#include "result.hpp"
#include "run_tool.hpp"
#include "xml_check.hpp"

using namespace singplot;
using singplot::testing::output_path;

namespace {

constexpr int kWidth = 800, kHeight = 600;
const Range kLimits{-1.5, 1.5};

struct Image {
  Surface surface;
  int width() const { return cairo_image_surface_get_width(surface.get()); }
  int height() const { return cairo_image_surface_get_height(surface.get()); }
  Rgb at(int x, int y) const {
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    std::uint32_t pixel;
    std::memcpy(&pixel, data + y * stride + x * 4, 4);  // 0xAARRGGBB in native order
    return {((pixel >> 16) & 0xff) / 255.0, ((pixel >> 8) & 0xff) / 255.0, (pixel & 0xff) / 255.0};
  }
};

Image read_png(const std::string& path) {
  Image image{Surface(cairo_image_surface_create_from_png(path.c_str()))};
  REQUIRE(cairo_surface_status(image.surface.get()) == CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(image.surface.get());
  return image;
}

bool near(const Rgb& a, const Rgb& b) {
  return std::abs(a.r - b.r) < 0.02 && std::abs(a.g - b.g) < 0.02 && std::abs(a.b - b.b) < 0.02;
}

/// Plots the 3-slider's `all` set on (first, second) with both ranges fixed to kLimits; `tag`
/// names the picture apart from other test cases' (CTest runs them in parallel).
Image plot_all(const std::string& first, const std::string& second, const std::string& tag = "") {
  const std::string png = output_path("all_" + first + "_" + second + tag + ".png");
  const auto run = testing::singplot(testing::three_slider_all() + " --axes " + first + "," +
                                         second + " --xlim -1.5,1.5 --ylim -1.5,1.5 -o " + png,
                                     "plot_all");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  return read_png(png);
}

/// Distance in pixels from (x, y) to the rectangle the tool draws for box `b`.
double pixel_distance(const Transform2D& t, const ResultBox& b, int cx, int cy, double x,
                      double y) {
  const auto sx = b.sides[static_cast<std::size_t>(cx)];
  const auto sy = b.sides[static_cast<std::size_t>(cy)];
  const double left = std::min(t.px(sx.lo), t.px(sx.hi) - kMinBoxPixels);
  const double right = std::max(t.px(sx.hi), t.px(sx.lo) + kMinBoxPixels);
  const double top = std::min(t.py(sy.hi), t.py(sy.lo) - kMinBoxPixels);
  const double bottom = std::max(t.py(sy.lo), t.py(sy.hi) + kMinBoxPixels);
  const double dx = std::max({left - x, 0.0, x - right});
  const double dy = std::max({top - y, 0.0, y - bottom});
  return std::hypot(dx, dy);
}

/// Every pixel of the plot area farther than 4 pixels from every box is background.
void check_background_away_from_boxes(const Image& image, const std::string& first,
                                      const std::string& second) {
  const Result all = read_result(testing::three_slider_all());
  const int cx = all.column(first), cy = all.column(second);
  const Transform2D t{kLimits, kLimits, plot_area(kWidth, kHeight)};
  int checked = 0;
  for (int y = static_cast<int>(t.area.y) + 2; y < t.area.y + t.area.height - 2; y += 3)
    for (int x = static_cast<int>(t.area.x) + 2; x < t.area.x + t.area.width - 2; x += 3) {
      bool far = true;
      for (const ResultBox& b : all.boxes)
        far = far && pixel_distance(t, b, cx, cy, x + 0.5, y + 0.5) > 4;
      if (!far) continue;
      ++checked;
      if (!near(image.at(x, y), Rgb{1, 1, 1})) FAIL("a coloured pixel at " << x << ", " << y);
    }
  CHECK(checked > 10000);
}

/// The pixel at plot coordinates (x, y) of a plot with both ranges fixed to kLimits.
Rgb pixel(const Image& image, double x, double y) {
  const Transform2D t{kLimits, kLimits, plot_area(kWidth, kHeight)};
  return image.at(static_cast<int>(std::floor(t.px(x))), static_cast<int>(std::floor(t.py(y))));
}

/// The length of the run of non-white pixels through (x, y) along (dx, dy), both ways.
int run_length(const Image& image, int x, int y, int dx, int dy) {
  const auto coloured = [&image](int px, int py) {
    return px >= 0 && py >= 0 && px < image.width() && py < image.height() &&
           !near(image.at(px, py), Rgb{1, 1, 1});
  };
  int length = coloured(x, y) ? 1 : 0;
  for (int k = 1; coloured(x + k * dx, y + k * dy); ++k) ++length;
  for (int k = 1; coloured(x - k * dx, y - k * dy); ++k) ++length;
  return length;
}

double luminance(const Rgb& c) {
  return 255 * (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b);
}

/// Writes the boxes of side 0.05 of a grid that the unit sphere passes through (centre within
/// half a diagonal of it) as a result file of `type`.
void write_sphere(const std::string& path, const std::string& type) {
  std::ofstream out(path);
  out << "types,x.lo,x.hi,y.lo,y.hi,z.lo,z.hi\n";
  const double h = 0.05;
  for (int i = -21; i < 21; ++i)
    for (int j = -21; j < 21; ++j)
      for (int k = -21; k < 21; ++k) {
        const double r = std::hypot((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h);
        if (std::abs(r - 1) > h * std::sqrt(3.0) / 2) continue;
        out << type << "," << i * h << "," << (i + 1) * h << "," << j * h << "," << (j + 1) * h
            << "," << k * h << "," << (k + 1) * h << "\n";
      }
}

Image plot_sphere(const std::string& type, const std::string& options) {
  const std::string csv = output_path("sphere_" + type + ".csv");
  const std::string png = output_path("sphere_" + type + ".png");
  write_sphere(csv, type);
  const auto run = testing::singplot(csv + " --axes x,y,z " + options + " -o " + png, "sphere");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  return read_png(png);
}

struct SetPixel {
  int x, y;
  double luminance;
};

/// The pixels of the picture that `member` accepts.
template <typename Member>
std::vector<SetPixel> set_pixels(const Image& image, Member member) {
  std::vector<SetPixel> pixels;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (member(image.at(x, y))) pixels.push_back({x, y, luminance(image.at(x, y))});
  return pixels;
}

double standard_deviation(const std::vector<SetPixel>& pixels) {
  double sum = 0, squares = 0;
  for (const SetPixel& p : pixels) {
    sum += p.luminance;
    squares += p.luminance * p.luminance;
  }
  const double mean = sum / static_cast<double>(pixels.size());
  return std::sqrt(std::max(squares / static_cast<double>(pixels.size()) - mean * mean, 0.0));
}

}  // namespace

TEST_CASE("the 3-slider's RPM configurations are orange, its IIM ones black") {
  const Palette paper;

  SECTION("projected on (yA, yB): RPM at (+-1, +-1), IIM at (0, 0)") {
    const Image image = plot_all("yA", "yB");
    REQUIRE(image.width() == kWidth);
    for (double yA : {-1.0, 1.0})
      for (double yB : {-1.0, 1.0}) CHECK(near(pixel(image, yA, yB), paper.color("RPM")));
    CHECK(near(pixel(image, 0, 0), paper.color("IIM")));
    CHECK(near(pixel(image, 0.5, -0.5), Rgb{1, 1, 1}));
    check_background_away_from_boxes(image, "yA", "yB");
  }

  SECTION("projected on (yA, xC): RPM at (+-1, 0), IIM at (0, +-1)") {
    const Image image = plot_all("yA", "xC");
    for (double yA : {-1.0, 1.0}) CHECK(near(pixel(image, yA, 0), paper.color("RPM")));
    for (double xC : {-1.0, 1.0}) CHECK(near(pixel(image, 0, xC), paper.color("IIM")));
    check_background_away_from_boxes(image, "yA", "xC");
  }

  SECTION("--color overrides a type's colour") {
    const std::string png = output_path("all_magenta.png");
    const auto run = testing::singplot(testing::three_slider_all() +
                                           " --axes yA,yB --xlim -1.5,1.5 --ylim -1.5,1.5"
                                           " --color RPM=#ff00ff -o " +
                                           png,
                                       "plot_magenta");
    REQUIRE(run.exit_code == 0);
    CHECK(near(pixel(read_png(png), 1, 1), Rgb{1, 0, 1}));
  }
}

TEST_CASE("a --path is drawn as a polyline over the boxes, in the axes' units") {
  // A bar from (-1, -1) to (1, 1) across the 3-slider's (yA, yB) plot: black on its middle,
  // away from the boxes, and its ends white dots; the plot without it is white there.
  const std::string png = output_path("all_path.png");
  const auto run = testing::singplot(testing::three_slider_all() +
                                         " --axes yA,yB --xlim -1.5,1.5 --ylim -1.5,1.5"
                                         " --path '-1,-1;0.5,0.5;1,1' -o " +
                                         png,
                                     "plot_path");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  const Image image = read_png(png);
  CHECK(near(pixel(image, 0.25, 0.25), Rgb{0, 0, 0}));
  CHECK(near(pixel(image, 0.5, 0.5), Rgb{1, 1, 1}));  // a joint: a white dot
  CHECK(near(pixel(image, 0.5, -0.5), Rgb{1, 1, 1}));
  CHECK(near(pixel(plot_all("yA", "yB"), 0.25, 0.25), Rgb{1, 1, 1}));
}

TEST_CASE("2-D and 3-D plots are valid PNG, SVG and PDF files") {
  const std::string cspace = output_path("three_slider_cspace.json");  // only this test writes it
  REQUIRE(testing::run(SINGC_THREE_SLIDER_SOLVER, "cspace --sigma 0.05 --out " + cspace, "cs")
              .exit_code == 0);
  const std::string inputs = cspace + " " + testing::three_slider_all();
  for (const std::string axes : {"yA,yB", "yA,yB,xC"}) {
    const std::string stem = output_path(axes.size() > 5 ? "three_d" : "two_d");
    for (const std::string ext : {"png", "svg", "pdf"}) {
      const std::string file = stem + "." + ext;
      std::remove(file.c_str());
      const auto run = testing::singplot(inputs + " --axes " + axes + " -o " + file, "formats");
      INFO(axes << " ." << ext << ": " << run.stderr_text);
      REQUIRE(run.exit_code == 0);
      const std::string bytes = testing::read_text(file);
      CHECK(bytes.size() > 5000);  // more than a blank page: boxes, text
      if (ext == "png") {
        CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
        const Image image = read_png(file);
        CHECK(image.width() == 800);
        CHECK(image.height() == 600);
      } else if (ext == "svg") {
        const auto xml = testing::check_xml(bytes);
        CHECK(xml.error == "");
        CHECK(xml.well_formed);
        CHECK(xml.root == "svg");
      } else {
        CHECK(bytes.compare(0, 5, "%PDF-") == 0);
        CHECK(bytes.find("%%EOF") != std::string::npos);
      }
    }
  }
}

TEST_CASE("sets that are points at the plot's scale are drawn as markers") {
  const Palette paper;

  SECTION("the 3-slider's RPM configurations are orange discs of the marker's size") {
    const Image image = plot_all("yA", "yB", "_markers");
    const Transform2D t{kLimits, kLimits, plot_area(kWidth, kHeight)};
    for (double yA : {-1.0, 1.0})
      for (double yB : {-1.0, 1.0}) {
        const int x = static_cast<int>(std::floor(t.px(yA)));
        const int y = static_cast<int>(std::floor(t.py(yB)));
        INFO("RPM at " << yA << ", " << yB);
        CHECK(std::abs(run_length(image, x, y, 1, 0) - kMarkerDiameter) <= 1.5);
        CHECK(std::abs(run_length(image, x, y, 0, 1) - kMarkerDiameter) <= 1.5);
        for (int d : {-2, 2}) {
          CHECK(near(image.at(x + d, y), paper.color("RPM")));
          CHECK(near(image.at(x, y + d), paper.color("RPM")));
        }
      }
  }

  SECTION("the 2-DOF manipulator's RPM points are discs over its RO curves on (x, y)") {
    const std::string rpm = output_path("planar_2dof_rpm_markers.csv");
    const std::string ro = output_path("planar_2dof_ro_markers.csv");
    REQUIRE(
        testing::run(SINGC_PLANAR_2DOF_LINKS_SOLVER, "RPM --sigma 0.1 --out " + rpm, "rpm_markers")
            .exit_code == 0);
    REQUIRE(testing::run(SINGC_PLANAR_2DOF_LINKS_SOLVER, "RO --sigma 0.2 --out " + ro, "ro_markers")
                .exit_code == 0);
    const std::string png = output_path("planar_2dof_rpm_markers.png");
    REQUIRE(
        testing::singplot(ro + " " + rpm + " --axes G.x,G.y --xlim -4,1.5 --ylim -4,4 -o " + png,
                          "rpm_markers_plot")
            .exit_code == 0);
    const Image image = read_png(png);
    const Transform2D t{{-4, 1.5}, {-4, 4}, plot_area(kWidth, kHeight)};
    const Result points = read_result(rpm);
    REQUIRE(points.boxes.size() == 8);
    const int gx = points.column("G.x"), gy = points.column("G.y");
    for (const ResultBox& b : points.boxes) {
      const auto& x_side = b.sides[static_cast<std::size_t>(gx)];
      const auto& y_side = b.sides[static_cast<std::size_t>(gy)];
      const int x = static_cast<int>(std::floor(t.px((x_side.lo + x_side.hi) / 2)));
      const int y = static_cast<int>(std::floor(t.py((y_side.lo + y_side.hi) / 2)));
      INFO("RPM at pixel " << x << ", " << y);
      // Orange across the disc, and not beyond it, where the red curves through it go on.
      for (int d : {-2, 0, 2}) {
        CHECK(near(image.at(x + d, y), paper.color("RPM")));
        CHECK(near(image.at(x, y + d), paper.color("RPM")));
      }
      for (int d : {-7, 7}) {
        CHECK(!near(image.at(x + d, y), paper.color("RPM")));
        CHECK(!near(image.at(x, y + d), paper.color("RPM")));
      }
    }
  }

  SECTION("in 3-D too: four orange discs") {
    const std::string png = output_path("all_3d_markers.png");
    const auto run =
        testing::singplot(testing::three_slider_all() + " --axes yA,yB,xC -o " + png, "markers_3d");
    REQUIRE(run.exit_code == 0);
    // Left of the legend, whose swatch is orange too.
    const PlotArea area = plot_area(kWidth, kHeight);
    const Image image = read_png(png);
    int orange = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < area.x + area.width; ++x)
        orange += near(image.at(x, y), paper.color("RPM")) ? 1 : 0;
    // A disc's fill has about 24 pixels of its exact colour; a bare 3-pixel box at most 9.
    CHECK(orange >= 4 * 18);
    CHECK(orange <= 4 * 40);
  }
}

TEST_CASE("3-D pictures are shaded by the surface their boxes make") {
  // The visible half of a sphere of boxes: lit from the viewer's upper left, its shade varies
  // across it, brightest toward the light.
  const auto red = [](const Rgb& c) { return c.r - std::max(c.g, c.b) > 0.2; };
  const Image image = plot_sphere("RO", "--color RO=#cc2222");
  const auto pixels = set_pixels(image, red);
  REQUIRE(pixels.size() > 20000);

  SECTION("the sphere's luminance spreads over more than 15 of 255") {
    CHECK(standard_deviation(pixels) > 15);
  }

  SECTION("its upper left, toward the light, is brighter than its lower right") {
    double cx = 0, cy = 0;
    for (const SetPixel& p : pixels) {
      cx += p.x;
      cy += p.y;
    }
    cx /= static_cast<double>(pixels.size());
    cy /= static_cast<double>(pixels.size());
    double upper_left = 0, lower_right = 0;
    int n_upper_left = 0, n_lower_right = 0;
    for (const SetPixel& p : pixels) {
      if (p.x < cx && p.y < cy) {
        upper_left += p.luminance;
        ++n_upper_left;
      } else if (p.x > cx && p.y > cy) {
        lower_right += p.luminance;
        ++n_lower_right;
      }
    }
    REQUIRE(n_upper_left > 1000);
    REQUIRE(n_lower_right > 1000);
    CHECK(upper_left / n_upper_left > lower_right / n_lower_right + 20);
  }

  SECTION("black (IIM) boxes stay visible and shaded: dark greys, not one tone") {
    const Image black = plot_sphere("IIM", "");
    std::vector<SetPixel> dark;
    for (const SetPixel& p : pixels) {
      const Rgb c = black.at(p.x, p.y);
      if (std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) < 0.02 && c.r < 0.75)
        dark.push_back({p.x, p.y, luminance(c)});
    }
    CHECK(dark.size() > 0.95 * static_cast<double>(pixels.size()));
    CHECK(standard_deviation(dark) > 8);
  }
}
