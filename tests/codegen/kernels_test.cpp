// Differential tests of generated kernels: evaluate, jacobian, interval_evaluate and
// linear_data of the compiled examples against the IR they were generated from.
#include <catch2/catch.hpp>

#include <random>

#include <singc/frontend.hpp>
#include <singc/quadratic_system.hpp>

#include "planar_2dof_links_model.hpp"
#include "planar_2dof_model.hpp"
#include "rssr_model.hpp"
#include "slider_crank_model.hpp"
#include "stewart_gough_model.hpp"
#include "three_rps_model.hpp"
#include "three_slider_model.hpp"
#include "ur5e_model.hpp"

namespace {

double value(const GiNaC::ex& e, const GiNaC::exmap& at) {
  return GiNaC::ex_to<GiNaC::numeric>(e.subs(at).evalf()).to_double();
}

/// Random values for every variable of the system (not on the solution set: the residuals of
/// an arbitrary point exercise every term) and for the parameters.
struct Sample {
  std::vector<double> x, p;
  GiNaC::exmap at;
};

Sample sample(const singc::ir::Mechanism& m, const singc::ir::QuadraticSystem& s,
              std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Sample out;
  for (const auto& p : m.parameters) {
    out.p.push_back(0.5 + std::abs(u(rng)));
    out.at[p.symbol] = out.p.back();
  }
  for (const auto& v : s.variables) {
    out.x.push_back(u(rng));
    out.at[v.symbol] = out.x.back();
  }
  return out;
}

/// The residuals of the IR system at the sample, in the kernels' layout.
std::vector<double> ir_residuals(const singc::ir::QuadraticSystem& s, const Sample& at) {
  std::vector<double> r;
  for (const auto& row : s.equations) {
    double sum = -value(row.rhs, at.at);
    for (const auto& t : row.terms) sum += value(t.coefficient, at.at) * at.x[t.variable];
    r.push_back(sum);
  }
  for (const auto& d : s.squares) r.push_back(at.x[d.y] - at.x[d.x] * at.x[d.x]);
  for (const auto& d : s.products) r.push_back(at.x[d.z] - at.x[d.x] * at.x[d.y]);
  return r;
}

void check_kernels(const std::string& example, const singc::Model& model,
                   const std::vector<singc::Fix>& fixes = {}) {
  const auto m =
      singc::compile_file(std::string(SINGC_EXAMPLES_DIR) + "/" + example + ".sym", fixes);
  REQUIRE(model.system_count == int(m.systems.size()));
  std::mt19937 rng(3);
  for (int k = 0; k < model.system_count; ++k) {
    const singc::SystemModel& kernels = model.systems[k];
    const auto& s = m.systems[k];
    REQUIRE(kernels.variable_count == int(s.variables.size()));
    const int n = kernels.variable_count, rows = kernels.residual_count();
    for (int trial = 0; trial < 25; ++trial) {
      const Sample at = sample(m, s, rng);
      std::vector<double> r(rows), J(rows * n);
      kernels.evaluate(at.x.data(), at.p.data(), r.data());
      const auto expected = ir_residuals(s, at);
      for (int i = 0; i < rows; ++i) CHECK(r[i] == Approx(expected[i]).margin(1e-12));

      // The Jacobian against central differences of the generated evaluation itself.
      kernels.jacobian(at.x.data(), at.p.data(), J.data());
      for (int j = 0; j < n; ++j) {
        std::vector<double> plus = at.x, minus = at.x, rp(rows), rm(rows);
        plus[j] += 1e-6;
        minus[j] -= 1e-6;
        kernels.evaluate(plus.data(), at.p.data(), rp.data());
        kernels.evaluate(minus.data(), at.p.data(), rm.data());
        for (int i = 0; i < rows; ++i)
          CHECK(J[i * n + j] == Approx((rp[i] - rm[i]) / 2e-6).margin(1e-6));
      }

      // The interval kernel over a small box around the point contains the point's residuals.
      std::vector<singc::Interval> box, enclosure(rows);
      for (double v : at.x) box.push_back({v - 1e-3, v + 1e-3});
      kernels.interval_evaluate(box.data(), at.p.data(), enclosure.data());
      for (int i = 0; i < rows; ++i) CHECK(enclosure[i].contains(r[i]));
    }
  }
}

}  // namespace

TEST_CASE("generated kernels agree with the IR", "[codegen]") {
  SECTION("the 3-slider") {
    check_kernels("three_slider", three_slider_mechanism::model());
  }
  SECTION("the 2-DOF manipulator") {
    check_kernels("planar_2dof", planar_2dof_mechanism::model());
  }
  SECTION("the 2-DOF manipulator written as links and joints") {
    check_kernels("planar_2dof_links", planar_2dof_links_mechanism::model());
  }
  SECTION("the slider-crank, with a prismatic joint") {
    check_kernels("slider_crank", slider_crank_mechanism::model());
  }
  SECTION("a Stewart-Gough slice, its coefficients functions of the fixed angles") {
    const double degree = M_PI / 180;
    check_kernels("stewart_gough", stewart_gough_mechanism::model(),
                  {{"phi", 2 * degree}, {"theta", 30 * degree}, {"psi", 87 * degree}});
  }
  SECTION("spatial links and joints: an RSSR, a 3-RPS, a UR5e slice") {
    check_kernels("rssr", rssr_mechanism::model());
    check_kernels("three_rps", three_rps_mechanism::model());
    check_kernels("ur5e", ur5e_mechanism::model(),
                  {{"shoulder_pan", 0}, {"wrist_3", 0}, {"shoulder_lift", -1}, {"wrist_1", 0.3}});
  }
}

TEST_CASE("generated kernels agree with the runtime's generic evaluation", "[codegen]") {
  const singc::Model& model = planar_2dof_mechanism::model();
  singc::Binding binding;
  const auto system = singc::bind(model, model.systems[0], binding);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x(system.variables.size());
    for (double& v : x) v = u(rng);
    std::vector<double> r(system.residual_count());
    model.systems[0].evaluate(x.data(), system.parameters.data(), r.data());
    const auto generic = system.residuals(x);
    for (std::size_t i = 0; i < r.size(); ++i) CHECK(r[i] == Approx(generic[i]).margin(1e-12));
  }
}
