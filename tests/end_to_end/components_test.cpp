// --components end to end: the pieces of sets whose pieces are known by hand, a piece that
// crosses the angle seam, and the column and list the formats gain.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <set>

#include "run_solver.hpp"

namespace {

/// The component column of a run made with --components (its last CSV column).
std::vector<int> components_of(const std::string& solver, const std::string& args,
                               const std::string& tag) {
  const auto run = singc::testing::run_solver(solver, args + " --components", tag);
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  REQUIRE(run.columns.back() == "component");
  std::vector<int> ids;
  for (const auto& box : run.boxes) ids.push_back(box.component);
  return ids;
}

int count(const std::vector<int>& ids) {
  return int(std::set<int>(ids.begin(), ids.end()).size());
}

}  // namespace

TEST_CASE("components number the pieces of a set", "[end_to_end][components]") {
  SECTION("the 3-slider's singular configurations are 6 points") {
    const auto ids = components_of(SINGC_THREE_SLIDER_SOLVER, "all --sigma 0.005", "components_3s");
    CHECK(ids.size() == 6);
    CHECK(count(ids) == 6);
  }
  SECTION("the 2-DOF manipulator's RPM configurations are 8 points") {
    const auto ids = components_of(SINGC_PLANAR_2DOF_SOLVER, "RPM --sigma 0.01", "components_rpm");
    CHECK(count(ids) == 8);
  }
  SECTION("the crank-rocker's two assembly modes each cross the seam of the crank's angle") {
    // Each mode is a closed curve over every crank angle: boxes on both sides of pi join.
    const auto ids =
        components_of(SINGC_FOUR_BAR_LINKS_SOLVER, "cspace --sigma 0.05", "components_4bar");
    CHECK(count(ids) == 2);
  }
  SECTION("a curve set has as many pieces at sigma 0.02 as at 0.01") {
    // The 2-DOF manipulator's IO curves, the same check at ten times the cost, are in
    // bench/components.sh.
    for (const auto& [solver, tag] :
         {std::pair{SINGC_THREE_SLIDER_SOLVER, "3s"}, {SINGC_FOUR_BAR_LINKS_SOLVER, "4bar"}}) {
      const auto coarse = components_of(solver, "cspace --sigma 0.02", tag + std::string("_02"));
      const auto fine = components_of(solver, "cspace --sigma 0.01", tag + std::string("_01"));
      CHECK(count(coarse) == count(fine));
    }
  }
}

TEST_CASE("components in JSON: an id per box and the list of components",
          "[end_to_end][components]") {
  const std::string out = std::string(SINGC_TEST_OUTPUT_DIR) + "/components.json";
  const std::string command = std::string(SINGC_THREE_SLIDER_SOLVER) +
                              " all --sigma 0.005 --components --out " + out + " 2> /dev/null";
  REQUIRE(std::system(command.c_str()) == 0);
  const nlohmann::json doc = nlohmann::json::parse(singc::testing::read_file(out));
  REQUIRE(doc["components"].size() == 6);
  for (const auto& box : doc["boxes"]) CHECK(box["component"].is_number_integer());
  const auto& first = doc["components"][0];
  CHECK(first["id"] == 0);
  CHECK(first["boxes"] == 1);
  CHECK(first["bounds"].contains("yA"));
  CHECK(first["types"][0] == "forward");
}

TEST_CASE("components of all: each type's pieces and where pieces of two types meet",
          "[end_to_end][components]") {
  // The kite's folded branch is all RPM, one piece; its two IIM points are where the branches
  // cross (four_bar_kite_test.cpp): the RPM piece meets each of them.
  const std::string out = std::string(SINGC_TEST_OUTPUT_DIR) + "/components_kite.json";
  const std::string command = std::string(SINGC_FOUR_BAR_KITE_SOLVER) +
                              " all --sigma 0.05 --components --out " + out + " 2> /dev/null";
  REQUIRE(std::system(command.c_str()) == 0);
  const nlohmann::json doc = nlohmann::json::parse(singc::testing::read_file(out));
  const auto& pieces = doc["pieces"];
  CHECK(pieces["RPM"]["pieces"].size() == 1);
  CHECK(pieces["IIM"]["pieces"].size() == 2);
  CHECK(pieces["RPM"]["ids"].size() == doc["boxes"].size());
  std::set<int> met;
  for (const auto& j : doc["junctions"]) {
    if (j["types"] != nlohmann::json::array({"RPM", "IIM"})) continue;
    CHECK(j["pieces"][0] == 0);
    met.insert(j["pieces"][1].get<int>());
    // Its boxes have both types, in those pieces.
    for (const auto& b : j["boxes"]) {
      CHECK(pieces["RPM"]["ids"][b.get<std::size_t>()] == j["pieces"][0]);
      CHECK(pieces["IIM"]["ids"][b.get<std::size_t>()] == j["pieces"][1]);
    }
  }
  CHECK(met == std::set<int>{0, 1});
}
