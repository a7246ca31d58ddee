// The rigorous dual bound, in plain rounded-to-nearest arithmetic with a priori error bounds
// (Higham, Accuracy and Stability of Numerical Algorithms, 2002, ch. 3) instead of interval
// arithmetic: the bound is computed as usual, alongside the sums of the absolute values of
// its terms, and lowered by what rounding can have added. The interval version rounded every
// operation outward, with branches on signs and special values, and took 8 % of a solver's
// time.
#include "lp/dual_bound.hpp"

#include <singc/interval.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace singc::detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double unit_roundoff = std::numeric_limits<double>::epsilon() / 2;  // 2^-53

/// Where r x_j is smallest over [lo, hi] for r = centre, and how far from that minimum
/// another r within `radius` of the centre can take it, per unit of radius: |x_j| when every
/// such r has the centre's sign (the same minimiser), else the larger |side|.
struct Minimiser {
  double x;
  double weight;
};

/// The Minimiser; NaN for x when the minimum is -inf (an infinite side that some such r
/// would follow).
Minimiser minimiser(double centre, double radius, double lo, double hi) {
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  if (centre - radius > 0.0) return {std::isfinite(lo) ? lo : none, std::abs(lo)};
  if (centre + radius < 0.0) return {std::isfinite(hi) ? hi : none, std::abs(hi)};
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {none, inf};
  return {centre * lo <= centre * hi ? lo : hi, std::max(std::abs(lo), std::abs(hi))};
}

}  // namespace

double rigorous_lower_bound(const LpRows& rows, const Box& box, int k, double sign,
                            const double* duals, double scale) {
  // Every sum below has at most `operations` terms, so each computed sum is within
  // gamma * (its sum of absolute values) of the exact one, gamma = operations * u / (1 -
  // operations * u) (Higham, Lemma 3.1 and eq. 3.5). `relative` is twice that, which also
  // covers the rounding of the absolute sums themselves and of the products below.
  const double operations = static_cast<double>(rows.values.size() + rows.lower.size()) +
                            static_cast<double>(box.size()) + 4.0;
  // (operations * u stays far below 1: it would take 2^53 entries to reach it.)
  const double relative = 2.0 * operations * unit_roundoff / (1.0 - operations * unit_roundoff);

  // Underflow adds at most half the smallest subnormal to an operation, whatever its
  // relative error; DBL_MIN per operation covers it.
  const double underflow = operations * std::numeric_limits<double>::min();

  // r = c - A^T y and, per column, the sum of the absolute values of its terms, and whether
  // it has any (a product that underflowed to 0 still leaves r_j unknown to within DBL_MIN).
  std::vector<double> reduced(box.size(), 0.0), magnitude(box.size(), 0.0);
  std::vector<char> has_terms(box.size(), 0);
  if (k >= 0) {
    reduced[static_cast<std::size_t>(k)] = sign;
    magnitude[static_cast<std::size_t>(k)] = std::abs(sign);
    has_terms[static_cast<std::size_t>(k)] = 1;
  }
  double total = 0.0, total_magnitude = 0.0;
  for (int i = 0; i < rows.count(); ++i) {
    const auto row = static_cast<std::size_t>(i);
    const double y = scale * duals[row];
    const double side = y > 0.0 ? rows.lower[row] : rows.upper[row];
    if (y == 0.0 || !std::isfinite(side) || !std::isfinite(y)) continue;  // y_i = 0 is valid
    const double term = y * side;
    total += term;
    total_magnitude += std::abs(term);
    for (auto e = static_cast<std::size_t>(rows.start[row]);
         e < static_cast<std::size_t>(rows.start[row + 1]); ++e) {
      if (rows.values[e] == 0.0) continue;  // a stored zero adds no term
      const double product = y * rows.values[e];
      const auto j = static_cast<std::size_t>(rows.columns[e]);
      reduced[j] -= product;
      magnitude[j] += std::abs(product);
      has_terms[j] = 1;
    }
  }

  // sum_j min over [x_j] of r_j x_j, with r_j known to within radius_j.
  double spread = 0.0;  // sum_j radius_j weight_j: how far r's errors can move the sum
  for (std::size_t j = 0; j < box.size(); ++j) {
    if (!has_terms[j]) continue;  // r_j = 0 exactly: no term, however wide the side
    const double radius = relative * magnitude[j] + underflow;
    const Minimiser at = minimiser(reduced[j], radius, box[j].lo, box[j].hi);
    if (std::isnan(at.x)) return -inf;
    const double term = reduced[j] * at.x;
    total += term;
    total_magnitude += std::abs(term);
    spread += radius * at.weight;
  }

  // The products y_i side_i and r_j x_j may underflow too: `underflow` again.
  const double error = relative * total_magnitude + (1.0 + relative) * spread + underflow;
  const double bound = rounding::down(total - (1.0 + relative) * error);
  return std::isfinite(bound) ? bound : -inf;
}

}  // namespace singc::detail
