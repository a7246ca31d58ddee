// solver_main(): the command line of a generated solver, run in-process with argv arrays.
#include "singular_models.hpp"
#include "test_models.hpp"

#include <singc/solver_main.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

struct Outcome {
  int code;
  std::string out;
  std::string err;
};

/// Redirects std::cout and std::cerr for the lifetime of the object.
class Capture {
 public:
  Capture() : old_out_(std::cout.rdbuf(out.rdbuf())), old_err_(std::cerr.rdbuf(err.rdbuf())) {}
  ~Capture() {
    std::cout.rdbuf(old_out_);
    std::cerr.rdbuf(old_err_);
  }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  std::ostringstream out, err;

 private:
  std::streambuf* old_out_;
  std::streambuf* old_err_;
};

/// Runs the model's solver_main as `NAME ARGS...`, by default the 3-slider's.
Outcome run(std::vector<std::string> args,
            const singc::Model& model = singc::test::three_slider()) {
  args.insert(args.begin(), model.name);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  Capture capture;
  const int code = singc::solver_main(static_cast<int>(args.size()), argv.data(), model);
  return {code, capture.out.str(), capture.err.str()};
}

/// A usage error: exit code 2 and exactly one line on stderr starting "error: ".
void check_usage_error(const std::vector<std::string>& args, const std::string& message,
                       const singc::Model& model = singc::test::three_slider()) {
  INFO("args: " << args.size() << " starting " << (args.empty() ? "" : args[0]));
  const Outcome o = run(args, model);
  CHECK(o.code == 2);
  CHECK_THAT(o.err, StartsWith("error: "));
  CHECK_THAT(o.err, Contains(message));
  CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  CHECK(o.out.empty());
}

}  // namespace

TEST_CASE("the solver's --help describes the options, sets, parameters and quantities",
          "[solver_main]") {
  const Outcome o = run({"--help"});
  CHECK(o.code == 0);
  CHECK_THAT(o.out, Contains("--sigma") && Contains("--fix") && Contains("--format"));
  CHECK_THAT(o.out, Contains("Sets:") && Contains("cspace     the configuration space") &&
                        Contains("IO         impossible output") &&
                        Contains("workspace  workspace boundary: without joint limits, the IO"));
  CHECK_THAT(o.out, Contains("--epsilon E=1e-4"));
  // The test model lacks most singularity systems, so `all` is not offered.
  CHECK_THAT(o.out, !Contains("all  "));
  CHECK_THAT(o.out, Contains("L1 (1), L2 (1)"));
  CHECK_THAT(o.out, Contains("yA (coordinate)"));
}

TEST_CASE("workspace is the IO set of a model without a system of that name", "[solver_main]") {
  SECTION("when the model has the sets of method.md, workspace computes IO") {
    const Outcome io = run({"IO", "--sigma", "0.2", "--threads", "1"});
    const Outcome workspace = run({"workspace", "--sigma", "0.2", "--threads", "1"});
    REQUIRE(io.code == 0);
    CHECK(workspace.code == 0);
    // The same boxes, labelled with the set asked for.
    std::string relabelled = io.out;
    for (std::size_t at = 0; (at = relabelled.find("\nIO,", at)) != std::string::npos;)
      relabelled.replace(at, 4, "\nworkspace,");
    CHECK(std::count(io.out.begin(), io.out.end(), '\n') > 2);
    CHECK(workspace.out == relabelled);
  }
  SECTION("when it lacks them, the sets asked for are refused with the reason") {
    singc::Model redundant = singc::test::three_slider();
    redundant.absent_sets = "a redundant mechanism (2 inputs, 1 output): ...";
    check_usage_error({"workspace"},
                      "no set 'workspace' for three_slider: a redundant mechanism (2 inputs, 1 "
                      "output): ... (sets: cspace, IO)",
                      redundant);
    check_usage_error({"forward"}, "no set 'forward' for three_slider: a redundant", redundant);
    check_usage_error({"nope"}, "unknown set 'nope' (sets: cspace, IO)", redundant);
  }
  SECTION("when the model says why it has no workspace, workspace is refused with the reason") {
    singc::Model legs = singc::test::three_slider();
    legs.absent_workspace = "a reduced leg's range of directions is no joint limit ...";
    check_usage_error({"workspace"},
                      "no set 'workspace' for three_slider: a reduced leg's range of directions "
                      "is no joint limit ... (sets: cspace, IO)",
                      legs);
    CHECK(run({"IO", "--sigma", "0.2", "--threads", "1"}, legs).code == 0);
  }
}

TEST_CASE("usage errors return 2 with one error line", "[solver_main]") {
  check_usage_error({"nope"}, "unknown set 'nope' (sets: cspace, IO, workspace)");
  check_usage_error({"all"},
                    "the set 'all' needs the systems of every singularity type; the mechanism "
                    "lacks forward, inverse, RI, RO, II, RPM, IIM (sets: cspace, IO, workspace)");
  check_usage_error({}, "SET is required");
  check_usage_error({"cspace", "--bogus"}, "--bogus");
  check_usage_error({"cspace", "--param", "NOPE=1"},
                    "--param NOPE=1: the mechanism has no parameter 'NOPE' (parameters: L1, L2)");
  check_usage_error({"cspace", "--param", "L1"}, "expected NAME=VALUE");
  check_usage_error({"cspace", "--param", "L1=abc"}, "'abc' is not a number");
  check_usage_error({"cspace", "--fix", "NOPE=1"}, "no quantity 'NOPE' (quantities: yA, yB, xC)");
  check_usage_error({"cspace", "--fix", "yA=30deg"}, "degrees only apply to angles");
  check_usage_error({"cspace", "--sigma", "-1"}, "sigma must be > 0");
  check_usage_error({"cspace", "--sigma", "abc"}, "--sigma abc: 'abc' is not a number");
  check_usage_error({"cspace", "--rho", "1.5"}, "rho must be in (0, 1]");
  check_usage_error({"cspace", "--format", "xml"}, "--format xml: unknown format");
  check_usage_error({"IO", "--epsilon", "-1"}, "epsilon must be >= 0");
  // Parameters that make a range empty are caught by bind.
  check_usage_error({"cspace", "--param", "L1=-3"}, "range of 'yA'");
}

TEST_CASE("a run writes a CSV file and a summary line", "[solver_main]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "singc_main_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "cspace.csv";
  const Outcome o = run({"cspace", "--sigma", "0.2", "--param", "L2=0.8", "--out", path.string()});
  CHECK(o.code == 0);
  CHECK(o.out.empty());
  CHECK_THAT(o.err, StartsWith("cspace: ") && Contains("solution boxes"));

  std::ifstream in(path);
  std::string header, row;
  REQUIRE(std::getline(in, header));
  CHECK(header == "types,yA.lo,yA.hi,yB.lo,yB.hi,xC.lo,xC.hi");
  int rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    CHECK_THAT(row, StartsWith("cspace,"));
    std::istringstream fields(row.substr(7));
    std::vector<double> values;
    for (std::string field; std::getline(fields, field, ',');) values.push_back(std::stod(field));
    REQUIRE(values.size() == 6);
    for (std::size_t i = 0; i < 6; i += 2) CHECK(values[i] <= values[i + 1]);
  }
  CHECK(rows > 10);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a run with --format json and a fix writes JSON to stdout", "[solver_main]") {
  const Outcome o = run({"cspace", "--sigma", "0.1", "--fix", "xC=0", "--format", "json"});
  REQUIRE(o.code == 0);
  const nlohmann::json doc = nlohmann::json::parse(o.out);
  CHECK(doc["fixed"]["xC"] == 0.0);
  CHECK(doc["complete"] == true);
  // With xC = 0 the C-space is the four points (+-1, +-1, 0).
  CHECK(doc["boxes"].size() >= 4);
  for (const nlohmann::json& box : doc["boxes"]) {
    CHECK(std::abs(std::abs(box["yA"][0].get<double>()) - 1.0) < 0.1);
    CHECK(box["xC"][1].get<double>() - box["xC"][0].get<double>() < 1e-15);
  }
}

TEST_CASE("the epsilon option reaches the inequality rows of a singularity set", "[solver_main]") {
  SECTION("the default finds the four IO configurations (+-1, +-1, 0)") {
    const Outcome o = run({"IO", "--sigma", "0.01", "--format", "json"});
    REQUIRE(o.code == 0);
    CHECK_THAT(o.err, StartsWith("IO: "));
    const nlohmann::json doc = nlohmann::json::parse(o.out);
    CHECK(doc["set"] == "IO");
    REQUIRE(doc["boxes"].size() >= 4);
    for (const nlohmann::json& box : doc["boxes"]) {
      CHECK(box["types"] == nlohmann::json({"IO"}));
      CHECK(std::abs(std::abs(box["yA"][0].get<double>()) - 1.0) < 0.01);
      CHECK(std::abs(std::abs(box["yB"][0].get<double>()) - 1.0) < 0.01);
    }
  }
  SECTION("an epsilon above the largest w_o^2 = 16 leaves none") {
    const Outcome o = run({"IO", "--sigma", "0.01", "--epsilon", "17"});
    REQUIRE(o.code == 0);
    CHECK(o.out == "types,yA.lo,yA.hi,yB.lo,yB.hi,xC.lo,xC.hi\n");
  }
}

TEST_CASE("the set all labels each singular box with its types", "[solver_main]") {
  const singc::Model& model = singc::test::slider_singularity_model();
  SECTION("--help lists it after the model's sets, each with its description") {
    const Outcome o = run({"--help"}, model);
    REQUIRE(o.code == 0);
    CHECK_THAT(o.out, Contains("forward    a 3-slider singularity set") &&
                          Contains("IIM        a 3-slider singularity set") &&
                          Contains("workspace  workspace boundary: without joint limits, the IO") &&
                          Contains("all        the singular configurations"));
  }
  SECTION("CSV: one row per box, the types joined with ';'") {
    const Outcome o = run({"all", "--sigma", "0.001"}, model);
    REQUIRE(o.code == 0);
    std::istringstream in(o.out);
    std::string header, row;
    REQUIRE(std::getline(in, header));
    CHECK(header == "types,yA.lo,yA.hi,yB.lo,yB.hi,xC.lo,xC.hi");
    std::set<std::string> types;
    int rows = 0;
    while (std::getline(in, row)) {
      ++rows;
      types.insert(row.substr(0, row.find(',')));
    }
    // (+-1, +-0.8, 0) and (+-0.6, 0, +-0.8), each once (method.md section 5).
    CHECK(rows == 8);
    CHECK(types == std::set<std::string>{"forward;inverse;II;IO;RPM", "forward;RO;II"});
    CHECK_THAT(o.err, StartsWith("all: ") && Contains("membership tests") &&
                          Contains("LPs solved in all"));
    CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  }
  SECTION("JSON: the set is all, the types an array; progress names the phases") {
    const Outcome o = run({"all", "--sigma", "0.01", "--format", "json", "--progress"}, model);
    REQUIRE(o.code == 0);
    const nlohmann::json doc = nlohmann::json::parse(o.out);
    CHECK(doc["set"] == "all");
    REQUIRE(doc["boxes"].size() == 8);
    for (const nlohmann::json& box : doc["boxes"]) {
      CHECK(box["types"].is_array());
      const std::string first = box["types"][0];
      CHECK((first == "forward" || first == "inverse"));
    }
    CHECK(doc["summary"]["solution_boxes"] == doc["boxes"].size());
    CHECK(doc["complete"] == true);
  }
  SECTION("a bad --epsilon is a usage error") {
    check_usage_error({"all", "--epsilon", "x"}, "--epsilon x: 'x' is not a number", model);
    check_usage_error({"alll"},
                      "(sets: forward, inverse, RI, RO, II, IO, RPM, IIM, workspace, all)", model);
  }
}
