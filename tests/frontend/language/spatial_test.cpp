// The spatial part of the language: vectors, matrices, rotations, `singular` matrices and
// compile-time slices (--fix), read as a user writes them.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "ir_helpers.hpp"

using singc::compile_mechanism;

namespace {

/// Values of the configuration variables by name, for evaluating IR expressions.
GiNaC::exmap at(const singc::ir::Mechanism& m, const std::map<std::string, double>& values) {
  GiNaC::exmap out;
  for (const auto& v : m.configuration) out[v.symbol] = values.at(v.name);
  for (const auto& p : m.parameters) out[p.symbol] = p.default_value;
  return out;
}

double value_of(const GiNaC::ex& e, const GiNaC::exmap& point) {
  return GiNaC::ex_to<GiNaC::numeric>(e.subs(point).evalf()).to_double();
}

std::string error_of(const std::string& text) {
  try {
    compile_mechanism(text, "bad.sym");
  } catch (const singc::CompileError& e) {
    return std::to_string(e.location().line) + ":" + std::to_string(e.location().column) + ": " +
           e.message();
  }
  return "no error";
}

}  // namespace

TEST_CASE("vectors and matrices lower to one polynomial per entry", "[frontend][spatial]") {
  SECTION("a vector constraint is one equation per component that is not 0 = 0") {
    const auto m = compile_mechanism(
        "mechanism m\ncoordinate x, y in [-2, 2]\nvector p = (x, y, 0)\n"
        "constraint p + (1, 0, 0) = (0, y, 0) + (0, 0, 0)\nconstraint x^2 + y^2 = 1\n",
        "m.sym");
    REQUIRE(m.constraints.size() == 2);
    CHECK(m.constraints[0].origin == "line 4 (entry 1): p + (1, 0, 0) = (0, y, 0) + (0, 0, 0)");
    const auto& x = m.configuration[0].symbol;
    CHECK((m.constraints[0].polynomial - (x + 1)).expand().is_zero());
  }
  SECTION("dot, cross and a matrix times a vector") {
    const auto m = compile_mechanism(
        "mechanism m\ncoordinate x, y in [-2, 2]\nvector u = (x, y, 1)\n"
        "matrix M = rows((1, 2, 0), (0, 1, 0), (0, 0, 3))\n"
        "constraint dot(cross(u, (0, 0, 1)), M * u) = 1\nconstraint x = y\n",
        "m.sym");
    // cross(u, e_z) = (y, -x, 0); M u = (x + 2y, y, 3): the dot is xy + 2y^2 - xy = 2y^2.
    const auto& y = m.configuration[1].symbol;
    CHECK((m.constraints[0].polynomial - (2 * y * y - 1)).expand().is_zero());
  }
  SECTION("Rz Ry Rx of angles is the Euler rotation, entries in the cosines and sines") {
    const auto m = compile_mechanism(
        "mechanism m\nangle a, b, c\nmatrix R = Rz(a) * Ry(b) * Rx(c)\n"
        "constraint R * (1, 0, 0) = (1, 0, 0)\ninput a\noutput b\n",
        "m.sym");
    // R e_x is R's first column: (ca cb, sa cb, -sb).
    REQUIRE(m.constraints.size() == 3);
    const double a = 0.3, b = -0.7, c = 1.1;
    const auto point = at(m, {{"cos(a)", std::cos(a)},
                              {"sin(a)", std::sin(a)},
                              {"cos(b)", std::cos(b)},
                              {"sin(b)", std::sin(b)},
                              {"cos(c)", std::cos(c)},
                              {"sin(c)", std::sin(c)}});
    CHECK(value_of(m.constraints[0].polynomial, point) == Approx(std::cos(a) * std::cos(b) - 1));
    CHECK(value_of(m.constraints[1].polynomial, point) == Approx(std::sin(a) * std::cos(b)));
    CHECK(value_of(m.constraints[2].polynomial, point) == Approx(-std::sin(b)));
  }
}

TEST_CASE("the Stewart-Gough examples", "[frontend][spatial]") {
  SECTION("Euler angles: no constraints, only the set J over the pose and a kernel vector") {
    const auto m = singc::compile_file(singc::testing::example("stewart_gough"));
    CHECK(m.constraints.empty());
    REQUIRE(m.systems.size() == 1);
    CHECK(m.systems[0].name == "J");
    CHECK(m.singular.at(0).entries.rows() == 6);
  }
  SECTION("unit columns: orthonormality is six constraints, three of them from cross(s, t) = w") {
    const auto m = singc::compile_file(singc::testing::example("stewart_gough_columns"));
    REQUIRE(m.constraints.size() == 6);
    CHECK(m.constraints[5].origin.find("(entry 3): cross(s, t) = w") != std::string::npos);
    REQUIRE(m.systems.size() == 2);
    CHECK(m.systems[0].name == "cspace");
    CHECK(m.systems[1].name == "J");
  }
}

TEST_CASE("a singular matrix becomes a set of its own", "[frontend][spatial]") {
  SECTION("without inputs and outputs only the matrix's set is built") {
    const auto m = compile_mechanism(
        "mechanism m\ncoordinate x, y in [-2, 2]\nmatrix J = rows((x, 1), (1, y))\nsingular J\n",
        "m.sym");
    REQUIRE(m.systems.size() == 1);
    const auto& s = m.systems[0];
    CHECK(s.name == "J");
    // J (x1, x2) = 0 and ||x|| = 1, over x, y, J.x1, J.x2.
    CHECK(s.equations.size() == 3);
    CHECK(s.variables[2].name == "J.x1");
    CHECK(s.variables[2].lo == -1.0);
    // The kernel vector's sign is fixed by J.x1 + J.x2 / 11 >= 0, which one of x and -x meets.
    REQUIRE(s.inequalities.size() == 1);
    const auto& sign = s.inequalities[0];
    CHECK(sign.origin == "the sign of x");
    REQUIRE(sign.terms.size() == 2);
    CHECK(s.variables[static_cast<std::size_t>(sign.terms[0].variable)].name == "J.x1");
    CHECK(sign.terms[0].coefficient == 1);
    CHECK(s.variables[static_cast<std::size_t>(sign.terms[1].variable)].name == "J.x2");
    CHECK(sign.terms[1].coefficient == GiNaC::numeric(1, 11));
    CHECK(sign.rhs == 0);
  }
  SECTION("with a velocity equation it joins the built-in sets, last") {
    const auto m = compile_mechanism(
        "mechanism m\ncoordinate x, y in [-2, 2]\nconstraint x^2 + y^2 = 1\n"
        "matrix J = rows((x, 1), (1, y))\nsingular J\ninput x\noutput y\n",
        "m.sym");
    REQUIRE(m.systems.size() == 10);
    CHECK(m.systems.back().name == "J");
  }
}

TEST_CASE("shapes and singular statements are checked where they are written",
          "[frontend][spatial]") {
  const std::string head = "mechanism m\ncoordinate x, y in [-2, 2]\n";
  CHECK(error_of(head + "constraint (x, y) = x\n") ==
        "3:12: a difference of a 2-vector and a number");
  CHECK(error_of(head + "constraint (x, y) * (x, y) = 1\n") ==
        "3:19: a product of two vectors: write dot(u, v) or cross(u, v)");
  CHECK(error_of(head + "constraint cross((x, y), (1, 2)) = (0, 0, 1)\n") ==
        "3:18: cross()'s first argument must be a 3-vector, not a 2-vector");
  CHECK(error_of(head + "vector v = x\n") == "3:12: 'v' is declared a vector but is a number");
  CHECK(error_of(head + "matrix J = rows((x, y, 1), (1, y, x))\nsingular J\n") ==
        "4:10: 'J' is a 2x3 matrix: with fewer rows than columns it is always rank deficient");
  CHECK(error_of(head + "vector v = (x, y)\nsingular v\n") == "4:10: 'v' is not a declared matrix");
  CHECK(error_of(head + "matrix RI = rows((x, 1), (1, y))\nsingular RI\n") ==
        "3:8: 'RI' is the name of a built-in set; give the matrix another name");
  CHECK(error_of(head + "vector p = (x, y)\nconstraint x = y\ninput x\noutput p\n") ==
        "6:8: 'p' is a vector or matrix; only coordinates and angles can be outputs");
  CHECK(error_of(head + "matrix J = rows((1, 0), (0, 1))\nsingular J\n") ==
        "4:10: 'J' involves no coordinate or angle: its rank is the same everywhere");
  CHECK(error_of(head + "matrix v = (x, y)\n") ==
        "3:12: 'v' is declared a matrix but is a 2-vector");
  CHECK(error_of(head + "constraint (x, 1) = (0, 0)\n") ==
        "3:12: entry 2 of the constraint involves no coordinate or angle and is not 0 = 0");
  CHECK(error_of("mechanism m\nmatrix J = rows((1, 0), (0, 1))\nsingular J\n") ==
        "3:10: 'J' involves no coordinate or angle: its rank is the same everywhere");
  CHECK(error_of(head + "constraint x^(1, 2) = 1\n") ==
        "3:14: an exponent must be a number, not a 2-vector");
}

TEST_CASE("a compile-time slice replaces the fixed quantities by parameters",
          "[frontend][spatial]") {
  const std::string text =
      "mechanism m\ncoordinate x, y in [-2, 2]\nangle t\n"
      "constraint x = cos(t)\nconstraint y = sin(t) + x\ninput t\noutput x\n";
  SECTION("the fixed angle's variables leave every system, its velocity column stays") {
    const auto m = compile_mechanism(text, "m.sym", {{"t", 0.5}});
    REQUIRE(m.quantities.size() == 2);
    CHECK(m.configuration.size() == 2);
    REQUIRE(m.parameters.size() == 1);
    CHECK(m.parameters[0].name == "t");
    CHECK(m.parameters[0].default_value == 0.5);
    CHECK(m.velocity.columns.size() == 3);  // x', t', y'
    CHECK(m.velocity.columns[1].quantity == -1);
    // L's t' column, -sin(t) dPhi/dcos + cos(t) dPhi/dsin, at t = 0.5.
    CHECK(value_of(m.velocity.entries(0, 1), at(m, {{"x", 0}, {"y", 0}})) == Approx(std::sin(0.5)));
    for (const auto& s : m.systems)
      for (const auto& v : s.variables)
        CHECK((v.kind != singc::VariableKind::cosine && v.kind != singc::VariableKind::sine));
  }
  SECTION("bad fixes are refused") {
    CHECK_THROWS_WITH(compile_mechanism(text, "m.sym", {{"q", 1}}),
                      Catch::Contains("no coordinate or angle 'q'"));
    CHECK_THROWS_WITH(compile_mechanism(text, "m.sym", {{"x", 3}}),
                      Catch::Contains("outside its range [-2, 2]"));
    CHECK_THROWS_WITH(compile_mechanism(text, "m.sym", {{"x", 1}, {"x", 1}}),
                      Catch::Contains("given twice"));
    CHECK_THROWS_WITH(compile_mechanism(text, "m.sym", {{"x", 1}, {"t", 0}}),
                      Catch::Contains("leaves no coordinate or angle"));
    CHECK_THROWS_WITH(compile_mechanism(text, "m.sym", {{"x", 0.01, true}}),
                      Catch::Contains("only angles take a deg suffix"));
    const std::string arc =
        "mechanism m\ncoordinate x, y in [-2, 2]\nangle t in [0, 1]\n"
        "constraint x = cos(t)\nconstraint y = sin(t) + x\ninput t\noutput x\n";
    CHECK_THROWS_WITH(compile_mechanism(arc, "m.sym", {{"t", 2}}),
                      Catch::Contains("outside its range [0, 1] (radians)"));
    CHECK_NOTHROW(compile_mechanism(arc, "m.sym", {{"t", 1 + 2 * M_PI}}));  // modulo 2 pi
    const std::string matrix_only =
        "mechanism m\ncoordinate x, y in [-2, 2]\nmatrix J = rows((x, 1), (1, y))\nsingular J\n";
    CHECK_THROWS_WITH(compile_mechanism(matrix_only, "m.sym", {{"x", 0}, {"y", 0.5}}),
                      Catch::Contains("fixes every coordinate and angle"));
  }
}
