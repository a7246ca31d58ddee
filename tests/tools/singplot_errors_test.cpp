// singplot's errors: bad input and bad options give one `error:` line that says what is
// wrong and where, and exit code 2.
#include <catch2/catch.hpp>

#include <algorithm>

#include "run_tool.hpp"

using singplot::testing::data_path;
using singplot::testing::output_path;

namespace {

/// Runs singplot, expects exit code 2 and one line `error: ...` containing `expected`.
void check_error(const std::string& args, const std::string& expected) {
  const auto run = singplot::testing::singplot(args, "error");
  INFO("singplot " << args << "\n" << run.stderr_text);
  CHECK(run.exit_code == 2);
  CHECK(run.stderr_text.rfind("error: ", 0) == 0);
  CHECK(std::count(run.stderr_text.begin(), run.stderr_text.end(), '\n') == 1);
  CHECK(run.stderr_text.find(expected) != std::string::npos);
}

}  // namespace

TEST_CASE("an axis name not in the file is an error listing the available columns") {
  check_error(data_path("two_boxes.csv") + " --axes x,zz -o " + output_path("e.png"),
              "no column 'zz' in " + data_path("two_boxes.csv") + " (available: x, y, tA)");
}

TEST_CASE("a malformed file is an error naming the file and line") {
  SECTION("CSV: a field that is not a number") {
    check_error(data_path("malformed.csv") + " --axes x,y -o " + output_path("e.png"),
                data_path("malformed.csv") + ":3: 'zero,1' is not a pair of numbers");
  }
  SECTION("JSON: a number too large for a double (found by fuzzing)") {
    check_error(data_path("number_overflow.json") + " --axes x,x2 -o " + output_path("e.png"),
                data_path("number_overflow.json") + ": malformed JSON: number overflow");
  }
  SECTION("JSON: a document that ends early") {
    check_error(data_path("malformed.json") + " --axes x,x -o " + output_path("e.png"),
                "--axes names 'x' twice");
    check_error(data_path("malformed.json") + " --axes x,y -o " + output_path("e.png"),
                data_path("malformed.json") + ":5: malformed JSON");
  }
  SECTION("a file that does not exist") {
    check_error(output_path("no_such.csv") + " --axes x,y -o " + output_path("e.png"),
                "no_such.csv: cannot open the file");
  }
}

TEST_CASE("bad options are errors") {
  const std::string input = data_path("two_boxes.csv");
  check_error(input + " --axes x -o " + output_path("e.png"), "--axes expects two or three");
  check_error(input + " --axes x,y,tA --view north -o " + output_path("e.png"), "--view");
  check_error(input + " --axes x,y -o " + output_path("e.gif"),
              "use .png, .svg, .pdf, .vtk or .html");
  check_error(input + " --axes x,y --color RPM=orange -o " + output_path("e.png"), "#rrggbb");
  check_error(input + " --axes x,y --xlim 1,0 -o " + output_path("e.png"), "lo < hi");
  check_error(input + " --axes x,y", "give an output");
  check_error(input + " --axes x,y --frobnicate -o " + output_path("e.png"), "frobnicate");
  const std::string linkage = std::string(SINGC_EXAMPLES_DIR) + "/planar_2dof_links.sym";
  check_error(input + " --axes x,y --html " + output_path("e.html") + " --mechanism " + linkage,
              "has none of planar_2dof_links's quantities");
  check_error(input + " --axes x,y --html " + output_path("e.html") + " --mechanism " + linkage +
                  " --at AB=1",
              "the --html page draws it at the box clicked");
}

TEST_CASE("singplot --help documents every option and exits with 0") {
  const std::string help = output_path("help.txt");
  const auto run = singplot::testing::singplot("--help > " + help, "help");
  CHECK(run.exit_code == 0);
  const std::string text = singplot::testing::read_text(help);
  for (const char* option : {"--axes", "-o", "--vtk", "--degrees", "--angles", "--view", "--title",
                             "--color", "--size", "--min-box", "--xlim", "--html"})
    CHECK(text.find(option) != std::string::npos);
}

TEST_CASE("a malformed --path, or one on a 3-D plot, is an error") {
  const std::string csv = data_path("two_boxes.csv") + " -o " + output_path("e.png");
  check_error(csv + " --axes x,y --path 1,2", "--path expects at least two points X,Y;X,Y");
  check_error(csv + " --axes x,y --path '1,2;3'", "--path expects two numbers separated by ','");
  check_error(csv + " --axes x,y,tA --path '0,0;1,1'", "--path draws on a plot of two axes only");
}
