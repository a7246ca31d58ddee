// singplot: draws solver results (CSV or JSON boxes) projected on two or three chosen
// columns as PNG, SVG or PDF, and exports them for ParaView as VTK. See docs/plotting.md.
#include <CLI/CLI.hpp>

#include <singc/diagnostic.hpp>
#include <singc/pose.hpp>

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "draw.hpp"
#include "html_view.hpp"
#include "mechanism_view.hpp"
#include "option_text.hpp"
#include "plot_transform.hpp"
#include "projection.hpp"
#include "result.hpp"
#include "vtk_export.hpp"

namespace singplot {
namespace {

struct Options {
  std::vector<std::string> results;
  std::string axes;
  std::string output;
  std::string vtk;
  std::string html;
  bool degrees = false;
  std::string angles;
  bool angles_given = false;
  std::string view = "-60,30";
  std::string title;
  std::vector<std::string> colors;
  std::string size = "800x600";
  double min_box = kMinBoxPixels;
  std::vector<std::string> paths;
  std::array<std::string, 3> limits;
  std::string color_by = "type";
  MechanismOptions mechanism;
};

/// "A,B" (or "AxB" with sep 'x') as two numbers.
std::pair<double, double> number_pair(const std::string& text, char sep,
                                      const std::string& option) {
  const auto parts = split(text, sep);
  if (parts.size() != 2)
    throw InputError(option + " expects two numbers separated by '" + std::string(1, sep) +
                     "', got '" + text + "'");
  return {number(parts[0], option), number(parts[1], option)};
}

/// "X,Y;X,Y;..." of --path: at least two points.
std::vector<std::array<double, 2>> path_points(const std::string& spec) {
  std::vector<std::array<double, 2>> points;
  for (const std::string& point : split(spec, ';')) {
    const auto [x, y] = number_pair(point, ',', "--path");
    points.push_back({x, y});
  }
  if (points.size() < 2)
    throw InputError("--path expects at least two points X,Y;X,Y, got '" + spec + "'");
  return points;
}

std::vector<std::string> axis_names(const std::string& text) {
  const auto names = split(text, ',');
  if (names.size() < 2 || names.size() > 3)
    throw InputError("--axes expects two or three column names, got '" + text + "'");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) throw InputError("--axes has an empty name in '" + text + "'");
    for (std::size_t j = 0; j < i; ++j)
      if (names[i] == names[j]) throw InputError("--axes names '" + names[i] + "' twice");
  }
  return names;
}

/// "MECHANISM: SET" of each result (the file's stem when the file does not name its
/// mechanism), distinct ones joined by " + ".
std::string default_title(const std::vector<Result>& results) {
  std::vector<std::string> parts;
  for (const Result& r : results) {
    const std::string name =
        r.mechanism.empty() ? std::filesystem::path(r.file).stem().string() : r.mechanism;
    const std::string part = name + (r.set.empty() ? "" : ": " + r.set);
    if (std::find(parts.begin(), parts.end(), part) == parts.end()) parts.push_back(part);
  }
  std::string title;
  for (const std::string& p : parts) title += (title.empty() ? "" : " + ") + p;
  return title;
}

/// Gives each box of a component (an aspect) its component's colour; the others keep their
/// type's. The component ids come from --components or the set aspects.
void color_by_component(std::vector<ProjectedBox>& boxes) {
  bool any = false;
  for (ProjectedBox& b : boxes) {
    if (b.component < 0) continue;
    any = true;
    const bool aspect = b.types.size() == 1 && b.types[0] == "aspect";
    b.deciding = (aspect ? "aspect " : "component ") + std::to_string(b.component);
  }
  if (!any)
    throw InputError(
        "--color-by component: the files have no component column (run the "
        "solver with --components, or the set aspects)");
}

/// The options of a mechanism drawing: its own, and the picture's from the plot options.
MechanismOptions mechanism_options(const Options& o) {
  MechanismOptions m = o.mechanism;
  m.output = o.output;
  m.title = o.title;
  std::tie(m.width, m.height) = number_pair(o.size, 'x', "--size");
  std::tie(m.azimuth, m.elevation) = number_pair(o.view, ',', "--view");
  if (!o.results.empty() || !o.axes.empty())
    throw InputError(
        "--mechanism draws the linkage: give --at or --animate, not result files "
        "or --axes (or, with result files and --axes, --html: the page draws it at the "
        "clicked box)");
  return m;
}

bool is_html(const std::string& path) {
  return path.ends_with(".html") || path.ends_with(".htm");
}

bool wants_page(const Options& o) {
  return !o.html.empty() || is_html(o.output);
}

/// The page's mechanism panel (--mechanism with --html): the linkage seen from --view.
HtmlOptions page_options(const Options& o, const std::vector<Result>& results) {
  HtmlOptions page;
  if (o.mechanism.mechanism.empty()) return page;
  if (!o.mechanism.at.empty() || !o.mechanism.animate.empty())
    throw InputError(
        "--at and --animate draw a picture of the linkage; the --html page draws it at "
        "the box clicked");
  MechanismOptions m = o.mechanism;
  std::tie(m.azimuth, m.elevation) = number_pair(o.view, ',', "--view");
  const double width = page.mechanism_width, height = page.mechanism_height;
  page.draw_boxes = [m, &results, width, height](const std::vector<BoxRef>& boxes) {
    return box_pictures(m, results, boxes, width, height);
  };
  return page;
}

int run(const Options& o) {
  if (!o.mechanism.mechanism.empty() && !(wants_page(o) && !o.results.empty()))
    return draw_mechanism(mechanism_options(o));
  if (o.results.empty()) throw InputError("give result files to plot (or --mechanism FILE.sym)");
  if (o.axes.empty()) throw InputError("--axes is required: two or three column names");
  if (o.output.empty() && o.vtk.empty() && o.html.empty())
    throw InputError("give an output: -o FILE, --vtk FILE or --html FILE");
  const bool output_is_vtk = o.output.ends_with(".vtk");
  const bool output_is_html = is_html(o.output);
  if (!o.output.empty() && !output_is_vtk && !output_is_html && plot_format(o.output).empty())
    throw InputError("cannot tell the format of '" + o.output +
                     "': use .png, .svg, .pdf, .vtk or .html");
  const std::vector<std::string> names = axis_names(o.axes);

  Plot plot;
  const auto [width, height] = number_pair(o.size, 'x', "--size");
  if (width < 100 || height < 100 || width > 20000 || height > 20000)
    throw InputError("--size must be between 100x100 and 20000x20000, got '" + o.size + "'");
  plot.width = width;
  plot.height = height;
  if (!(o.min_box >= 0 && o.min_box <= 100))
    throw InputError("--min-box must be between 0 and 100 pixels");
  plot.min_box_pixels = o.min_box;
  std::tie(plot.azimuth, plot.elevation) = number_pair(o.view, ',', "--view");
  for (const std::string& spec : o.colors) plot.palette.override_with(spec);
  std::array<std::optional<Range>, 3> limits;
  for (std::size_t k = 0; k < 3; ++k) {
    if (o.limits[k].empty()) continue;
    const std::string option = std::string("--") + "xyz"[k] + "lim";
    const auto [lo, hi] = number_pair(o.limits[k], ',', option);
    if (!(lo < hi)) throw InputError(option + " expects lo < hi, got '" + o.limits[k] + "'");
    limits[k] = Range{lo, hi};
  }

  for (const std::string& spec : o.paths) plot.paths.push_back(path_points(spec));

  std::vector<Result> results;
  for (const std::string& path : o.results) results.push_back(read_result(path));
  const std::optional<std::vector<std::string>> angles =
      o.angles_given
          ? std::optional(o.angles.empty() ? std::vector<std::string>{} : split(o.angles, ','))
          : std::nullopt;
  plot.axes = resolve_axes(results, names, angles);
  if (!plot.paths.empty() && plot.axes.size() != 2)
    throw InputError("--path draws on a plot of two axes only");
  plot.degrees = o.degrees;
  plot.boxes = project(results, plot.axes, o.degrees);
  if (o.color_by != "type" && o.color_by != "component")
    throw InputError("--color-by expects type or component, got '" + o.color_by + "'");
  if (o.color_by == "component") color_by_component(plot.boxes);
  for (std::size_t k = 0; k < plot.axes.size(); ++k)
    plot.ranges[k] = axis_range(plot.boxes, k, plot.axes[k], o.degrees, limits[k]);
  plot.title = o.title.empty() ? default_title(results) : o.title;

  // The page first: its options are checked, and its mechanism placed, before any file is
  // written.
  const std::string page =
      wants_page(o) ? html_page(plot, results, page_options(o, results)) : std::string();
  if (!o.output.empty() && !output_is_vtk && !output_is_html) write_plot(plot, o.output);
  if (output_is_html) write_page(o.output, page);
  if (!o.html.empty()) write_page(o.html, page);
  if (output_is_vtk) write_vtk_file(o.output, plot.boxes, plot.axes, plot.title);
  if (!o.vtk.empty()) write_vtk_file(o.vtk, plot.boxes, plot.axes, plot.title);
  return 0;
}

void add_options(CLI::App& app, Options& o) {
  app.add_option("results", o.results, "result files of a solver (CSV or JSON, told by content)");
  app.add_option("--axes", o.axes,
                 "two or three column names, comma-separated: a 2-D plot of filled boxes, or "
                 "a 3-D plot of shaded boxes (required with result files)");
  app.add_option("-o,--output", o.output,
                 "the picture; format from the extension: .png, .svg, .pdf (or .vtk, as --vtk; "
                 ".html, as --html)");
  app.add_option("--vtk", o.vtk,
                 "also write the boxes as a legacy VTK unstructured grid for ParaView: one "
                 "hexahedron (two axes: quad) per box, types as cell data");
  app.add_option("--html", o.html,
                 "also write an interactive page: one self-contained HTML file (three.js "
                 "inlined, no network) showing the boxes lit in 3-D, to turn (drag), pan "
                 "(right drag) and zoom (wheel), a legend that hides or shows each type, and "
                 "a clicked box's values; --color, --color-by and --view apply; over 250000 "
                 "boxes are thinned for display, and the page says so; with --mechanism, the "
                 "linkage is drawn beside it at the clicked box (or the nearest of the 1000 "
                 "boxes it is drawn at)");
  app.add_flag("--degrees", o.degrees, "show angle columns in degrees (default radians)");
  app.add_option("--angles", o.angles,
                 "the columns that are angles, comma-separated (\"\" for none); default: "
                 "columns whose boxes straddle pi or cover the whole circle")
      ->each([&](const std::string&) { o.angles_given = true; });
  app.add_option("--view", o.view,
                 "3-D viewpoint AZIMUTH,ELEVATION in degrees: azimuth about the third axis "
                 "from the first, elevation above the plane of the first two")
      ->capture_default_str();
  app.add_option("--title", o.title, "the title (default: MECHANISM: SET of each file)");
  app.add_option("--color", o.colors,
                 "TYPE=#rrggbb, overrides a type's colour (repeatable); defaults: cspace blue, "
                 "RI and IO green, RO and II red, RPM orange, IIM black, forward and inverse "
                 "grey, workspace purple; a box of several types takes its most specific type's "
                 "colour, in the order IIM, RPM, RO, II, RI, IO, inverse, forward, cspace");
  app.add_option("--color-by", o.color_by,
                 "type (the default) or component: each connected component (--components) or "
                 "aspect (the set aspects) in a colour of its own, the other boxes by type");
  app.add_option("--size", o.size, "picture size WIDTHxHEIGHT in pixels (points for SVG and PDF)")
      ->capture_default_str();
  app.add_option("--min-box", o.min_box,
                 "draw boxes at least this many pixels wide (around their centre), so small "
                 "boxes stay visible")
      ->capture_default_str();
  app.add_option("--path", o.paths,
                 "X,Y;X,Y;...: a polyline drawn over the boxes of a 2-D plot, in its axes' "
                 "units, with a dot at each point: a mechanism's links at one configuration "
                 "(repeatable)");
  app.add_option("--mechanism", o.mechanism.mechanism,
                 "FILE.sym, or ROBOT.urdf with --tip: draw the linkage instead of plotting "
                 "boxes, at --at or through the boxes of --animate (links as bars and plates, "
                 "joints as circles, the ground hatched, inputs ringed orange, outputs red; "
                 "spatial ones seen from --view); with result files and --html, beside the "
                 "page's boxes at the box clicked");
  app.add_option("--tip", o.mechanism.tip,
                 "with a URDF --mechanism: the link at the chain's end, as singc --tip");
  app.add_option("--root", o.mechanism.root,
                 "with a URDF --mechanism: the link at the chain's start (default: the tree's "
                 "root), as singc --root");
  app.add_option("--outputs", o.mechanism.outputs,
                 "with a URDF --mechanism: the tip's twist components that are the outputs, as "
                 "singc --outputs (they ring the tip red)")
      ->delimiter(',');
  app.add_option("--at", o.mechanism.at,
                 "RESULT[:ROW] (a box of a result file, rows from 1, drawn at the assembly "
                 "nearest its middle) or NAME=V,... (angles in radians or with deg); repeatable, "
                 "later ones override");
  app.add_option("--animate", o.mechanism.animate,
                 "RESULT[:COMPONENT]: draw the linkage at every box (of that component), walking "
                 "from box to nearest box: an animated SVG for -o .svg, numbered files "
                 "NAME_0001.png ... otherwise");
  app.add_option("--frame-seconds", o.mechanism.frame_seconds,
                 "seconds per frame of an animated SVG")
      ->capture_default_str();
  app.add_option("--param", o.mechanism.params,
                 "NAME=V: a parameter of --mechanism (repeatable; defaults otherwise)");
  app.add_option("--xlim", o.limits[0], "LO,HI: the range of the first axis (display units)");
  app.add_option("--ylim", o.limits[1], "LO,HI: the range of the second axis");
  app.add_option("--zlim", o.limits[2], "LO,HI: the range of the third axis");
}

}  // namespace
}  // namespace singplot

int main(int argc, char** argv) {
  singplot::Options options;
  CLI::App app{
      "singplot: draws the boxes of singc solver results projected on two or three columns.\n"
      "Angle boxes straddling pi (hi > pi) are drawn as two boxes, [lo, pi] and\n"
      "[-pi, hi - 2 pi]. Exit codes: 0 done, 2 bad input or options, 1 anything else.",
      "singplot"};
  singplot::add_options(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  try {
    return singplot::run(options);
  } catch (const singplot::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const singc::CompileError& e) {
    std::cerr << e.what() << '\n';  // file:line:column: error: ...
    return 2;
  } catch (const singc::PoseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}
