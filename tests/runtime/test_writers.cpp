// Result writers: CSV and JSON layouts, angle columns, number formatting, atomic files.
#include "test_models.hpp"

#include <singc/result_writer.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

using singc::Box;
using singc::Interval;
constexpr double pi = std::numbers::pi;

namespace {

singc::QuadraticSystem bind_slider() {
  const singc::Model& model = singc::test::three_slider();
  return singc::bind(model, model.systems[0], singc::Binding{{1.0, 0.8}, 1e-4, {}});
}

singc::RunInfo slider_info(bool all_variables = false) {
  return {"three_slider", "cspace",     0.05, {{"L1", 1.0}, {"L2", 0.8}},
          {{"xC", 0.25}}, all_variables};
}

/// A 3-slider box with recognisable sides: variable i is [i, i + 0.5].
Box numbered_box() {
  Box box;
  for (int i = 0; i < 6; ++i) box.push_back({double(i), i + 0.5});
  return box;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("the CSV writer writes a header and a row per box", "[writers]") {
  const singc::QuadraticSystem system = bind_slider();
  std::ostringstream out;
  SECTION("quantities only") {
    auto writer = singc::make_stream_writer(singc::ResultFormat::csv, system, slider_info(), out);
    writer->write_box(numbered_box());
    writer->write_box(numbered_box());
    writer->finish({});
    const std::vector<std::string> text = lines(out.str());
    REQUIRE(text.size() == 3);
    CHECK(text[0] == "types,yA.lo,yA.hi,yB.lo,yB.hi,xC.lo,xC.hi");
    CHECK(text[1] == "cspace,0,0.5,1,1.5,2,2.5");
  }
  SECTION("with all variables") {
    auto writer =
        singc::make_stream_writer(singc::ResultFormat::csv, system, slider_info(true), out);
    writer->write_box(numbered_box());
    writer->finish({});
    const std::vector<std::string> text = lines(out.str());
    REQUIRE(text.size() == 2);
    CHECK(
        text[0].ends_with(",xC.lo,xC.hi,yA.lo,yA.hi,yB.lo,yB.hi,xC.lo,xC.hi,yA^2.lo,yA^2.hi,"
                          "yB^2.lo,yB^2.hi,xC^2.lo,xC^2.hi"));
    CHECK(text[1].ends_with(",5,5.5"));
  }
}

TEST_CASE("writers label each box of an all run with its types", "[writers]") {
  const singc::QuadraticSystem system = bind_slider();
  singc::RunInfo info = slider_info();
  info.set = "all";
  std::ostringstream out;
  SECTION("CSV joins the types with ';'") {
    auto writer = singc::make_stream_writer(singc::ResultFormat::csv, system, info, out);
    writer->write_box(numbered_box(), {"forward", "inverse", "RO", "II"});
    writer->write_box(numbered_box(), {"forward"});
    writer->finish({});
    const std::vector<std::string> text = lines(out.str());
    REQUIRE(text.size() == 3);
    CHECK(text[0] == "types,yA.lo,yA.hi,yB.lo,yB.hi,xC.lo,xC.hi");
    CHECK(text[1] == "forward;inverse;RO;II,0,0.5,1,1.5,2,2.5");
    CHECK(text[2] == "forward,0,0.5,1,1.5,2,2.5");
  }
  SECTION("JSON lists them, and its set is all") {
    auto writer = singc::make_stream_writer(singc::ResultFormat::json, system, info, out);
    writer->write_box(numbered_box(), {"inverse", "RI", "IO"});
    writer->finish({});
    const nlohmann::json doc = nlohmann::json::parse(out.str());
    CHECK(doc["set"] == "all");
    CHECK(doc["boxes"][0]["types"] == nlohmann::json({"inverse", "RI", "IO"}));
  }
  SECTION("a file writer passes them on") {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / "singc_writer_labels.csv";
    auto writer = singc::make_file_writer(singc::ResultFormat::csv, system, info, path.string());
    writer->write_box(numbered_box(), {"forward", "RPM"});
    writer->finish({});
    CHECK(lines(read_file(path)).at(1).starts_with("forward;RPM,"));
    std::filesystem::remove(path);
  }
}

TEST_CASE("the JSON writer streams a document that parses back", "[writers]") {
  const singc::QuadraticSystem system = bind_slider();
  std::ostringstream out;
  auto writer =
      singc::make_stream_writer(singc::ResultFormat::json, system, slider_info(true), out);
  writer->write_box(numbered_box());
  writer->write_box(numbered_box());
  singc::SolverStats stats;
  stats.solution_boxes = 2;
  stats.lps_solved = 17;
  writer->finish(stats);

  const nlohmann::json doc = nlohmann::json::parse(out.str());
  CHECK(doc["mechanism"] == "three_slider");
  CHECK(doc["set"] == "cspace");
  CHECK(doc["sigma"] == 0.05);
  CHECK(doc["parameters"]["L2"] == 0.8);
  CHECK(doc["fixed"]["xC"] == 0.25);
  CHECK(doc["columns"] == nlohmann::json({"types", "yA", "yB", "xC", "variables"}));
  REQUIRE(doc["boxes"].size() == 2);
  const nlohmann::json& box = doc["boxes"][0];
  CHECK(box["types"] == nlohmann::json({"cspace"}));
  CHECK(box["xC"] == nlohmann::json({2.0, 2.5}));
  CHECK(box["variables"]["yB^2"] == nlohmann::json({4.0, 4.5}));
  CHECK(doc["summary"]["solution_boxes"] == 2);
  CHECK(doc["summary"]["lps_solved"] == 17);
  CHECK(doc["complete"] == true);
}

TEST_CASE("angle columns are atan2 enclosures of the cosine and sine sides", "[writers]") {
  const singc::Model& model = singc::test::angle_arm();
  const singc::QuadraticSystem system =
      singc::bind(model, model.systems[0], singc::Binding{{-pi, pi}, 1e-4, {}});
  const singc::ResultColumns columns(system, false);
  REQUIRE(columns.names() == std::vector<std::string>{"t", "u"});
  for (const double t : {0.3, -2.0, pi - 1e-3, -pi + 1e-3}) {
    Box box = system.initial_box;
    box[0] = {std::cos(t) - 0.01, std::cos(t) + 0.01};
    box[1] = {std::sin(t) - 0.01, std::sin(t) + 0.01};
    const Interval angle = columns.intervals(box)[0];
    CHECK(angle.lo > -pi);
    CHECK(angle.lo <= angle.hi);
    CHECK(angle.width() < 0.05);
    // Near +-pi the box straddles the negative x axis: the interval runs past pi.
    CHECK((angle.contains(t) || angle.contains(t + 2 * pi)));
  }
}

TEST_CASE("numbers are printed so that they read back exactly", "[writers]") {
  CHECK(singc::format_number(0.1) == "0.1");
  CHECK(singc::format_number(-2.0) == "-2");
  for (const double v : {1.0 / 3.0, pi, -1e-300, 123456789.123456789, std::nextafter(1.0, 2.0)}) {
    CHECK(std::stod(singc::format_number(v)) == v);
  }
}

TEST_CASE("a file writer only replaces its file when finished", "[writers]") {
  const singc::QuadraticSystem system = bind_slider();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "singc_writer_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "boxes.csv", temporary = dir / "boxes.csv.tmp";
  std::filesystem::remove(path);

  SECTION("finished: the file appears, the temporary is gone") {
    auto writer =
        singc::make_file_writer(singc::ResultFormat::csv, system, slider_info(), path.string());
    writer->write_box(numbered_box());
    CHECK_FALSE(std::filesystem::exists(path));
    CHECK(std::filesystem::exists(temporary));
    writer->finish({});
    CHECK(std::filesystem::exists(path));
    CHECK_FALSE(std::filesystem::exists(temporary));
    CHECK(lines(read_file(path)).size() == 2);
  }
  SECTION("abandoned: nothing is left behind") {
    {
      auto writer =
          singc::make_file_writer(singc::ResultFormat::csv, system, slider_info(), path.string());
      writer->write_box(numbered_box());
    }
    CHECK_FALSE(std::filesystem::exists(path));
    CHECK_FALSE(std::filesystem::exists(temporary));
  }
  SECTION("an unwritable path throws") {
    CHECK_THROWS_AS(singc::make_file_writer(singc::ResultFormat::csv, system, slider_info(),
                                            (dir / "missing" / "x.csv").string()),
                    std::runtime_error);
  }
  std::filesystem::remove_all(dir);
}
