// Generated-style kernels against the generic, table-driven residuals of the same system: the
// differential test that generated code must pass (here the kernels are hand-written).
#include "test_models.hpp"

#include <singc/quadratic_system.hpp>

#include <catch2/catch.hpp>

#include <random>

using singc::Interval;

namespace {

void check_kernels_agree(const singc::Model& model, const std::vector<double>& parameters,
                         int system_index = 0) {
  const singc::SystemModel& kernels = model.systems[system_index];
  const singc::QuadraticSystem system =
      singc::bind(model, kernels, singc::Binding{parameters, 1e-4, {}});
  const int n = kernels.variable_count, m = kernels.residual_count();
  REQUIRE(system.residual_count() == m);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> value(-2.0, 2.0), width(0.0, 0.5);
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<double> x(static_cast<std::size_t>(n));
    for (double& v : x) v = value(rng);

    std::vector<double> r(static_cast<std::size_t>(m));
    kernels.evaluate(x.data(), parameters.data(), r.data());
    const std::vector<double> expected = system.residuals(x);
    for (int i = 0; i < m; ++i) CHECK(r[i] == Approx(expected[i]).margin(1e-12));

    // Jacobian against central differences (exact for these quadratics, up to rounding).
    std::vector<double> jacobian(static_cast<std::size_t>(m * n));
    kernels.jacobian(x.data(), parameters.data(), jacobian.data());
    for (int j = 0; j < n; ++j) {
      std::vector<double> up = x, down = x;
      up[j] += 1e-6, down[j] -= 1e-6;
      const std::vector<double> ru = system.residuals(up), rd = system.residuals(down);
      for (int i = 0; i < m; ++i) {
        CHECK(jacobian[i * n + j] == Approx((ru[i] - rd[i]) / 2e-6).margin(1e-6));
      }
    }

    // Interval kernels enclose the point residuals and match the generic enclosure.
    singc::Box box;
    for (double v : x) box.push_back({v - width(rng), v + width(rng)});
    std::vector<Interval> enclosure(static_cast<std::size_t>(m));
    kernels.interval_evaluate(box.data(), parameters.data(), enclosure.data());
    const std::vector<Interval> generic = system.interval_residuals(box);
    for (int i = 0; i < m; ++i) {
      CHECK(enclosure[i].contains(r[i]));
      CHECK(enclosure[i].lo == Approx(generic[i].lo).margin(1e-12));
      CHECK(enclosure[i].hi == Approx(generic[i].hi).margin(1e-12));
    }
  }
}

}  // namespace

TEST_CASE("3-slider kernels agree with the generic residuals", "[kernels]") {
  check_kernels_agree(singc::test::three_slider(), {1.0, 0.8});
}

TEST_CASE("3-slider IO kernels agree with the generic residuals", "[kernels]") {
  check_kernels_agree(singc::test::three_slider(), {1.0, 0.8}, 1);
}

TEST_CASE("angle arm kernels agree with the generic residuals", "[kernels]") {
  check_kernels_agree(singc::test::angle_arm(), {-1.0, 2.0});
}
