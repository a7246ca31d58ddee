// How a solver shows its progress: the modes of --progress, the bar redrawn in place, plain
// and JSON lines, and the estimate of the time left from the recent rate of the share.
#include <catch2/catch.hpp>

#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/progress_report.hpp"

using singc::detail::ProgressMode;
using singc::detail::ProgressReport;

namespace {

singc::SolverStats at(double seconds, double share, std::size_t boxes) {
  singc::SolverStats stats;
  stats.seconds = seconds;
  stats.boxes_processed = boxes;
  stats.solution_boxes = boxes / 2;
  stats.explored =
      share >= 1.0 ? singc::ExploredShare::leaving({}) : singc::ExploredShare::of_fraction(share);
  return stats;
}

}  // namespace

TEST_CASE("the time left follows the recent rate of the share", "[progress]") {
  singc::TimeLeft left;
  CHECK_FALSE(left.seconds_left());
  left.add(1.0, 0.1);
  CHECK_FALSE(left.seconds_left());  // one sample gives no rate
  left.add(2.0, 0.2);
  REQUIRE(left.seconds_left());
  CHECK(*left.seconds_left() == Approx(8.0));
  SECTION("an early fast stretch is forgotten once it leaves the window") {
    // 0.2 in the first 2 s, then 0.1 per 10 s: the estimate follows the slow rate.
    for (double t = 12.0; t <= 42.0; t += 10.0) left.add(t, 0.2 + 0.01 * (t - 2.0));
    CHECK(*left.seconds_left() == Approx((1.0 - 0.6) / 0.01));
  }
  SECTION("no growth gives no estimate, the end gives 0") {
    left.add(3.0, 0.2);
    left.add(4.0, 0.2);
    left.add(5.0, 0.2);
    CHECK_FALSE(left.seconds_left());
    left.add(6.0, 1.0);
    CHECK(*left.seconds_left() == 0.0);
  }
}

TEST_CASE("progress is shown as a bar, lines or JSON", "[progress]") {
  std::ostringstream out;
  SECTION("a bar is redrawn in place and its line ended at the finish") {
    {
      ProgressReport report(ProgressMode::bar, out);
      report.report("", at(1.0, 0.25, 100), 3);
      report.report("", at(2.0, 0.5, 200), 3);
      report.finish("", at(3.0, 1.0, 300));
    }
    const std::string text = out.str();
    CHECK(text.rfind("\r[=======>", 0) == 0);
    CHECK(text.find(" 25.0 %") != std::string::npos);
    CHECK(text.find("\r[===============>") != std::string::npos);
    CHECK(text.find("\x1b[K") != std::string::npos);
    CHECK(text.find("\r[==============================] 100.0 %  150 solution boxes") !=
          std::string::npos);
    CHECK(text.back() == '\n');
    CHECK(std::count(text.begin(), text.end(), '\n') == 1);
  }
  SECTION("a new phase starts a new line") {
    {
      ProgressReport report(ProgressMode::bar, out);
      report.report("forward", at(1.0, 0.5, 10), 0);
      report.report("inverse", at(1.0, 0.25, 10), 0);
    }
    const std::string text = out.str();
    CHECK(text.find("\rforward [") == 0);
    CHECK(text.find("\n\rinverse [") != std::string::npos);
  }
  SECTION("the tasks of one stage share its line") {
    {
      ProgressReport report(ProgressMode::bar, out);
      report.report("labelling 1 of 9", at(1.0, 0.1, 10), 0);
      report.report("labelling 5 of 9", at(2.0, 0.5, 20), 0);
    }
    const std::string text = out.str();
    CHECK(text.find("\rlabelling 5 of 9 [") != std::string::npos);
    CHECK(std::count(text.begin(), text.end(), '\n') == 1);
    CHECK(singc::progress_stage("labelling 12 of 130") == "labelling");
    CHECK(singc::progress_stage("forward") == "forward");
    CHECK(singc::progress_stage("one of two") == "one of two");
  }
  SECTION("lines say the share, the counts and the time left") {
    ProgressReport report(ProgressMode::lines, out);
    report.report("", at(1.0, 0.25, 100), 7);
    report.report("", at(2.0, 0.5, 300), 7);
    CHECK(out.str() ==
          "progress: 25.0 % explored, 50 solution boxes, 100 boxes processed, 7 open, 100 "
          "boxes/s, 1.0 s, - left\n"
          "progress: 50.0 % explored, 150 solution boxes, 300 boxes processed, 7 open, 200 "
          "boxes/s, 2.0 s, 0:02 left\n");
  }
  SECTION("JSON lines parse, one object each") {
    ProgressReport report(ProgressMode::json, out);
    report.report("RI", at(1.0, 0.25, 100), 7);
    report.finish("RI", at(2.0, 1.0, 300));
    std::istringstream lines(out.str());
    std::string line;
    std::vector<nlohmann::json> parsed;
    while (std::getline(lines, line)) parsed.push_back(nlohmann::json::parse(line));
    REQUIRE(parsed.size() == 2);
    CHECK(parsed[0]["phase"] == "RI");
    CHECK(parsed[0]["explored"] == 0.25);
    CHECK(parsed[0]["seconds_left"].is_null());
    CHECK(parsed[0]["open"] == 7);
    CHECK(parsed[1]["explored"] == 1.0);
    CHECK(parsed[1]["seconds_left"] == 0.0);
    CHECK(parsed[1]["boxes_processed"] == 300);
  }
  SECTION("none shows nothing and gives no callbacks") {
    ProgressReport report(ProgressMode::none, out);
    CHECK_FALSE(report.for_search());
    CHECK_FALSE(report.for_phases());
    report.finish("", at(1.0, 1.0, 1));
    CHECK(out.str().empty());
  }
}

TEST_CASE("times are shown as a clock", "[progress]") {
  using singc::detail::clock_text;
  CHECK(clock_text(0.4) == "0:00");
  CHECK(clock_text(62.0) == "1:02");
  CHECK(clock_text(3723.0) == "1:02:03");
  CHECK(clock_text(std::nullopt) == "-");
}
