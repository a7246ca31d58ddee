// singplot's pictures: the 3-slider's singular configurations land where they should, in the
// paper's colours, and every format it writes is a valid file.
#include <catch2/catch.hpp>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "cairo_handles.hpp"
#include "colors.hpp"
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

/// Plots the 3-slider's `all` set on (first, second) with both ranges fixed to kLimits.
Image plot_all(const std::string& first, const std::string& second) {
  const std::string png = output_path("all_" + first + "_" + second + ".png");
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
