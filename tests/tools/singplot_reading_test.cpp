// singplot's reading and projection, as a library: what it makes of result files, and how
// angle boxes that straddle pi are split before they are drawn or exported.
#include <catch2/catch.hpp>

#include <numbers>

#include "colors.hpp"
#include "projection.hpp"
#include "result.hpp"

using namespace singplot;

namespace {
constexpr double kPi = std::numbers::pi;
}

TEST_CASE("singplot reads the CSV a solver writes: columns, types and sides") {
  const Result r = parse_result(
      "types,yA.lo,yA.hi,xC.lo,xC.hi\n"
      "forward;inverse;II;IO;RPM,0.99,1.01,-0.01,0.01\n"
      "cspace,0,0.5,-1,-0.5\n",
      "example.csv");
  CHECK(r.columns == std::vector<std::string>{"yA", "xC"});
  REQUIRE(r.boxes.size() == 2);
  CHECK(r.boxes[0].types == std::vector<std::string>{"forward", "inverse", "II", "IO", "RPM"});
  CHECK(r.boxes[1].sides[1].lo == -1);
  CHECK(r.set == "all");  // a box of several types: the file is an `all` result
  CHECK(r.column("xC") == 1);
  CHECK(r.column("xB") == -1);
}

TEST_CASE("singplot reads --certify's column after types and --components' last one") {
  const Result r = parse_result(
      "types,certified,yA.lo,yA.hi,component\n"
      "cspace,1,0.5,0.6,0\n"
      "cspace,0,0.6,0.7,1\n",
      "certified.csv");
  CHECK(r.columns == std::vector<std::string>{"yA"});
  REQUIRE(r.boxes.size() == 2);
  CHECK(r.boxes[1].sides[0].lo == 0.6);
  CHECK(r.boxes[1].component == 1);
  CHECK_THROWS_WITH(parse_result("types,certified,yA.lo,yA.hi\ncspace,yes,0,1\n", "bad.csv"),
                    Catch::Contains("bad.csv:2: 'yes' is not a certified flag"));
}

TEST_CASE("singplot reads the JSON a solver writes, told by its content") {
  const Result r = parse_result(
      R"({"mechanism":"three_slider","set":"RPM","sigma":0.1,"parameters":{},"fixed":{},
          "columns":["types","yA","yB"],
          "boxes":[{"types":["RPM"],"yA":[0.9,1.0],"yB":[-1.0,-0.9]}],
          "summary":{},"complete":true})",
      "result.txt");
  CHECK(r.mechanism == "three_slider");
  CHECK(r.set == "RPM");
  REQUIRE(r.boxes.size() == 1);
  CHECK(r.boxes[0].sides[1].hi == -0.9);
}

TEST_CASE("a name repeated by the solver's --all-variables keeps its first pair, the quantity") {
  const Result r =
      parse_result("types,x.lo,x.hi,x.lo,x.hi,u1.lo,u1.hi\ncspace,0,1,5,6,7,8\n", "a.csv");
  CHECK(r.columns == std::vector<std::string>{"x", "u1"});
  CHECK(r.boxes[0].sides[0].hi == 1);
  CHECK(r.boxes[0].sides[1].lo == 7);
}

TEST_CASE("an angle box straddling pi is drawn as two boxes inside [-pi, pi]") {
  const auto pieces = wrap_angle({3.0, 3.5});
  REQUIRE(pieces.size() == 2);
  CHECK(pieces[0].lo == 3.0);
  CHECK(pieces[0].hi == kPi);
  CHECK(pieces[1].lo == -kPi);
  CHECK(pieces[1].hi == Approx(3.5 - 2 * kPi));
  CHECK(wrap_angle({-1, 1}).size() == 1);
  CHECK(wrap_angle({-3, 3.5}).size() == 1);  // a full turn: the whole circle
}

TEST_CASE("angle columns are those whose boxes straddle pi, unless --angles names them") {
  const std::vector<Result> results = {
      parse_result("types,x.lo,x.hi,tA.lo,tA.hi\ncspace,3,3.5,3,3.5\ncspace,4,5,-1,0\n", "a.csv")};
  CHECK_FALSE(looks_like_angle(results, "x"));  // lo = 4 > pi: not an angle
  CHECK(looks_like_angle(results, "tA"));
  const auto detected = resolve_axes(results, {"x", "tA"}, std::nullopt);
  CHECK_FALSE(detected[0].angle);
  CHECK(detected[1].angle);
  const auto named = resolve_axes(results, {"x", "tA"}, std::vector<std::string>{});
  CHECK_FALSE(named[1].angle);

  SECTION("the straddling box becomes two, shown in degrees if asked") {
    const auto boxes = project(results, detected, true);
    REQUIRE(boxes.size() == 3);
    CHECK(boxes[0].sides[1].hi == Approx(180));
    CHECK(boxes[1].sides[1].lo == Approx(-180));
    CHECK(boxes[1].sides[0].lo == 3);  // the other axis is copied unchanged
  }
}

TEST_CASE("a box of several types takes the colour of its most specific type") {
  CHECK(deciding_type({"forward", "inverse", "II", "IO", "RPM"}) == "RPM");
  CHECK(deciding_type({"forward", "inverse", "RI", "RO", "IIM"}) == "IIM");
  CHECK(deciding_type({"forward", "RO", "II"}) == "RO");
  CHECK(deciding_type({"forward", "inverse"}) == "inverse");
  const Palette paper;
  CHECK(paper.color("RO") == paper.color("II"));
  CHECK(paper.color("RI") == paper.color("IO"));
  Palette custom;
  custom.override_with("RPM=#ff00ff");
  CHECK(custom.color("RPM") == Rgb{1, 0, 1});
}
