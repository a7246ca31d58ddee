// Chooses the cairo surface by file extension (image for PNG, SVG, PDF), draws the plot on
// it and checks that cairo wrote the file.
#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <stdexcept>

#include "cairo_handles.hpp"
#include "draw.hpp"
#include "result.hpp"

namespace singplot {
namespace {

void check(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(what + ": " + cairo_status_to_string(status));
}

}  // namespace

std::string plot_format(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == "png" || ext == "svg" || ext == "pdf" ? ext : "";
}

void draw_plot(cairo_t* cr, const Plot& plot) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  if (plot.axes.size() == 3)
    draw_3d(cr, plot);
  else
    draw_2d(cr, plot);
}

void write_surface(const std::string& path, double width, double height,
                   const std::function<void(cairo_t*)>& draw) {
  const std::string format = plot_format(path);
  if (format.empty())
    throw InputError("cannot tell the format of '" + path + "': use .png, .svg or .pdf");
  Surface surface;
  if (format == "png") {
    surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(width),
                                             static_cast<int>(height)));
  } else if (format == "svg") {
    surface.reset(cairo_svg_surface_create(path.c_str(), width, height));
  } else {
    surface.reset(cairo_pdf_surface_create(path.c_str(), width, height));
  }
  check(cairo_surface_status(surface.get()), "cannot create " + path);
  {
    const Context cr(cairo_create(surface.get()));
    draw(cr.get());
    check(cairo_status(cr.get()), "cannot draw " + path);
  }
  if (format == "png") {
    check(cairo_surface_write_to_png(surface.get(), path.c_str()), "cannot write " + path);
  } else {
    cairo_surface_finish(surface.get());  // SVG and PDF are written when finished
    check(cairo_surface_status(surface.get()), "cannot write " + path);
  }
}

void write_plot(const Plot& plot, const std::string& path) {
  write_surface(path, plot.width, plot.height, [&](cairo_t* cr) { draw_plot(cr, plot); });
}

}  // namespace singplot
