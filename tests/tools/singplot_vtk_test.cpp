// singplot --vtk: one hexahedron per box over three axes, one quad over two, the types as
// cell data; boxes straddling pi on an angle axis are exported as their two pieces.
#include <catch2/catch.hpp>

#include <sstream>
#include <vector>

#include "run_tool.hpp"

using singplot::testing::data_path;
using singplot::testing::output_path;

namespace {

/// The lines of `text` after the line starting with `header`, `count` of them.
std::vector<std::string> section(const std::string& text, const std::string& header, int count) {
  std::istringstream in(text.substr(text.find("\n" + header) + 1));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> lines;
  while (count-- > 0 && std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::string export_vtk(const std::string& args, const std::string& name) {
  const std::string vtk = output_path(name);
  const auto run =
      singplot::testing::singplot(data_path("two_boxes.csv") + " " + args + " --vtk " + vtk, "vtk");
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  return singplot::testing::read_text(vtk);
}

}  // namespace

TEST_CASE("VTK export: two boxes on three axes are two hexahedra of 8 points each") {
  // two_boxes.csv: a cspace box and an RPM box of `all`; --angles "" keeps tA unwrapped.
  const std::string vtk = export_vtk("--axes x,y,tA --angles \"\"", "three_axes.vtk");
  CHECK(vtk.rfind("# vtk DataFile Version 3.0\n", 0) == 0);
  CHECK(vtk.find("DATASET UNSTRUCTURED_GRID\n") != std::string::npos);
  CHECK(vtk.find("\nPOINTS 16 double\n") != std::string::npos);
  CHECK(vtk.find("\nCELLS 2 18\n") != std::string::npos);
  CHECK(section(vtk, "CELL_TYPES 2", 2) == std::vector<std::string>{"12", "12"});
  // The header comment is the lookup of type_code: 0 is cspace, 7 is RPM.
  CHECK(vtk.find("0=cspace") != std::string::npos);
  CHECK(vtk.find("7=RPM") != std::string::npos);
  CHECK(section(vtk, "LOOKUP_TABLE default", 2) == std::vector<std::string>{"0", "7"});
  CHECK(section(vtk, "is_RPM 1 2 int", 2) == std::vector<std::string>{"0", "1"});
  CHECK(section(vtk, "is_forward 1 2 int", 2) == std::vector<std::string>{"0", "1"});
  // The first point is the low corner of the first box, the 7th its high corner.
  const auto points = section(vtk, "POINTS 16 double", 16);
  CHECK(points[0] == "0 0 0");
  CHECK(points[6] == "1 1 0.5");
}

TEST_CASE("VTK export: two axes give quads in the z = 0 plane") {
  const std::string vtk = export_vtk("--axes x,y", "two_axes.vtk");
  CHECK(vtk.find("\nPOINTS 8 double\n") != std::string::npos);
  CHECK(vtk.find("\nCELLS 2 10\n") != std::string::npos);
  CHECK(section(vtk, "CELL_TYPES 2", 2) == std::vector<std::string>{"9", "9"});
}

TEST_CASE("VTK export: a box straddling pi on an angle axis becomes two cells") {
  // tA's second box is [3, 3.5]: detected as an angle, split into [3, pi] and [-pi, 3.5 - 2 pi].
  const std::string vtk = export_vtk("--axes x,y,tA", "wrapped.vtk");
  CHECK(vtk.find("\nPOINTS 24 double\n") != std::string::npos);
  CHECK(vtk.find("\nCELLS 3 27\n") != std::string::npos);
  CHECK(section(vtk, "LOOKUP_TABLE default", 3) == std::vector<std::string>{"0", "7", "7"});
}

TEST_CASE("an output ending in .vtk is the VTK export instead of a picture") {
  const std::string vtk = output_path("by_output.vtk");
  std::remove(vtk.c_str());
  const auto run = singplot::testing::singplot(data_path("two_boxes.csv") + " --axes x,y -o " + vtk,
                                               "vtk_output");
  REQUIRE(run.exit_code == 0);
  CHECK(singplot::testing::read_text(vtk).find("\nCELLS 2 10\n") != std::string::npos);
}
