// The 3-slider's singularity sets (method.md section 5), end to end: each set, for both
// geometries, gives exactly the configurations the method derives by hand, and `all` labels
// each with exactly its types. sigma^2 is kept below epsilon (1e-4 by default), so that the
// ||w||^2 >= epsilon inequalities decide at the sigma scale.
#include <catch2/catch.hpp>

#include <array>
#include <set>

#include "three_slider_points.hpp"

namespace {

using Point = singc::testing::SliderPoint;
using Types = std::set<std::string>;

struct Singular {
  Point q;
  Types types;  // every set it belongs to, forward and inverse included
};

constexpr double kSigma = 0.005;

/// method.md section 5, with every sign combination spelled out.
std::vector<Singular> expected(double L2) {
  std::vector<Singular> out;
  const Types rpm = {"forward", "inverse", "II", "IO", "RPM"};
  for (double yA : {-1.0, 1.0})
    for (double yB : {-L2, L2}) out.push_back({{yA, yB, 0.0}, rpm});
  if (L2 == 1.0) {
    for (double xC : {-1.0, 1.0})
      out.push_back({{0.0, 0.0, xC}, {"forward", "inverse", "RI", "RO", "IIM"}});
  } else {
    const double yA = std::sqrt(1.0 - L2 * L2);
    for (double a : {-yA, yA})
      for (double xC : {-L2, L2}) out.push_back({{a, 0.0, xC}, {"forward", "RO", "II"}});
  }
  return out;
}

using singc::testing::inside;

singc::testing::Run run(const std::string& set, double L2) {
  const std::string args = set + " --sigma " + std::to_string(kSigma) +
                           (L2 == 1.0 ? "" : " --param L2=" + std::to_string(L2));
  return singc::testing::run_solver(SINGC_THREE_SLIDER_SOLVER, args,
                                    "three_slider_" + set + "_" + std::to_string(L2));
}

/// Every box is within sigma of a configuration of the set, and each of those is in a box.
void check_set(const std::string& set, double L2) {
  const auto result = run(set, L2);
  INFO(set << ", L2 = " << L2 << ": " << result.stderr_text);
  REQUIRE(result.exit_code == 0);
  std::vector<Point> members;
  for (const auto& s : expected(L2))
    if (s.types.count(set)) members.push_back(s.q);
  for (const auto& box : result.boxes) {
    CHECK(box.types == set);
    bool near = false;
    for (const Point& p : members) near = near || inside(box, p, kSigma);
    CHECK(near);
  }
  for (const Point& p : members) {
    bool covered = false;
    for (const auto& box : result.boxes) covered = covered || inside(box, p, 1e-9);
    INFO("configuration (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
    CHECK(covered);
  }
}

std::string joined(const Types& types) {
  // The fixed order of the `types` column.
  std::string out;
  for (const char* t : {"forward", "inverse", "RI", "RO", "II", "IO", "RPM", "IIM"})
    if (types.count(t)) out += (out.empty() ? "" : ";") + std::string(t);
  return out;
}

}  // namespace

TEST_CASE("the 3-slider's singularity sets, one by one", "[end-to-end][singular]") {
  for (const double L2 : {1.0, 0.8})
    for (const char* set : {"forward", "inverse", "RI", "RO", "II", "IO", "RPM", "IIM"}) {
      SECTION(std::string(set) + " with L2 = " + std::to_string(L2)) {
        check_set(set, L2);
      }
    }
}

TEST_CASE("the 3-slider's `all`: each singular configuration with all its types",
          "[end-to-end][singular]") {
  for (const double L2 : {1.0, 0.8}) {
    SECTION("L2 = " + std::to_string(L2)) {
      const auto result = run("all", L2);
      INFO(result.stderr_text);
      REQUIRE(result.exit_code == 0);
      const auto singular = expected(L2);
      for (const auto& box : result.boxes) {
        const Singular* near = nullptr;
        for (const auto& s : singular)
          if (inside(box, s.q, kSigma)) near = &s;
        REQUIRE(near != nullptr);
        CHECK(box.types == joined(near->types));
      }
      for (const auto& s : singular) {
        bool covered = false;
        for (const auto& box : result.boxes) covered = covered || inside(box, s.q, 1e-9);
        CHECK(covered);
      }
    }
  }
}

TEST_CASE("slices of a singularity set with --fix", "[end-to-end][singular]") {
  SECTION("RO with L2 = 0.8 and xC fixed at 0.8: the two points (+-0.6, 0, 0.8)") {
    const auto result = singc::testing::run_solver(
        SINGC_THREE_SLIDER_SOLVER, "RO --sigma 0.005 --param L2=0.8 --fix xC=0.8", "ro_slice");
    INFO(result.stderr_text);
    REQUIRE(result.exit_code == 0);
    const std::vector<Point> slice = {{-0.6, 0.0, 0.8}, {0.6, 0.0, 0.8}};
    for (const auto& box : result.boxes) {
      bool near = false;
      for (const Point& p : slice) near = near || inside(box, p, kSigma);
      CHECK(near);
    }
    for (const Point& p : slice) {
      bool covered = false;
      for (const auto& box : result.boxes) covered = covered || inside(box, p, 1e-9);
      CHECK(covered);
    }
  }
  SECTION("RPM with yA fixed where the set has no point: no box") {
    const auto result = singc::testing::run_solver(
        SINGC_THREE_SLIDER_SOLVER, "RPM --sigma 0.005 --fix yA=0.5", "rpm_empty_slice");
    REQUIRE(result.exit_code == 0);
    CHECK(result.boxes.empty());
  }
}
