// Certificates of solution boxes (certify): sound, so Newton's method inside a certified box,
// with the parameters anywhere in their sides, lands on a solution in the box; refused for a
// system whose solutions left the box; and given to the boxes of regular points.
#include "singular_models.hpp"
#include "test_models.hpp"

#include <singc/certify.hpp>
#include <singc/solver.hpp>

#include "certify/krawczyk.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using singc::Box;
using singc::QuadraticSystem;

namespace {

std::vector<Box> solution_boxes(const QuadraticSystem& system, double sigma) {
  singc::SolverOptions options;
  options.sigma = sigma;
  std::vector<Box> boxes;
  singc::solve(system, options, [&](const Box& box) { boxes.push_back(box); });
  return boxes;
}

/// Solves A x = b (A square, row-major) by Gaussian elimination with partial pivoting.
std::vector<double> solve_dense(std::vector<double> A, std::vector<double> b) {
  const std::size_t m = b.size();
  for (std::size_t k = 0; k < m; ++k) {
    std::size_t row = k;
    for (std::size_t i = k + 1; i < m; ++i)
      if (std::abs(A[i * m + k]) > std::abs(A[row * m + k])) row = i;
    for (std::size_t j = 0; j < m; ++j) std::swap(A[k * m + j], A[row * m + j]);
    std::swap(b[k], b[row]);
    for (std::size_t i = k + 1; i < m; ++i) {
      const double f = A[i * m + k] / A[k * m + k];
      for (std::size_t j = k; j < m; ++j) A[i * m + j] -= f * A[k * m + j];
      b[i] -= f * b[k];
    }
  }
  std::vector<double> x(m);
  for (std::size_t k = m; k-- > 0;) {
    double sum = b[k];
    for (std::size_t j = k + 1; j < m; ++j) sum -= A[k * m + j] * x[j];
    x[k] = sum / A[k * m + k];
  }
  return x;
}

/// Newton's method on the unknowns (every variable but the parameters, which keep the values
/// of x) from x; returns the point it ends at.
std::vector<double> newton(const QuadraticSystem& s, std::vector<double> x,
                           const std::vector<int>& parameters) {
  const std::size_t n = x.size(), m = std::size_t(s.residual_count());
  std::vector<int> unknowns;
  for (int v = 0; v < int(n); ++v)
    if (!std::binary_search(parameters.begin(), parameters.end(), v)) unknowns.push_back(v);
  for (int iteration = 0; iteration < 30; ++iteration) {
    const std::vector<double> f = s.residuals(x), j = singc::jacobian_at(s, x);
    std::vector<double> Ju(m * m);
    for (std::size_t r = 0; r < m; ++r)
      for (std::size_t k = 0; k < m; ++k) Ju[r * m + k] = j[r * n + std::size_t(unknowns[k])];
    const std::vector<double> step = solve_dense(Ju, f);
    for (std::size_t k = 0; k < m; ++k) x[std::size_t(unknowns[k])] -= step[k];
  }
  return x;
}

double largest(const std::vector<double>& v) {
  double out = 0;
  for (const double e : v) out = std::max(out, std::abs(e));
  return out;
}

bool inside(const Box& box, const std::vector<double>& x) {
  for (std::size_t i = 0; i < box.size(); ++i)
    if (!(box[i].lo <= x[i] && x[i] <= box[i].hi)) return false;
  return true;
}

using Certifier = singc::Certificate (*)(const QuadraticSystem&, const Box&);

/// The certificate the search's refinement takes: its image by slopes, which proves a solution
/// for every parameter value but not that it is the only one.
singc::Certificate certify_by_slopes(const QuadraticSystem& s, const Box& box) {
  std::optional<singc::detail::Linearisation> lin;
  return singc::detail::certify_with(s, box, lin, true);
}

/// For `draws` random parameter values in each certified box, Newton from the centre lands on
/// a solution inside the certificate's region (in the box itself when the sheet crosses it
/// there); returns the number of certified boxes.
int check_certified(const QuadraticSystem& s, const std::vector<Box>& boxes, int draws,
                    Certifier certify = singc::certify) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  int certified = 0, in_box = 0, tried = 0;
  for (const Box& box : boxes) {
    const singc::Certificate c = certify(s, box);
    if (!c.certified) continue;
    ++certified;
    CHECK(c.parameters.size() == s.variables.size() - std::size_t(s.residual_count()));
    for (int draw = 0; draw < draws; ++draw, ++tried) {
      std::vector<double> x;
      for (const auto& side : box) x.push_back(side.mid());
      for (const int p : c.parameters)
        x[std::size_t(p)] = box[std::size_t(p)].lo + box[std::size_t(p)].width() * unit(random);
      const std::vector<double> solution = newton(s, x, c.parameters);
      CHECK(largest(s.residuals(solution)) < 1e-12);
      CHECK(inside(c.region, solution));
      if (inside(box, solution)) ++in_box;
    }
  }
  // Most parameter values of a box are where its piece of the set is.
  CHECK(in_box >= tried / 2);
  return certified;
}

}  // namespace

TEST_CASE("jacobian_at is the residuals' derivative", "[certify]") {
  const QuadraticSystem s = singc::test::three_slider_cspace(1.0, 1.0);
  const std::vector<double> x = {0.3, -0.5, 0.7, 0.2, 0.1, 0.4};
  const std::vector<double> j = singc::jacobian_at(s, x);
  const std::size_t n = x.size();
  for (std::size_t v = 0; v < n; ++v) {
    std::vector<double> up = x, down = x;
    up[v] += 1e-6;
    down[v] -= 1e-6;
    const std::vector<double> fu = s.residuals(up), fd = s.residuals(down);
    for (std::size_t r = 0; r < fu.size(); ++r)
      CHECK(j[r * n + v] == Approx((fu[r] - fd[r]) / 2e-6).margin(1e-6));
  }
}

TEST_CASE("a certified box holds one solution for every value of its parameters", "[certify]") {
  SECTION("the 3-slider's C-space, a curve: one parameter") {
    const QuadraticSystem s = singc::test::three_slider_cspace(1.0, 1.0);
    const std::vector<Box> boxes = solution_boxes(s, 0.05);
    const int certified = check_certified(s, boxes, 5);
    INFO(certified << " of " << boxes.size() << " boxes certified");
    // Where the curves are regular, almost every box; not where they cross or turn in a box.
    CHECK(certified >= int(0.8 * double(boxes.size())));
  }
  SECTION("a sphere, a surface: two parameters") {
    // x^2 + y^2 + z^2 = 1: for every value of two of the coordinates in a box, Newton on the
    // third lands inside its region.
    singc::test::SystemBuilder b("sphere", {{"x", singc::QuantityKind::coordinate},
                                            {"y", singc::QuantityKind::coordinate},
                                            {"z", singc::QuantityKind::coordinate}});
    const int x = b.coordinate(0, {-1.5, 1.5}), y = b.coordinate(1, {-1.5, 1.5}),
              z = b.coordinate(2, {-1.5, 1.5});
    b.equation({{b.square(x), 1.0}, {b.square(y), 1.0}, {b.square(z), 1.0}}, 1.0);
    const QuadraticSystem s = b.build();
    const std::vector<Box> boxes = solution_boxes(s, 0.1);
    const int certified = check_certified(s, boxes, 3);
    INFO(certified << " of " << boxes.size() << " boxes certified");
    CHECK(certified >= int(0.8 * double(boxes.size())));
  }
  SECTION("isolated points: no parameters") {
    const QuadraticSystem s = singc::test::circle_line(0.0);
    const std::vector<Box> boxes = solution_boxes(s, 1e-3);
    REQUIRE(boxes.size() >= 2);
    CHECK(check_certified(s, boxes, 1) >= 2);
  }
}

TEST_CASE("a certificate by slopes holds a solution for every value of its parameters",
          "[certify]") {
  // Boxes of 16 sigma or more, where the search's refinement starts: the Jacobian's interval
  // width spills the image of many of them, the slopes' (half as wide) fewer.
  const auto count = [](const QuadraticSystem& s, const std::vector<Box>& boxes, Certifier c) {
    return std::count_if(boxes.begin(), boxes.end(),
                         [&](const Box& box) { return c(s, box).certified; });
  };
  SECTION("the 3-slider's C-space, a curve of squares") {
    const QuadraticSystem s = singc::test::three_slider_cspace(1.0, 0.8);
    const std::vector<Box> boxes = solution_boxes(s, 0.2);
    const int certified = check_certified(s, boxes, 5, certify_by_slopes);
    INFO(certified << " of " << boxes.size() << " boxes certified");
    CHECK(certified >= int(0.8 * double(boxes.size())));
    CHECK(certified >= count(s, boxes, singc::certify));
  }
  SECTION("the 3-slider's singularity sets, products of kernel vectors with the configuration") {
    const std::vector<QuadraticSystem> systems =
        singc::test::slider_singularity_systems(1.0, 0.8, 1e-4);
    for (const QuadraticSystem& s : systems) {
      INFO("system " << s.set);
      const std::vector<Box> boxes = solution_boxes(s, 0.1);
      const int certified = check_certified(s, boxes, 3, certify_by_slopes);
      INFO(certified << " of " << boxes.size() << " boxes certified");
      CHECK(certified >= count(s, boxes, singc::certify));
    }
  }
}

TEST_CASE("a box that holds two solutions is not certified", "[certify]") {
  // The 3-slider's IO points have the kernel vector u = (0, +-1): its first component, whose
  // [0, 1] bound fixes the sign elsewhere, is 0, so each box holds both signs of u2 (sigma
  // measures the configuration only). Two solutions in a box: no certificate.
  const std::vector<QuadraticSystem> systems =
      singc::test::slider_singularity_systems(1.0, 0.8, 1e-4);
  const QuadraticSystem& io = systems[5];
  REQUIRE(io.set == "IO");
  const std::vector<Box> boxes = solution_boxes(io, 0.01);
  REQUIRE(!boxes.empty());
  const int u2 = 7;
  REQUIRE(io.variables[u2].name == "u2");
  for (const Box& box : boxes) {
    CHECK(box[u2].lo < -0.9);
    CHECK(box[u2].hi > 0.9);
    CHECK_FALSE(singc::certify(io, box).certified);
  }
}

TEST_CASE("a box whose solutions left it is refused", "[certify]") {
  QuadraticSystem s = singc::test::three_slider_cspace(1.0, 1.0);
  const std::vector<Box> boxes = solution_boxes(s, 0.05);
  std::vector<Box> certified;
  for (const Box& box : boxes)
    if (singc::certify(s, box).certified) certified.push_back(box);
  REQUIRE(certified.size() > 10);
  // yA^2 + xC^2 = L1^2 with L1^2 moved from 1 to 1.3: the curve moves by more than a box.
  s.equations[0].rhs += 0.3;
  for (const Box& box : certified) {
    const singc::Certificate c = singc::certify(s, box);
    CHECK_FALSE(c.certified);
    CHECK(c.reason == "the Krawczyk image is not inside the box");
  }
}

TEST_CASE("a box around a crossing is not certified", "[certify]") {
  // x^2 - y^2 = 0 is two lines crossing at the origin: not a manifold there.
  singc::test::SystemBuilder b(
      "cross", {{"x", singc::QuantityKind::coordinate}, {"y", singc::QuantityKind::coordinate}});
  const int x = b.coordinate(0, {-1, 1}), y = b.coordinate(1, {-1, 1});
  b.equation({{b.square(x), 1.0}, {b.square(y), -1.0}}, 0.0);
  const QuadraticSystem s = b.build();
  const Box around{{-0.01, 0.012}, {-0.011, 0.01}, {0, 1.5e-4}, {0, 1.3e-4}};
  CHECK_FALSE(singc::certify(s, around).certified);
}
