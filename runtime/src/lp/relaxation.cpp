// Linear relaxations of the non-linear definitions over a box (method.md section 4, Fig. 3 of
// the paper). Each cut's bound is relaxed outward to absorb the rounding of its coefficients.
#include <singc/relaxation.hpp>

#include <cmath>
#include <initializer_list>
#include <limits>

namespace singc {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double relative_margin = 1e-12;

double magnitude(Interval side) {
  return std::max(std::abs(side.lo), std::abs(side.hi));
}

/// Appends lower <= terms <= upper, where the first term is the defined variable with the exact
/// coefficient 1 and the others carry rounded coefficients. Skipped unless everything is finite.
void append_cut(std::initializer_list<LinearTerm> terms, double lower, double upper, const Box& box,
                std::vector<Cut>& cuts) {
  Cut cut;
  double size = 1.0 + std::abs(std::isfinite(lower) ? lower : upper);
  for (const LinearTerm& t : terms) {
    if (!std::isfinite(t.coefficient)) return;
    if (cut.term_count > 0) {
      size += std::abs(t.coefficient) * magnitude(box[static_cast<std::size_t>(t.column)]);
    }
    cut.terms[static_cast<std::size_t>(cut.term_count++)] = t;
  }
  const double margin = relative_margin * size;
  if (!std::isfinite(margin)) return;
  cut.lower = lower - margin;
  cut.upper = upper + margin;
  cuts.push_back(cut);
}

bool finite(Interval side) {
  return std::isfinite(side.lo) && std::isfinite(side.hi);
}

}  // namespace

double Cut::evaluate(const std::vector<double>& x) const {
  double sum = 0.0;
  for (int i = 0; i < term_count; ++i) {
    const LinearTerm& t = terms[static_cast<std::size_t>(i)];
    sum += t.coefficient * x[static_cast<std::size_t>(t.column)];
  }
  return sum;
}

bool Cut::holds(const std::vector<double>& x) const {
  const double value = evaluate(x);
  return lower <= value && value <= upper;
}

void append_square_cuts(const Square& square, const Box& box, std::vector<Cut>& cuts) {
  const Interval x = box[static_cast<std::size_t>(square.x)];
  if (!finite(x) || x.is_empty()) return;
  const double v = x.lo, u = x.hi;
  // Secant: (x - u)(x - v) <= 0 on [v, u], i.e. y <= (u + v) x - u v.
  append_cut({{square.y, 1.0}, {square.x, -(u + v)}}, -inf, -u * v, box, cuts);
  // Tangents: (x - p)^2 >= 0 everywhere, i.e. y >= 2 p x - p^2.
  const auto tangent = [&](double p) {
    append_cut({{square.y, 1.0}, {square.x, -2.0 * p}}, -p * p, inf, box, cuts);
  };
  const double mid = x.mid();
  tangent(v);
  if (mid != v && mid != u) tangent(mid);
  if (u != v) tangent(u);
}

void append_product_cuts(const Product& product, const Box& box, std::vector<Cut>& cuts) {
  const Interval x = box[static_cast<std::size_t>(product.x)];
  const Interval y = box[static_cast<std::size_t>(product.y)];
  if (!finite(x) || !finite(y) || x.is_empty() || y.is_empty()) return;
  const int z = product.z, xi = product.x, yi = product.y;
  // Each cut is a product of two factors of fixed sign on the box, expanded.
  // (x - vx)(y - vy) >= 0
  append_cut({{z, 1.0}, {xi, -y.lo}, {yi, -x.lo}}, -x.lo * y.lo, inf, box, cuts);
  // (ux - x)(uy - y) >= 0
  append_cut({{z, 1.0}, {xi, -y.hi}, {yi, -x.hi}}, -x.hi * y.hi, inf, box, cuts);
  // (x - vx)(uy - y) >= 0
  append_cut({{z, 1.0}, {xi, -y.hi}, {yi, -x.lo}}, -inf, -x.lo * y.hi, box, cuts);
  // (ux - x)(y - vy) >= 0
  append_cut({{z, 1.0}, {xi, -y.lo}, {yi, -x.hi}}, -inf, -x.hi * y.lo, box, cuts);
}

std::vector<Cut> relaxation_cuts(const QuadraticSystem& system, const Box& box) {
  std::vector<Cut> cuts;
  cuts.reserve(4 * (system.squares.size() + system.products.size()));
  for (const Square& square : system.squares) append_square_cuts(square, box, cuts);
  for (const Product& product : system.products) append_product_cuts(product, box, cuts);
  return cuts;
}

}  // namespace singc
