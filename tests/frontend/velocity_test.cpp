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
