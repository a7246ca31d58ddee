// A solver streams its solution boxes to the output as they are found: its memory does not
// grow with their number (issue 21 asks this of MPI runs; the single process is the baseline).
#include <catch2/catch.hpp>

#include <regex>
#include <string>

#include "run_solver.hpp"

namespace {

struct Footprint {
  std::size_t boxes = 0;
  double peak_mb = 0;
};

/// The solution boxes and the peak memory (getrusage's maximum resident set, which the summary
/// line reports) of a run of the 3-slider's C-space at `sigma`.
Footprint footprint(const std::string& sigma, const std::string& tag) {
  const auto run = singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER,
                                              "cspace --threads 1 --sigma " + sigma, tag);
  REQUIRE(run.exit_code == 0);
  std::smatch match;
  const std::regex summary("cspace: ([0-9]+) solution boxes, .* ([0-9]+) MB peak");
  REQUIRE(std::regex_search(run.stderr_text, match, summary));
  return {std::stoul(match[1].str()), std::stod(match[2].str())};
}

}  // namespace

TEST_CASE("a solver's peak memory stays flat while its solution boxes grow", "[memory]") {
  const Footprint small = footprint("0.0004", "streaming_small");
  const Footprint large = footprint("0.0001", "streaming_large");
  INFO(small.boxes << " boxes: " << small.peak_mb << " MB; " << large.boxes
                   << " boxes: " << large.peak_mb << " MB");
  REQUIRE(large.boxes > 3 * small.boxes);
  // Held in memory, the extra boxes (six sides of 16 bytes each, and a vector's overhead)
  // would take about 100 bytes apiece, over 10 MB here.
  const double held_mb = double(large.boxes - small.boxes) * 100.0 / 1e6;
  REQUIRE(held_mb > 10.0);
  CHECK(large.peak_mb < small.peak_mb + 2.0);
}
