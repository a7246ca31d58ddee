// The system with its squares substituted, which certificates work on: at a point it is the
// quadratic system with each square at its value, its Jacobian is the derivative of those
// residuals, and over a box its enclosures hold every point's.
#include "certify/substituted_system.hpp"
#include "singular_models.hpp"
#include "test_models.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using singc::Box;
using singc::Interval;
using singc::QuadraticSystem;
using singc::detail::SubstitutedSystem;

namespace {

/// A random point of `within` over the kept variables, its squares from values().
Box random_point(const SubstitutedSystem& form, Box within, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  for (const int v : form.kept()) {
    Interval& side = within[std::size_t(v)];
    const double x = side.lo + side.width() * unit(random);
    side = {x, x};
  }
  return form.values(std::move(within));
}

std::vector<double> mids(const Box& box) {
  std::vector<double> out;
  for (const Interval& side : box) out.push_back(side.mid());
  return out;
}

/// The systems to check: the 3-slider's C-space (squares) and its singularity systems (squares
/// of kernel components, products of them with the configuration).
std::vector<QuadraticSystem> systems() {
  std::vector<QuadraticSystem> out = singc::test::slider_singularity_systems(1.0, 0.8, 1e-4);
  out.push_back(singc::test::three_slider_cspace(1.0, 0.8));
  return out;
}

}  // namespace

TEST_CASE("the substituted system is the quadratic system with its squares at their values",
          "[certify]") {
  std::mt19937 random(5);
  for (const QuadraticSystem& s : systems()) {
    INFO("system " << s.set);
    const SubstitutedSystem form(s);
    REQUIRE(form.kept().size() == s.variables.size() - s.squares.size());
    REQUIRE(form.rows() == s.equations.size() + s.products.size());
    for (int draw = 0; draw < 20; ++draw) {
      const Box point = random_point(form, s.initial_box, random);
      const std::vector<double> x = mids(point);
      for (const singc::Square& q : s.squares)
        CHECK(x[std::size_t(q.y)] == Approx(x[std::size_t(q.x)] * x[std::size_t(q.x)]));
      // The full residuals at that point: the squares' rows vanish, the others are the form's.
      const std::vector<double> full = s.residuals(x);
      const std::vector<Interval> r = form.residuals(point);
      for (std::size_t i = 0; i < s.equations.size(); ++i)
        CHECK(r[i].mid() == Approx(full[i]).margin(1e-12));
      for (std::size_t k = 0; k < s.products.size(); ++k) {
        const std::size_t row = s.equations.size() + s.squares.size() + k;
        CHECK(r[s.equations.size() + k].mid() == Approx(full[row]).margin(1e-12));
      }
    }
  }
}

TEST_CASE("the substituted system's Jacobian is the derivative of its residuals", "[certify]") {
  std::mt19937 random(6);
  for (const QuadraticSystem& s : systems()) {
    INFO("system " << s.set);
    const SubstitutedSystem form(s);
    const std::size_t n = form.kept().size();
    for (int draw = 0; draw < 10; ++draw) {
      const Box point = random_point(form, s.initial_box, random);
      const std::vector<Interval> J = form.jacobian(point);
      for (std::size_t j = 0; j < n; ++j) {
        // Central differences: the residuals are quadratic in each variable, so exact but for
        // rounding.
        const double h = 1e-6;
        Box up = point, down = point;
        const std::size_t v = std::size_t(form.kept()[j]);
        up[v] = {point[v].lo + h, point[v].lo + h};
        down[v] = {point[v].lo - h, point[v].lo - h};
        const std::vector<Interval> fu = form.residuals(form.values(up));
        const std::vector<Interval> fd = form.residuals(form.values(down));
        for (std::size_t r = 0; r < form.rows(); ++r) {
          const double derivative = (fu[r].mid() - fd[r].mid()) / (2 * h);
          CHECK(J[r * n + j].mid() == Approx(derivative).margin(1e-6));
        }
      }
    }
  }
}

TEST_CASE("over a box, the substituted system's enclosures hold every point's", "[certify]") {
  std::mt19937 random(7);
  for (const QuadraticSystem& s : systems()) {
    INFO("system " << s.set);
    const SubstitutedSystem form(s);
    const std::size_t n = form.kept().size();
    for (int draw = 0; draw < 10; ++draw) {
      // A box of side 0.1 around a random point, and points inside it.
      const Box centre = random_point(form, s.initial_box, random);
      Box box = centre;
      for (const int v : form.kept()) {
        const Interval c = centre[std::size_t(v)];
        box[std::size_t(v)] = {c.lo - 0.05, c.lo + 0.05};
      }
      box = form.values(box);
      const std::vector<Interval> R = form.residuals(box), J = form.jacobian(box);
      for (int inner = 0; inner < 20; ++inner) {
        const Box point = random_point(form, box, random);
        for (const singc::Square& q : s.squares)
          CHECK(box[std::size_t(q.y)].contains(point[std::size_t(q.y)].mid()));
        const std::vector<Interval> r = form.residuals(point), j = form.jacobian(point);
        for (std::size_t i = 0; i < form.rows(); ++i) {
          CHECK(R[i].contains(r[i].mid()));
          for (std::size_t k = 0; k < n; ++k) CHECK(J[i * n + k].contains(j[i * n + k].mid()));
        }
      }
    }
  }
}

TEST_CASE("the substituted system's slopes at a centre carry every point's change of residuals",
          "[certify]") {
  // F(x, p) - F(c, p) lies in S (x - c) for x in the box, c its centre over the unknowns, and
  // the parameters p anywhere in their sides but the same on both sides.
  std::mt19937 random(8);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const QuadraticSystem& s : systems()) {
    INFO("system " << s.set);
    const SubstitutedSystem form(s);
    const std::size_t n = form.kept().size();
    for (int draw = 0; draw < 10; ++draw) {
      const Box middle = random_point(form, s.initial_box, random);
      Box box = middle, at_centre = middle;
      // The first kept variable is a parameter: its side stays whole at the centre.
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t v = std::size_t(form.kept()[k]);
        box[v] = {middle[v].lo - 0.05, middle[v].lo + 0.05};
        if (k == 0) at_centre[v] = box[v];
      }
      box = form.values(box);
      at_centre = form.values(at_centre);
      const std::vector<Interval> S = form.slopes(box, at_centre);
      for (int inner = 0; inner < 20; ++inner) {
        const Box x = random_point(form, box, random);
        Box c = middle;  // the centre, with x's parameter
        const std::size_t p = std::size_t(form.kept()[0]);
        c[p] = x[p];
        c = form.values(c);
        const std::vector<Interval> fx = form.residuals(x), fc = form.residuals(c);
        for (std::size_t r = 0; r < form.rows(); ++r) {
          Interval change{0, 0};
          for (std::size_t k = 1; k < n; ++k) {
            const std::size_t v = std::size_t(form.kept()[k]);
            change += S[r * n + k] * (x[v] - middle[v]);
          }
          // The residuals at points, in floating point: a margin for their rounding.
          const double difference = fx[r].mid() - fc[r].mid();
          CHECK(change.lo - 1e-12 <= difference);
          CHECK(difference <= change.hi + 1e-12);
        }
      }
    }
  }
}
