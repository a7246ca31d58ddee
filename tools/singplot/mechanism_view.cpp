// singplot's mechanism mode (mechanism_view.hpp): configurations from --at, poses from the
// frontend, sketches to a picture or an animation.
#include "mechanism_view.hpp"

#include <singc/frontend.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "cairo_handles.hpp"
#include "draw.hpp"
#include "mechanism_sketch.hpp"
#include "option_text.hpp"
#include "result.hpp"

namespace singplot {
namespace {

/// "NAME=V" with V a number, for angles perhaps with a deg suffix.
std::pair<std::string, double> assignment(const std::string& text, const std::string& option) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(option + " " + text + ": expected NAME=V");
  std::string value = text.substr(eq + 1);
  const bool degrees = value.ends_with("deg");
  if (degrees) value.resize(value.size() - 3);
  const double v = number(value, option + " " + text);
  return {text.substr(0, eq), degrees ? v * std::numbers::pi / 180 : v};
}

/// "PATH[:N]": the path and N (-1 when absent), N a whole number.
std::pair<std::string, long> path_and_number(const std::string& spec, const std::string& option) {
  const std::size_t colon = spec.rfind(':');
  if (colon == std::string::npos || colon + 1 == spec.size() ||
      !std::all_of(spec.begin() + long(colon) + 1, spec.end(),
                   [](unsigned char c) { return std::isdigit(c); }))
    return {spec, -1};
  const std::string digits = spec.substr(colon + 1);
  if (digits.size() > 9) throw InputError(option + " " + spec + ": the number is too large");
  return {spec.substr(0, colon), std::stol(digits)};
}

std::map<std::string, double> box_middle(const Result& result, const ResultBox& box) {
  std::map<std::string, double> values;
  for (std::size_t c = 0; c < result.columns.size(); ++c)
    values[result.columns[c]] = 0.5 * (box.sides[c].lo + box.sides[c].hi);
  for (const auto& [name, value] : result.fixed) values.emplace(name, value);
  return values;
}

/// Only the mechanism's quantities: a result with --all-variables has other columns too.
std::map<std::string, double> quantities_only(const singc::ir::Mechanism& m,
                                              const std::map<std::string, double>& values) {
  std::map<std::string, double> out;
  for (const auto& q : m.quantities)
    if (const auto it = values.find(q.name); it != values.end()) out.emplace(*it);
  return out;
}

/// Walks the boxes: from the first, always to the nearest box not visited yet (quadratic, for
/// the hundreds of boxes an animation shows).
std::vector<std::size_t> walk(const std::vector<std::vector<double>>& middles) {
  std::vector<std::size_t> order;
  std::vector<bool> used(middles.size(), false);
  std::size_t at = 0;
  for (std::size_t step = 0; step < middles.size(); ++step) {
    order.push_back(at);
    used[at] = true;
    double best = std::numeric_limits<double>::infinity();
    std::size_t next = at;
    for (std::size_t j = 0; j < middles.size(); ++j) {
      if (used[j]) continue;
      double d = 0;
      for (std::size_t k = 0; k < middles[j].size(); ++k) {
        double delta = std::abs(middles[j][k] - middles[at][k]);
        d += delta * delta;
      }
      if (d < best) {
        best = d;
        next = j;
      }
    }
    at = next;
  }
  return order;
}

void write_picture(const Sketch& sketch, const MechanismOptions& o, const std::string& title,
                   const std::string& path) {
  const Frame frame = fit({sketch}, o.width, o.height);
  write_surface(path, o.width, o.height,
                [&](cairo_t* cr) { draw_sketch(cr, sketch, frame, title, o.width, o.height); });
}

/// frames.png -> frames_0001.png, ...
std::string numbered(const std::string& path, std::size_t k) {
  const std::filesystem::path p(path);
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "_%04zu", k + 1);
  return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
}

}  // namespace

std::map<std::string, double> configuration_of(const std::vector<std::string>& specs,
                                               const singc::ir::Mechanism& mechanism) {
  std::map<std::string, double> values;
  for (const std::string& spec : specs) {
    if (spec.find('=') != std::string::npos) {
      for (const std::string& part : split(spec, ',')) {
        const auto [named, value] = assignment(part, "--at");
        const std::string name = named;  // a lambda may not capture a structured binding (C++17)
        // A name the mechanism lacks is a mistake where the user wrote it.
        if (std::none_of(mechanism.quantities.begin(), mechanism.quantities.end(),
                         [&](const auto& q) { return q.name == name; }))
          throw InputError("--at " + part + ": " + mechanism.name + " has no quantity '" + name +
                           "'");
        values[name] = value;
      }
      continue;
    }
    const auto [path, row] = path_and_number(spec, "--at");
    const Result result = read_result(path);
    const long index = row < 0 ? 1 : row;
    if (index < 1 || std::size_t(index) > result.boxes.size())
      throw InputError("--at " + spec + ": " + path + " has " +
                       std::to_string(result.boxes.size()) + " boxes, no box " +
                       std::to_string(index));
    // A result's other columns (--all-variables) are not the mechanism's.
    const auto middle = box_middle(result, result.boxes[std::size_t(index - 1)]);
    for (const auto& [name, value] : quantities_only(mechanism, middle)) values[name] = value;
  }
  return values;
}

std::vector<singc::Pose> animation_poses(const singc::ir::Mechanism& mechanism,
                                         const std::string& spec,
                                         const std::map<std::string, double>& fixed,
                                         const std::map<std::string, double>& parameters) {
  const auto [path, component] = path_and_number(spec, "--animate");
  const Result result = read_result(path);
  std::vector<std::size_t> chosen;
  for (std::size_t b = 0; b < result.boxes.size(); ++b)
    if (component < 0 || result.boxes[b].component == component) chosen.push_back(b);
  if (chosen.empty())
    throw InputError("--animate " + spec + ": " + path +
                     (component < 0 ? " has no boxes"
                                    : " has no box of component " + std::to_string(component)));
  std::vector<std::vector<double>> middles;
  for (const std::size_t b : chosen) {
    std::vector<double> m;
    for (const Interval& side : result.boxes[b].sides) m.push_back(0.5 * (side.lo + side.hi));
    middles.push_back(std::move(m));
  }
  std::vector<singc::Pose> poses;
  for (const std::size_t k : walk(middles)) {
    std::map<std::string, double> values = box_middle(result, result.boxes[chosen[k]]);
    for (const auto& [name, value] : fixed) values[name] = value;
    poses.push_back(singc::pose_at(mechanism, quantities_only(mechanism, values), parameters));
  }
  return poses;
}

namespace {

/// The .sym file's linkage, or the URDF file's chain from --root to --tip.
singc::ir::Mechanism mechanism_of(const MechanismOptions& o) {
  if (o.mechanism.ends_with(".urdf")) {
    if (o.tip.empty())
      throw InputError("--mechanism " + o.mechanism +
                       ": a URDF file needs --tip LINK, the link at the chain's end");
    return singc::compile_urdf(o.mechanism, {o.tip, o.root, o.outputs});
  }
  if (!o.tip.empty() || !o.root.empty() || !o.outputs.empty())
    throw InputError("--tip, --root and --outputs choose a URDF file's chain, and " + o.mechanism +
                     " is not a .urdf file");
  return singc::compile_file(o.mechanism);
}

/// A result drawn with a mechanism must hold some of its quantities: else every box would be
/// drawn at the same assembly, from the quantities' default ranges.
void check_columns(const singc::ir::Mechanism& m, const Result& r, const std::string& file) {
  std::string names;
  for (const auto& q : m.quantities) {
    if (r.column(q.name) >= 0) return;
    names += (names.empty() ? "" : ", ") + q.name;
  }
  throw InputError("--mechanism " + file + ": " + r.file + " has none of " + m.name +
                   "'s quantities (" + names + ")");
}

std::map<std::string, double> parameters_of(const MechanismOptions& o) {
  std::map<std::string, double> parameters;
  for (const std::string& p : o.params) parameters.insert(assignment(p, "--param"));
  return parameters;
}

}  // namespace

std::vector<std::string> box_pictures(const MechanismOptions& o, const std::vector<Result>& results,
                                      const std::vector<BoxRef>& boxes, double width,
                                      double height) {
  const std::map<std::string, double> parameters = parameters_of(o);
  const singc::ir::Mechanism mechanism = mechanism_of(o);
  const std::string title = o.title.empty() ? mechanism.name : o.title;
  std::set<std::size_t> checked;
  for (const BoxRef& b : boxes)
    if (checked.insert(b.result).second)
      check_columns(mechanism, results.at(b.result), o.mechanism);
  std::vector<std::optional<Sketch>> sketches;  // none where no assembly is found
  std::vector<Sketch> drawn;
  std::string first_failure;
  for (const BoxRef& b : boxes) {
    const Result& r = results.at(b.result);
    try {
      const auto values = quantities_only(mechanism, box_middle(r, r.boxes.at(b.row)));
      drawn.push_back(
          sketch_pose(singc::pose_at(mechanism, values, parameters), o.azimuth, o.elevation));
      sketches.emplace_back(drawn.back());
    } catch (const singc::PoseError& e) {
      // No assembly near this box's middle: the page says so for it.
      if (first_failure.empty()) first_failure = e.what();
      sketches.emplace_back();
    }
  }
  if (!boxes.empty() && drawn.empty())
    throw InputError("--mechanism " + o.mechanism + ": no box of the page could be placed (" +
                     first_failure + ")");
  const Frame frame = fit(drawn, width, height);
  std::vector<std::string> pictures;
  for (const std::optional<Sketch>& sketch : sketches)
    pictures.push_back(sketch ? svg_picture(*sketch, frame, title, width, height) : "");
  return pictures;
}

int draw_mechanism(const MechanismOptions& o) {
  if (o.output.empty()) throw InputError("give an output: -o FILE (.png, .svg or .pdf)");
  const std::string format = plot_format(o.output);
  if (format.empty())
    throw InputError("cannot tell the format of '" + o.output + "': use .png, .svg or .pdf");
  if (o.at.empty() && o.animate.empty())
    throw InputError("--mechanism needs a configuration: --at RESULT[:ROW] or --at NAME=V,...");
  if (!(o.frame_seconds > 0)) throw InputError("--frame-seconds must be > 0");
  const std::map<std::string, double> parameters = parameters_of(o);
  const singc::ir::Mechanism mechanism = mechanism_of(o);
  const std::string title = o.title.empty() ? mechanism.name : o.title;
  const std::map<std::string, double> given = configuration_of(o.at, mechanism);
  if (o.animate.empty()) {
    const singc::Pose pose = singc::pose_at(mechanism, given, parameters);
    write_picture(sketch_pose(pose, o.azimuth, o.elevation), o, title, o.output);
    return 0;
  }
  std::vector<Sketch> frames;
  for (const singc::Pose& pose : animation_poses(mechanism, o.animate, given, parameters))
    frames.push_back(sketch_pose(pose, o.azimuth, o.elevation));
  if (format == "svg") {
    write_animated_svg(o.output, frames, title, o.width, o.height, o.frame_seconds);
    return 0;
  }
  // PNG and PDF: one file per frame, numbered, on one scale.
  const Frame frame = fit(frames, o.width, o.height);
  for (std::size_t k = 0; k < frames.size(); ++k)
    write_surface(numbered(o.output, k), o.width, o.height, [&](cairo_t* cr) {
      draw_sketch(cr, frames[k], frame, title, o.width, o.height);
    });
  return 0;
}

}  // namespace singplot
