// Legacy VTK writer for boxes (the "simple legacy format" of the VTK file-formats document).
#include "vtk_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>

#include "colors.hpp"

namespace singplot {
namespace {

/// The header comment line: VTK allows 256 characters and no newline.
std::string header_line(const std::vector<Axis>& axes, const std::string& title) {
  std::string names;
  for (const Axis& a : axes) names += (names.empty() ? "" : ",") + a.name;
  std::string codes;
  const auto& types = known_types();
  for (std::size_t i = 0; i < types.size(); ++i)
    codes += (i ? " " : "") + std::to_string(i) + "=" + types[i];
  std::string line = "singplot " + title + " over " + names + "; type_code: " + codes +
                     " -1=other (most specific type)";
  std::replace(line.begin(), line.end(), '\n', ' ');
  return line.substr(0, 255);
}

/// Infinite sides cannot be drawn: ParaView gets a large finite value instead.
double finite(double v) {
  const double big = 1e6;
  return std::isfinite(v) ? v : (v > 0 ? big : -big);
}

void write_points(std::ostream& out, const std::vector<ProjectedBox>& boxes, std::size_t dims) {
  const std::size_t per_cell = dims == 3 ? 8 : 4;
  out << "POINTS " << boxes.size() * per_cell << " double\n";
  // VTK's vertex order: the bottom face counter-clockwise, then the top face above it.
  const int corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const ProjectedBox& b : boxes) {
    for (std::size_t level = 0; level < per_cell / 4; ++level)
      for (const auto& c : corners) {
        const double x = finite(c[0] ? b.sides[0].hi : b.sides[0].lo);
        const double y = finite(c[1] ? b.sides[1].hi : b.sides[1].lo);
        const double z = dims == 3 ? finite(level ? b.sides[2].hi : b.sides[2].lo) : 0.0;
        out << x << ' ' << y << ' ' << z << '\n';
      }
  }
}

void write_cells(std::ostream& out, std::size_t count, std::size_t dims) {
  const std::size_t per_cell = dims == 3 ? 8 : 4;
  out << "CELLS " << count << ' ' << count * (per_cell + 1) << '\n';
  for (std::size_t c = 0; c < count; ++c) {
    out << per_cell;
    for (std::size_t p = 0; p < per_cell; ++p) out << ' ' << c * per_cell + p;
    out << '\n';
  }
  out << "CELL_TYPES " << count << '\n';
  for (std::size_t c = 0; c < count; ++c) out << (dims == 3 ? 12 : 9) << '\n';
}

void write_cell_data(std::ostream& out, const std::vector<ProjectedBox>& boxes) {
  out << "CELL_DATA " << boxes.size() << "\nSCALARS type_code int 1\nLOOKUP_TABLE default\n";
  for (const ProjectedBox& b : boxes) out << type_rank(b.deciding) << '\n';
  std::vector<std::string> present;
  for (const std::string& type : known_types()) {
    const bool any = std::any_of(boxes.begin(), boxes.end(), [&](const ProjectedBox& b) {
      return std::count(b.types.begin(), b.types.end(), type) > 0;
    });
    if (any) present.push_back(type);
  }
  if (present.empty()) return;
  out << "FIELD membership " << present.size() << '\n';
  for (const std::string& type : present) {
    out << "is_" << type << " 1 " << boxes.size() << " int\n";
    for (const ProjectedBox& b : boxes)
      out << (std::count(b.types.begin(), b.types.end(), type) ? 1 : 0) << '\n';
  }
}

}  // namespace

void write_vtk(std::ostream& out, const std::vector<ProjectedBox>& boxes,
               const std::vector<Axis>& axes, const std::string& title) {
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "# vtk DataFile Version 3.0\n" << header_line(axes, title) << "\nASCII\n";
  out << "DATASET UNSTRUCTURED_GRID\n";
  write_points(out, boxes, axes.size());
  write_cells(out, boxes.size(), axes.size());
  write_cell_data(out, boxes);
}

void write_vtk_file(const std::string& path, const std::vector<ProjectedBox>& boxes,
                    const std::vector<Axis>& axes, const std::string& title) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) throw std::runtime_error("cannot write " + path);
    write_vtk(out, boxes, axes, title);
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot write " + path);
}

}  // namespace singplot
