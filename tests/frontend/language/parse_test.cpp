// The frontend read as a user would: what a .sym file declares becomes the IR's parameters,
// quantities and variables, and what is wrong in it is a CompileError at the right place.
#include <catch2/catch.hpp>

#include "ir_helpers.hpp"

using singc::compile_mechanism;
using singc::CompileError;

TEST_CASE("the shipped examples compile into the IR", "[frontend]") {
  SECTION("the 3-slider: three coordinates, two parameters, roles as declared") {
    const auto m = singc::compile_file(singc::testing::example("three_slider"));
    CHECK(m.name == "three_slider");
    REQUIRE(m.parameters.size() == 2);
    CHECK(m.parameters[1].name == "L2");
    CHECK(m.parameters[1].default_value == 1.0);
    REQUIRE(m.quantities.size() == 3);
    CHECK(m.quantities[0].role == singc::Role::input);
    CHECK(m.quantities[1].role == singc::Role::output);
    CHECK(m.quantities[2].role == singc::Role::passive);
    CHECK(m.configuration.size() == 3);
    CHECK(m.constraints.size() == 2);
    CHECK(m.constraints[0].origin == "line 11: yA^2 + xC^2 = L1^2");
  }
  SECTION("the 2-DOF manipulator: each angle becomes a cosine and a sine variable") {
    const auto m = singc::compile_file(singc::testing::example("planar_2dof"));
    CHECK(m.quantities.size() == 8);
    REQUIRE(m.configuration.size() == 14);
    CHECK(m.configuration[0].name == "cos(tA)");
    CHECK(m.configuration[1].name == "sin(tA)");
    CHECK(m.configuration[12].name == "x");
  }
}

TEST_CASE("the language's conveniences", "[frontend]") {
  SECTION("deg ranges are radians and ranges may use parameters") {
    const auto m = compile_mechanism(
        "mechanism m\nparameter R = 2\nangle t in [-90deg, 90deg]\ncoordinate x in [-R, R]\n"
        "constraint x = R*cos(t)\ninput t\noutput x\n",
        "m.sym");
    CHECK(singc::testing::value(m.quantities[0].hi, {}) == Approx(M_PI / 2));
    CHECK(singc::testing::value(m.quantities[1].lo, {{m.parameters[0].symbol, 2.0}}) == -2.0);
  }
  SECTION("numbers are read exactly as written, whatever their exponent") {
    // 0e99999999999 is 0 (read once as 10 to that power, an integer of 1e11 digits).
    const auto m = compile_mechanism(
        "mechanism m\ncoordinate x in [-1, 1]\nconstraint x^2 - 0e99999999999 = 0.1625\n", "m.sym");
    const GiNaC::ex x = m.configuration[0].symbol;
    CHECK((m.constraints[0].polynomial - (x * x - GiNaC::numeric(13, 80))).expand().is_zero());
  }
  SECTION("cosines of angle sums expand into products of cosines and sines") {
    const auto m = compile_mechanism(
        "mechanism m\nangle a, b\nconstraint cos(a - b) = 0.5\ninput a\noutput b\n", "m.sym");
    const auto& v = m.configuration;
    const GiNaC::ex expected =
        v[0].symbol * v[2].symbol + v[1].symbol * v[3].symbol - GiNaC::numeric(1, 2);
    CHECK((m.constraints[0].polynomial - expected).expand().is_zero());
  }
}

namespace {
/// The location and message of the CompileError that compiling `text` throws.
std::string error_of(const std::string& text) {
  try {
    compile_mechanism(text, "bad.sym");
  } catch (const CompileError& e) {
    return std::to_string(e.location().line) + ":" + std::to_string(e.location().column) + ": " +
           e.message();
  }
  return "no error";
}
const std::string kHeader = "mechanism m\ncoordinate x in [-1, 1]\ncoordinate y in [-1, 1]\n";
}  // namespace

TEST_CASE("bad input is a CompileError at the offending text", "[frontend]") {
  SECTION("a variable denominator is not polynomial") {
    CHECK(error_of(kHeader + "constraint x/y = 1\ninput x\noutput y\n") ==
          "4:13: non-polynomial term: division by an expression in the coordinates or angles");
  }
  SECTION("a name that is neither declared nor a function") {
    CHECK(error_of(kHeader + "constraint x + z = 1\ninput x\noutput y\n") ==
          "4:16: unknown name 'z'");
  }
  SECTION("an angle outside cos and sin") {
    CHECK(error_of("mechanism m\nangle t\nconstraint t = 1\ninput t\noutput t\n") ==
          "3:12: angle 't' can appear only inside cos() or sin()");
  }
  SECTION("a quantity both input and output") {
    CHECK(error_of(kHeader + "constraint x + y = 1\ninput x\noutput x\n") ==
          "6:8: 'x' is already an input; it cannot also be an output");
  }
  SECTION("a number whose exponent no integer holds") {
    CHECK(error_of(kHeader + "constraint x = 0e99999999999999999999\n") ==
          "4:16: number '0e99999999999999999999' is out of range");
  }
  SECTION("an empty range") {
    CHECK(error_of("mechanism m\ncoordinate x in [1, -1]\n") ==
          "2:17: empty range for 'x': lower bound 1 exceeds upper bound -1");
  }
}
