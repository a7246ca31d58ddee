// Randomised checks of every set's system against the solver: points of each set, found by
// Newton's method on its generated kernels, make the IR's own equations vanish (an independent
// evaluation) and lie in a box of a coarse run of the solver on that system.
#include <catch2/catch.hpp>

#include <random>

#include <singc/frontend.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include "arm3R_model.hpp"
#include "four_bar_equations_model.hpp"
#include "four_bar_kite_model.hpp"
#include "four_bar_model.hpp"
#include "newton.hpp"
#include "slider_crank_model.hpp"
#include "three_slider_model.hpp"

namespace {

double ir_residual(const singc::ir::Mechanism& m, const singc::ir::LinearRow& row,
                   const std::vector<double>& x, const std::vector<double>& p) {
  GiNaC::exmap at;
  for (std::size_t i = 0; i < m.parameters.size(); ++i) at[m.parameters[i].symbol] = p[i];
  auto value = [&](const GiNaC::ex& e) {
    return GiNaC::ex_to<GiNaC::numeric>(e.subs(at).evalf()).to_double();
  };
  double sum = -value(row.rhs);
  for (const auto& t : row.terms) sum += value(t.coefficient) * x[t.variable];
  return sum;
}

/// Whether x lies in the box up to 1e-7 per side, far below sigma: Newton's points are only
/// as exact as their residuals, and at bifurcations (the 3-slider's (0, 0, +-1)) its linear
/// convergence leaves errors near 1e-8 while the boxes there shrink to about 1e-9.
bool near(const singc::Box& box, const std::vector<double>& x) {
  for (std::size_t j = 0; j < x.size(); ++j)
    if (x[j] < box[j].lo - 1e-7 || x[j] > box[j].hi + 1e-7) return false;
  return true;
}

/// Samples points of every set of the model and checks them against the IR and a coarse run.
void check_sampled_points(const std::string& example, const singc::Model& model,
                          const std::vector<double>& parameters, double sigma = 0.05) {
  const auto m = singc::compile_file(std::string(SINGC_EXAMPLES_DIR) + "/" + example + ".sym");
  std::mt19937 rng(17);
  for (int k = 1; k < model.system_count; ++k) {  // every set but cspace
    const singc::SystemModel& kernels = model.systems[k];
    INFO(example << " " << kernels.name);
    singc::Binding binding;
    binding.parameters = parameters;
    const singc::QuadraticSystem system = singc::bind(model, kernels, binding);

    std::vector<std::vector<double>> points;
    for (int trial = 0; trial < 400 && points.size() < 20; ++trial) {
      std::vector<double> start;
      for (const auto& side : system.initial_box)
        start.push_back(std::uniform_real_distribution<double>(side.lo, side.hi)(rng));
      if (const auto x = singc::testing::newton(system, start);
          x && singc::testing::admissible(system, *x))
        points.push_back(*x);
    }
    // Every set of these examples is non-empty except where the method says so.
    const std::string set = kernels.name;
    const bool crank_rocker = example == "four_bar_equations" || example == "four_bar";
    const bool empty_by_hand =
        ((crank_rocker || example == "slider_crank") &&
         (set == "forward" || set == "RO" || set == "II" || set == "RPM" || set == "IIM")) ||
        (example == "three_slider" && parameters[1] != 1.0 && (set == "RI" || set == "IIM")) ||
        // The kite with rate(JC) locked is a triangle A, B, D with |BD| fixed, rigid unless B
        // is on D, and there the crank cannot move B off D: no redundant input.
        (example == "four_bar_kite" && set == "RI");
    if (empty_by_hand) {
      CHECK(points.empty());
      continue;
    }
    REQUIRE(!points.empty());

    const auto& ir_system = m.systems[k];
    for (const auto& x : points)
      for (const auto& row : ir_system.equations)
        CHECK(std::abs(ir_residual(m, row, x, parameters)) < 1e-9);

    singc::SolverOptions options;
    options.sigma = sigma;
    std::vector<singc::Box> boxes;
    singc::solve(system, options, [&](const singc::Box& b) { boxes.push_back(b); });
    for (const auto& x : points) {
      bool covered = false;
      for (const auto& b : boxes) covered = covered || near(b, x);
      CHECK(covered);
    }
  }
}

}  // namespace

TEST_CASE("sampled points of every set lie in the solver's boxes", "[codegen][sets]") {
  SECTION("the 3-slider, L1 = L2 = 1") {
    check_sampled_points("three_slider", three_slider_mechanism::model(), {1.0, 1.0});
  }
  SECTION("the 3-slider, L2 = 0.8") {
    check_sampled_points("three_slider", three_slider_mechanism::model(), {1.0, 0.8});
  }
  SECTION("the crank-rocker") {
    check_sampled_points("four_bar_equations", four_bar_equations_mechanism::model(),
                         {1.0, 3.0, 2.0, 3.0});
  }
  SECTION("the crank-rocker written as links and joints") {
    check_sampled_points("four_bar", four_bar_mechanism::model(), {1.0, 3.0, 2.0, 3.0});
  }
  SECTION("the kite, folding") {
    check_sampled_points("four_bar_kite", four_bar_kite_mechanism::model(), {2.0, 1.0});
  }
  SECTION("the slider-crank") {
    check_sampled_points("slider_crank", slider_crank_mechanism::model(), {1.0, 2.0});
  }
  SECTION("the limited 3R arm: its workspace boundary") {
    check_sampled_points("arm3R", arm3R_mechanism::model(), {}, 0.2);
  }
}
