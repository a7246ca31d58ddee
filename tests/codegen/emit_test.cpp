// The emitted sources as text: stable for the same input, commented with their equations,
// under a per-mechanism namespace.
#include <catch2/catch.hpp>

#include <singc/codegen.hpp>
#include <singc/frontend.hpp>

namespace {
std::vector<singc::EmittedFile> emit(const std::string& example) {
  return singc::emit_solver_sources(
      singc::compile_file(std::string(SINGC_EXAMPLES_DIR) + "/" + example + ".sym"));
}
}  // namespace

TEST_CASE("emitted sources", "[codegen]") {
  const auto files = emit("three_slider");
  REQUIRE(files.size() == 4);
  const std::string& model = files[1].contents;
  SECTION("the model file is named after the mechanism and lives in its namespace") {
    CHECK(files[1].name == "three_slider_model.cpp");
    CHECK(model.find("namespace three_slider_mechanism {") != std::string::npos);
  }
  SECTION("each kernel row is commented with the equation it came from") {
    CHECK(model.find("// e0, line 11: yA^2 + xC^2 = L1^2") != std::string::npos);
    CHECK(model.find("r[0] = x[3] + x[4] - (p[0]*p[0]);") != std::string::npos);
  }
  SECTION("the same input gives the same output") {
    const auto again = emit("three_slider");
    for (std::size_t i = 0; i < files.size(); ++i) CHECK(again[i].contents == files[i].contents);
  }
  SECTION("a model with every set has no reason for absent ones, and bounds its aspects") {
    // The 3-slider's xC is passive: its aspects are bounded by forward singularities.
    CHECK(model.find("systems,\n      nullptr, \"forward\",\n      nullptr};") !=
          std::string::npos);
  }
  SECTION("no set is a union of systems: each table ends with no alternatives") {
    CHECK(model.find("_interval_evaluate, 0, nullptr},") != std::string::npos);
    CHECK(model.find("_alternatives[]") == std::string::npos);
  }
  SECTION("the CMake project links only the singc package's solver target") {
    CHECK(files[3].contents.find("find_package(singc REQUIRED CONFIG)") != std::string::npos);
    CHECK(files[3].contents.find("singc::solver") != std::string::npos);
    CHECK(files[3].contents.find("ginac") == std::string::npos);
  }
}

TEST_CASE("a redundant arm's model says why it has no singularity sets", "[codegen]") {
  const std::string model = emit("arm3R")[1].contents;
  CHECK(model.find("\"the file names no inputs: forward, inverse, RI, RO, II, IO, RPM, IIM and all "
                   "need as many inputs as outputs; what applies is cspace, workspace\", "
                   "nullptr,\n      nullptr};") != std::string::npos);
}

TEST_CASE(
    "a set that is a union names its alternatives, and a model says why it has no "
    "workspace",
    "[codegen]") {
  const std::string model = emit("stewart_gough_links")[1].contents;
  CHECK(model.find("const char* const forward_alternatives[] = {\"lock1\", \"lock2\", "
                   "\"lock3\", \"lock4\", \"lock5\", \"lock6\"};") != std::string::npos);
  CHECK(model.find("forward_interval_evaluate, 6, forward_alternatives},") != std::string::npos);
  CHECK(model.find("lock1_interval_evaluate, 0, nullptr},") != std::string::npos);
  CHECK(model.find("RI_alternatives") == std::string::npos);
  CHECK(model.find("\"a reduced leg's range of directions is no joint limit") != std::string::npos);
}
