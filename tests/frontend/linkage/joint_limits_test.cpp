// Joint limits in the links form: a planar revolute joint's range, whose angle is the
// difference of two links' angles, becomes one inequality of every set; here it is checked
// against the joint angle at sampled configurations, inside and outside the range.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "ir_helpers.hpp"

namespace {

using singc::testing::value;

const char* const kLimitedArm = R"(mechanism arm2R
ground base: O = (0, 0)
link link1: O = (0, 0), A = (4, 0)
link link2: A = (4, 0), E = (6, 0)
revolute J1: base.O, link1.O in [-60deg, 60deg]
revolute J2: link1.A, link2.A in [10deg, 200deg]
input rate(J1), rate(J2)
output velocity(link2.E)
)";

/// The configuration variables at the links' angles (radians); E's coordinates are not needed.
GiNaC::exmap at_angles(const singc::ir::Mechanism& m, double link1, double link2) {
  GiNaC::exmap at;
  for (const auto& v : m.configuration) {
    const std::string& q = m.quantities[v.quantity].name;
    const double t = q == "link1" ? link1 : link2;
    if (v.kind == singc::VariableKind::cosine) at[v.symbol] = std::cos(t);
    if (v.kind == singc::VariableKind::sine) at[v.symbol] = std::sin(t);
  }
  return at;
}

}  // namespace

TEST_CASE("a planar revolute joint's range bounds the difference of its links' angles",
          "[frontend][limits]") {
  const auto m = singc::compile_mechanism(kLimitedArm, "arm2R.sym");
  REQUIRE(m.limits.size() == 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double link1 = angle(rng), link2 = angle(rng);
    const double j1 = link1, j2 = std::remainder(link2 - link1 - M_PI * 105 / 180, 2 * M_PI);
    // J2's range [10, 200] deg is 105 +- 95 deg; J1's is 0 +- 60 deg.
    const bool in1 = std::abs(j1) < M_PI / 3, in2 = std::abs(j2) < M_PI * 95 / 180;
    const double margin1 = std::abs(std::abs(j1) - M_PI / 3);
    const double margin2 = std::abs(std::abs(j2) - M_PI * 95 / 180);
    if (margin1 < 1e-6 || margin2 < 1e-6) continue;
    const auto at = at_angles(m, link1, link2);
    CHECK((value(m.limits[0].polynomial, at) >= 0) == in1);
    CHECK((value(m.limits[1].polynomial, at) >= 0) == in2);
    (in1 && in2 ? inside : outside)++;
  }
  CHECK(inside > 20);
  CHECK(outside > 20);

  SECTION("every set has the limits among its inequalities") {
    for (const auto& s : m.systems) {
      INFO(s.name);
      int limits = 0;
      for (const auto& row : s.inequalities)
        if (row.origin.find("(cos(J") != std::string::npos) ++limits;
      CHECK(limits == 2);
    }
  }

  SECTION("a range of the whole circle is no limit") {
    std::string text = kLimitedArm;
    text.replace(text.find("[10deg, 200deg]"), 15, "[-180deg, 180deg]");
    CHECK(singc::compile_mechanism(text, "arm2R.sym").limits.size() == 1);
  }
}

TEST_CASE("a file without inputs and outputs gives its configuration space only",
          "[frontend][limits]") {
  SECTION("links and joints") {
    const auto m = singc::compile_mechanism(R"(mechanism arm2R
ground base: O = (0, 0)
link link1: O = (0, 0), A = (4, 0)
link link2: A = (4, 0), E = (6, 0)
revolute J1: base.O, link1.O in [-60deg, 60deg]
revolute J2: link1.A, link2.A in [10deg, 200deg]
)",
                                            "arm2R.sym");
    REQUIRE(m.systems.size() == 1);
    CHECK(m.systems[0].name == "cspace");
    CHECK(m.velocity.columns.empty());
    // What the solver says when workspace or a singularity set is asked for.
    CHECK_THAT(m.absent_sets, Catch::StartsWith("the file names no outputs, so there is no "
                                                "velocity equation") &&
                                  Catch::Contains("workspace needs outputs"));
  }
  SECTION("equations") {
    const auto m = singc::compile_mechanism(R"(mechanism circle
coordinate x in [-2, 2]
coordinate y in [-2, 2]
constraint x^2 + y^2 = 1
)",
                                            "circle.sym");
    REQUIRE(m.systems.size() == 1);
    CHECK(m.systems[0].name == "cspace");
  }
}

namespace {

/// The text without the first occurrence of `piece`.
std::string without(std::string text, const std::string& piece) {
  return text.erase(text.find(piece), piece.size());
}

/// Names of the mechanism's systems, in order.
std::vector<std::string> set_names(const singc::ir::Mechanism& m) {
  std::vector<std::string> names;
  for (const auto& s : m.systems) names.push_back(s.name);
  return names;
}

/// g at the quantity values q, and its change per unit of `quantity` there (central
/// differences).
std::pair<double, double> limit_and_slope(const singc::ir::Mechanism& m,
                                          const singc::ir::JointLimit& limit,
                                          std::map<std::string, double> q,
                                          const std::vector<std::string>& moving) {
  const double g = value(limit.polynomial, singc::testing::at_quantities(m, q)), h = 1e-6;
  auto moved = [&](double by) {
    auto p = q;
    for (const std::string& name : moving) p[name] += by;
    return value(limit.polynomial, singc::testing::at_quantities(m, p));
  };
  return {g, (moved(h) - moved(-h)) / (2 * h)};
}

}  // namespace

TEST_CASE("a limit's rate is the derivative of its g along its joint", "[frontend][limits]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  SECTION("planar revolute joints: turning J2 turns link2, turning J1 turns both links") {
    const auto m = singc::compile_mechanism(kLimitedArm, "arm2R.sym");
    REQUIRE(m.limits.size() == 2);
    for (int trial = 0; trial < 50; ++trial) {
      const std::map<std::string, double> q{
          {"link1", angle(rng)}, {"link2", angle(rng)}, {"E.x", 0}, {"E.y", 0}};
      const auto at = singc::testing::at_quantities(m, q);
      const std::vector<std::vector<std::string>> moving = {{"link1", "link2"}, {"link2"}};
      for (int k = 0; k < 2; ++k) {
        const auto [g, slope] = limit_and_slope(m, m.limits[k], q, moving[k]);
        CHECK(g <= 1 + 1e-12);
        CHECK(value(m.limits[k].rate, at) == Approx(slope).margin(1e-6));
        CHECK(m.velocity.columns[m.limits[k].column].name == m.limits[k].name + "'");
      }
    }
  }
  SECTION("a prismatic joint and a spatial revolute joint: their quantities") {
    const auto m = singc::compile_mechanism(R"(mechanism arm_rp
ground base: O = (0, 0, 0)
link turret: O = (0, 0, 0)
link boom: O = (0, 0, 0), E = (1, 0, 0)
revolute J: base.O, turret.O about (0, 0, 1) in [-30deg, 120deg]
prismatic P: turret.O, boom.O along (1, 0, 0) in [0.5, 2]
output rate(J), rate(P)
)",
                                            "arm_rp.sym");
    REQUIRE(m.limits.size() == 2);
    for (const auto& limit : m.limits) CHECK(limit.in_range);
    for (int trial = 0; trial < 50; ++trial) {
      std::map<std::string, double> q{{"J", angle(rng)},
                                      {"P", 0.5 + 1.5 * (angle(rng) + M_PI) / (2 * M_PI)}};
      for (const auto& v : m.quantities)
        if (!q.count(v.name)) q[v.name] = 0;  // E's coordinates: not in g
      const auto at = singc::testing::at_quantities(m, q);
      for (const auto& limit : m.limits) {
        const auto [g, slope] = limit_and_slope(m, limit, q, {limit.name});
        CHECK(g <= 1 + 1e-12);
        CHECK(value(limit.rate, at) == Approx(slope).margin(1e-6));
      }
    }
    // g >= 0 exactly in the range: at the ends it is 0, in the middle 1.
    const auto at = [&](double j, double p) {
      std::map<std::string, double> q{{"J", j}, {"P", p}};
      for (const auto& v : m.quantities)
        if (!q.count(v.name)) q[v.name] = 0;
      return singc::testing::at_quantities(m, q);
    };
    CHECK(value(m.limits[0].polynomial, at(-M_PI / 6, 1)) == Approx(0).margin(1e-12));
    CHECK(value(m.limits[0].polynomial, at(M_PI * 45 / 180, 1)) == Approx(1));
    CHECK(value(m.limits[1].polynomial, at(0, 2)) == Approx(0).margin(1e-12));
    CHECK(value(m.limits[1].polynomial, at(0, 1.25)) == Approx(1));
  }
}

TEST_CASE("a slice keeps the limits that still constrain", "[frontend][limits]") {
  SECTION("fixing link1 leaves J2's limit, over link2, and drops J1's") {
    const auto m = singc::compile_mechanism(kLimitedArm, "arm2R.sym", {{"link1", 0.5, false}});
    REQUIRE(m.limits.size() == 1);
    CHECK(m.limits[0].name == "J2");
  }
  SECTION("fixing it outside J1's limits is refused") {
    CHECK_THROWS_WITH(singc::compile_mechanism(kLimitedArm, "arm2R.sym", {{"link1", 1.5, false}}),
                      Catch::Contains("--fix puts joint J1 outside its limits"));
  }
}

TEST_CASE("one rule for the sets in both forms: as many inputs as outputs, or workspace only",
          "[frontend][limits]") {
  using Names = std::vector<std::string>;
  SECTION("a redundant mechanism in equations has cspace and workspace, and says why") {
    const auto m = singc::compile_mechanism(R"(mechanism plane
coordinate x, y, z in [-1, 1]
constraint x + y + z = 1
input x, y
output z
)",
                                            "plane.sym");
    CHECK(set_names(m) == Names{"cspace", "workspace"});
    CHECK_THAT(m.absent_sets, Catch::StartsWith("a redundant mechanism (2 inputs, 1 output): "
                                                "forward, inverse, RI, RO, II, IO, RPM, IIM and "
                                                "all need as many inputs as outputs"));
    CHECK_THAT(m.absent_sets, Catch::EndsWith("what applies is cspace, workspace"));
  }
  SECTION("a redundant arm of links with outputs only") {
    const auto m =
        singc::compile_mechanism(without(kLimitedArm, "input rate(J1), rate(J2)\n"), "arm2R.sym");
    CHECK(set_names(m) == Names{"cspace", "workspace"});
    CHECK_THAT(m.absent_sets, Catch::StartsWith("the file names no inputs"));
  }
  SECTION("limits add workspace to the sets of method.md; without them workspace is IO") {
    const Names all{"cspace", "forward", "inverse", "RI", "RO", "II", "IO", "RPM", "IIM"};
    const auto limited = singc::compile_mechanism(kLimitedArm, "arm2R.sym");
    Names with = all;
    with.push_back("workspace");
    CHECK(set_names(limited) == with);
    CHECK(limited.absent_sets.empty());
    const std::string free =
        without(without(kLimitedArm, " in [-60deg, 60deg]"), " in [10deg, 200deg]");
    CHECK(set_names(singc::compile_mechanism(free, "arm2R.sym")) == all);
  }
}

TEST_CASE("a slice that fixes an output holds it for workspace", "[frontend][limits]") {
  // The 3-RPR at a fixed orientation: its platform's angular velocity is an output, and with
  // the angle fixed the workspace is where P reaches at that angle, so w has only P's two
  // components in ||w||^2 >= epsilon (the other sets stay slices of the mechanism's).
  const auto whole = singc::compile_file(singc::testing::example("three_rpr"));
  const auto slice =
      singc::compile_file(singc::testing::example("three_rpr"), {{"platform", 0.0, false}});
  auto norm_terms = [](const singc::ir::Mechanism& m) {
    for (const auto& s : m.systems)
      if (s.name == "workspace")
        for (const auto& row : s.inequalities)
          if (row.origin == "||w||^2 >= epsilon") return row.terms.size();
    return std::size_t(0);
  };
  CHECK(norm_terms(whole) == 3);
  CHECK(norm_terms(slice) == 2);
  REQUIRE(slice.limits.size() == 3);
  for (const auto& limit : slice.limits) CHECK(limit.in_range);
}
