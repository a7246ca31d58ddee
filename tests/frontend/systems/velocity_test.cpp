// The velocity matrix L = dPhi/dq: exact for the 3-slider (method.md section 5), and checked
// against finite differences of the constraints for the 2-DOF manipulator.
#include <catch2/catch.hpp>

#include "ir_helpers.hpp"

using singc::testing::value;

TEST_CASE("the velocity matrix", "[frontend][velocity]") {
  SECTION("the 3-slider's L, columns output yB | input yA | passive xC") {
    const auto m = singc::compile_file(singc::testing::example("three_slider"));
    const auto& L = m.velocity;
    CHECK(L.output_count == 1);
    CHECK(L.input_count == 1);
    REQUIRE(L.columns.size() == 3);
    const std::pair<std::string, int> columns[] = {{"yB'", 1}, {"yA'", 0}, {"xC'", 2}};
    for (int j = 0; j < 3; ++j) {
      CHECK(L.columns[j].name == columns[j].first);
      CHECK(L.columns[j].quantity == columns[j].second);
    }
    const GiNaC::ex yA = m.configuration[0].symbol, yB = m.configuration[1].symbol,
                    xC = m.configuration[2].symbol;
    const GiNaC::ex expected[2][3] = {{0, 2 * yA, 2 * xC}, {2 * yB, 0, 2 * xC}};
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j) CHECK((L.entries(i, j) - expected[i][j]).expand().is_zero());
  }

  SECTION("each column of the 2-DOF manipulator's L is the rate of change of Phi") {
    const auto m = singc::compile_file(singc::testing::example("planar_2dof"));
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
      std::map<int, double> angles;
      GiNaC::exmap at = singc::testing::random_configuration(m, rng, &angles);
      for (std::size_t j = 0; j < m.velocity.columns.size(); ++j) {
        const int q = m.velocity.columns[j].quantity;
        // Move quantity q by +-h (an angle along its circle) and difference Phi.
        const double h = 1e-6;
        auto moved = [&](double delta) {
          GiNaC::exmap p = at;
          for (const auto& v : m.configuration) {
            if (v.quantity != q) continue;
            if (v.kind == singc::VariableKind::cosine) p[v.symbol] = std::cos(angles[q] + delta);
            if (v.kind == singc::VariableKind::sine) p[v.symbol] = std::sin(angles[q] + delta);
            if (v.kind == singc::VariableKind::coordinate)
              p[v.symbol] = value(v.symbol, at) + delta;
          }
          return p;
        };
        const GiNaC::exmap plus = moved(h), minus = moved(-h);
        for (std::size_t i = 0; i < m.constraints.size(); ++i) {
          const auto& phi = m.constraints[i].polynomial;
          const double numeric = (value(phi, plus) - value(phi, minus)) / (2 * h);
          CHECK(value(m.velocity.entries(i, j), at) == Approx(numeric).margin(1e-6));
        }
      }
    }
  }
}

TEST_CASE("each kernel vector's sign is fixed by one row", "[frontend][velocity]") {
  const auto m = singc::compile_mechanism(
      "mechanism np\ncoordinate x in [-2, 2]\ncoordinate y in [-2, 2]\n"
      "constraint x^2 + y^2 = 1\ninput x\noutput y\n",
      "np.sym");
  const auto sign_rows = [](const singc::ir::QuadraticSystem& s) {
    int count = 0;
    for (const auto& row : s.inequalities) count += row.origin.rfind("the sign of", 0) == 0;
    return count;
  };
  for (const auto& s : m.systems) {
    INFO(s.name);
    if (s.name == "cspace") {
      CHECK(sign_rows(s) == 0);
    } else if (s.name == "RPM") {
      // No passive joint: RPM's vector has no component, and no sign to fix.
      CHECK(sign_rows(s) == 0);
    } else {
      CHECK(sign_rows(s) == 1);
    }
  }
}

namespace {

/// The names of a system's variables of one kind, in order.
std::vector<std::string> names_of(const singc::ir::QuadraticSystem& s, singc::VariableKind kind) {
  std::vector<std::string> names;
  for (const auto& v : s.variables)
    if (v.kind == kind) names.push_back(v.name);
  return names;
}

const singc::ir::QuadraticSystem& system_named(const singc::ir::Mechanism& m,
                                               const std::string& name) {
  for (const auto& s : m.systems)
    if (s.name == name) return s;
  throw std::runtime_error("no system " + name);
}

}  // namespace

TEST_CASE("the left-kernel sets leave out what a constant column entry decides",
          "[frontend][velocity]") {
  using singc::VariableKind;
  const std::vector<std::string> four{"u1", "u2", "u3", "u4"};
  const std::vector<std::string> six{"u1", "u2", "u3", "u4", "u5", "u6"};

  SECTION("the 2-DOF arm's columns x' and y' (one entry, 1) make u5 = u6 = 0 in II and IIM") {
    const auto m = singc::compile_file(singc::testing::example("planar_2dof"));
    CHECK(names_of(system_named(m, "II"), VariableKind::unit) == four);
    CHECK(names_of(system_named(m, "IIM"), VariableKind::unit) == four);
    // In IO those columns define w_o: w(x) = u5 and w(y) = u6 are no variables of their own.
    CHECK(names_of(system_named(m, "IO"), VariableKind::unit) == six);
    CHECK(names_of(system_named(m, "IO"), VariableKind::defined).empty());
    CHECK(names_of(system_named(m, "II"), VariableKind::defined) ==
          std::vector<std::string>{"w(tA)", "w(tE)"});
  }

  SECTION("an entry that a parameter may make 0 decides nothing") {
    // Column z' of L is (0, c): c u2 = 0 forces u2 = 0 when c is 2, not when it is k.
    const auto source = [](const std::string& c) {
      return "mechanism p\nparameter k = 2\ncoordinate x in [-2, 2]\ncoordinate y in [-2, 2]\n"
             "coordinate z in [-4, 4]\nconstraint x^2 + y^2 = 1\nconstraint " +
             c + "*z - y = 0\ninput x\noutput z\n";
    };
    const auto constant = singc::compile_mechanism(source("2"), "p.sym");
    const auto parameter = singc::compile_mechanism(source("k"), "p.sym");
    CHECK(names_of(system_named(constant, "II"), VariableKind::unit) ==
          std::vector<std::string>{"u1"});
    CHECK(names_of(system_named(parameter, "II"), VariableKind::unit) ==
          std::vector<std::string>{"u1", "u2"});
  }
}
