// Joint limits in the links form: a planar revolute joint's range, whose angle is the
// difference of two links' angles, becomes one inequality of every set; here it is checked
// against the joint angle at sampled configurations, inside and outside the range.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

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
        if (row.origin.find(": joint J") != std::string::npos) ++limits;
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
