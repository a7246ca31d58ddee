// --certify end to end: the same boxes with a certificate each, counted in the summary, in
// CSV and JSON; refused where there is no single search.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>

#include "run_solver.hpp"

namespace {

/// The boxes' sides as text, sorted: a set of boxes to compare runs by.
std::vector<std::string> sides_of(const singc::testing::Run& run) {
  std::vector<std::string> out;
  for (const auto& box : run.boxes) {
    std::string text;
    for (const auto& [name, side] : box.sides)
      text += name + std::to_string(side.first) + "," + std::to_string(side.second) + ";";
    out.push_back(text);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("certify: each box is labelled certified or not, and no box changes",
          "[end_to_end][certify]") {
  const auto plain =
      singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER, "cspace --sigma 0.05", "certify_plain");
  const auto certified = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER,
                                                    "cspace --sigma 0.05 --certify", "certify_csv");
  INFO(certified.stderr_text);
  REQUIRE(certified.exit_code == 0);
  REQUIRE(certified.columns.at(1) == "certified");
  CHECK(sides_of(plain) == sides_of(certified));
  const auto count = std::count_if(certified.boxes.begin(), certified.boxes.end(),
                                   [](const auto& box) { return box.certified; });
  CHECK(count > 0);
  CHECK_THAT(certified.stderr_text,
             Catch::Contains("; " + std::to_string(count) + " of " +
                             std::to_string(certified.boxes.size()) + " boxes certified"));
  SECTION("JSON: a flag per box and the count in the summary") {
    const std::string out = std::string(SINGC_TEST_OUTPUT_DIR) + "/certify.json";
    const std::string command = std::string(SINGC_THREE_SLIDER_SOLVER) +
                                " cspace --sigma 0.05 --certify --out " + out + " 2> /dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    const nlohmann::json doc = nlohmann::json::parse(singc::testing::read_file(out));
    std::size_t flagged = 0;
    for (const auto& box : doc["boxes"]) flagged += box["certified"].get<bool>() ? 1 : 0;
    CHECK(flagged == std::size_t(count));
    CHECK(doc["summary"]["certified_boxes"] == flagged);
  }
}

TEST_CASE("certify: it applies to one set's search", "[end_to_end][certify]") {
  const auto run =
      singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER, "all --certify", "certify_all");
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.stderr_text, Catch::Contains("--certify applies to the search of one set"));
}

TEST_CASE("certify: --certified-sigma keeps proven boxes whole up to S2", "[end_to_end][certify]") {
  const auto fine = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER, "cspace --sigma 0.005",
                                               "certified_sigma_fine");
  const auto coarse = singc::testing::run_solver(
      SINGC_THREE_SLIDER_SOLVER, "cspace --sigma 0.005 --certified-sigma 0.1", "certified_sigma");
  INFO(coarse.stderr_text);
  REQUIRE(coarse.exit_code == 0);
  // It implies --certify: every box says whether it is proven, and the wide ones are.
  REQUIRE(coarse.columns.at(1) == "certified");
  std::size_t wide = 0;
  for (const auto& box : coarse.boxes) {
    double widest = 0.0;
    for (const auto& [name, side] : box.sides) widest = std::max(widest, side.second - side.first);
    if (widest < 0.005) continue;
    ++wide;
    CHECK(box.certified);
  }
  CHECK(wide > 10);
  CHECK(coarse.boxes.size() * 4 < fine.boxes.size());
  CHECK_THAT(coarse.stderr_text, Catch::Contains("; " + std::to_string(wide) +
                                                 " certified boxes kept wider than sigma"));
  SECTION("S2 below sigma, or for all, is a usage error") {
    CHECK(singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER,
                                     "cspace --sigma 0.1 --certified-sigma 0.05", "certified_low")
              .exit_code == 2);
    const auto all = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER,
                                                "all --certified-sigma 0.5", "certified_all");
    CHECK(all.exit_code == 2);
    CHECK_THAT(all.stderr_text, Catch::Contains("--certified-sigma applies to the search of one"));
  }
}
