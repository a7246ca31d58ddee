// ReducedLp: which equations to solve out, the substituted rows, and the multipliers mapped
// back to the original rows.
#include "lp/reduced_lp.hpp"

#include <algorithm>
#include <cmath>

namespace singc::detail {
namespace {

/// A pivot this much smaller than its equation's largest coefficient would blow the
/// substituted rows' coefficients up; such an equation stays an equation.
constexpr double smallest_relative_pivot = 0.1;

struct Term {
  int column;
  double coefficient;
};

/// Sums terms over the kept variables, in the order they first appear, so that the reduced
/// rows come out the same for the same input.
class RowAccumulator {
 public:
  explicit RowAccumulator(std::size_t variables) : sum_(variables, 0.0), seen_(variables, 0) {}

  void add(int column, double coefficient) {
    const auto c = static_cast<std::size_t>(column);
    if (!seen_[c]) {
      seen_[c] = 1;
      order_.push_back(column);
    }
    sum_[c] += coefficient;
  }

  /// The summed terms (exact cancellations dropped), and a reset for the next row.
  std::vector<Term> take() {
    std::vector<Term> terms;
    for (const int column : order_) {
      const auto c = static_cast<std::size_t>(column);
      if (sum_[c] != 0.0) terms.push_back({column, sum_[c]});
      sum_[c] = 0.0;
      seen_[c] = 0;
    }
    order_.clear();
    return terms;
  }

 private:
  std::vector<double> sum_;
  std::vector<char> seen_;
  std::vector<int> order_;
};

}  // namespace

ReducedLp::ReducedLp(const LpRows& rows, int equations, const Box& box)
    : original_(rows),
      kept_of_(box.size(), -1),
      eliminated_of_(box.size(), -1),
      reduced_row_(static_cast<std::size_t>(rows.count()), -1) {
  choose_eliminations(rows, equations);
  build_rows(rows, equations, box);
}

void ReducedLp::choose_eliminations(const LpRows& original, int equations) {
  // How many equations each variable is in, and how many other rows: an eliminated
  // variable's equation is copied into each of those, so the fewest is best.
  std::vector<int> in_equations(kept_of_.size(), 0), in_rows(kept_of_.size(), 0);
  for (int i = 0; i < original.count(); ++i) {
    const auto row = static_cast<std::size_t>(i);
    for (int e = original.start[row]; e < original.start[row + 1]; ++e) {
      const auto j = static_cast<std::size_t>(original.columns[static_cast<std::size_t>(e)]);
      ++(i < equations ? in_equations : in_rows)[j];
    }
  }
  for (int i = 0; i < equations; ++i) {
    const auto row = static_cast<std::size_t>(i);
    if (original.lower[row] != original.upper[row] || !std::isfinite(original.lower[row])) {
      continue;
    }
    const auto begin = static_cast<std::size_t>(original.start[row]);
    const auto end = static_cast<std::size_t>(original.start[row + 1]);
    double largest = 0.0;
    for (std::size_t e = begin; e < end; ++e)
      largest = std::max(largest, std::abs(original.values[e]));
    int pivot = -1;
    double pivot_value = 0.0;
    for (std::size_t e = begin; e < end; ++e) {
      const int j = original.columns[e];
      const double a = original.values[e];
      const auto jj = static_cast<std::size_t>(j);
      // (A coefficient a parameter made 0 is no pivot, even in an equation of zeros.)
      if (in_equations[jj] != 1 || a == 0.0 ||
          !(std::abs(a) >= smallest_relative_pivot * largest)) {
        continue;
      }
      const auto pick = static_cast<std::size_t>(pivot);
      const bool better = pivot < 0 || in_rows[jj] < in_rows[pick] ||
                          (in_rows[jj] == in_rows[pick] && std::abs(a) > std::abs(pivot_value));
      if (better) {
        pivot = j;
        pivot_value = a;
      }
    }
    if (pivot < 0) continue;
    eliminated_of_[static_cast<std::size_t>(pivot)] = static_cast<int>(eliminated_.size());
    eliminated_.push_back({pivot, i, pivot_value, original.lower[row] / pivot_value, {}});
  }
  int kept = 0;
  for (std::size_t j = 0; j < kept_of_.size(); ++j) {
    if (eliminated_of_[j] < 0) kept_of_[j] = kept++;
  }
  // x_p = b / a_p - sum_q (a_q / a_p) x_q. The other variables of a pivot's equation are in
  // no other equation's pivot, since a pivot is in one equation only: all of them are kept.
  for (EliminatedVariable& v : eliminated_) {
    const auto row = static_cast<std::size_t>(v.equation);
    for (int e = original.start[row]; e < original.start[row + 1]; ++e) {
      const int j = original.columns[static_cast<std::size_t>(e)];
      if (j == v.variable) continue;
      v.terms.push_back({kept_of_[static_cast<std::size_t>(j)],
                         -original.values[static_cast<std::size_t>(e)] / v.coefficient});
    }
  }
}

void ReducedLp::build_rows(const LpRows& original, int equations, const Box& box) {
  for (std::size_t j = 0; j < kept_of_.size(); ++j) {
    if (kept_of_[j] >= 0) box_.push_back(box[j]);
  }
  std::vector<char> solved_out(static_cast<std::size_t>(equations), 0);
  for (const EliminatedVariable& v : eliminated_)
    solved_out[static_cast<std::size_t>(v.equation)] = 1;
  RowAccumulator sum(box_.size());
  for (int i = 0; i < original.count(); ++i) {
    const auto row = static_cast<std::size_t>(i);
    if (i < equations && solved_out[row]) continue;
    double shift = 0.0;
    for (int e = original.start[row]; e < original.start[row + 1]; ++e) {
      const auto j = static_cast<std::size_t>(original.columns[static_cast<std::size_t>(e)]);
      const double a = original.values[static_cast<std::size_t>(e)];
      if (kept_of_[j] >= 0) {
        sum.add(kept_of_[j], a);
        continue;
      }
      const EliminatedVariable& v = eliminated_[static_cast<std::size_t>(eliminated_of_[j])];
      shift += a * v.constant;
      for (const ObjectiveTerm& t : v.terms) sum.add(t.variable, a * t.coefficient);
    }
    reduced_row_[row] = rows_.count();
    original_row_.push_back(i);
    rows_.add(sum.take(), original.lower[row] - shift, original.upper[row] - shift);
  }
  bound_rows_start_ = rows_.count();
  for (const EliminatedVariable& v : eliminated_) {
    for (const ObjectiveTerm& t : v.terms) sum.add(t.variable, t.coefficient);
    const Interval& side = box[static_cast<std::size_t>(v.variable)];
    rows_.add(sum.take(), side.lo - v.constant, side.hi - v.constant);
    original_row_.push_back(-1);
  }
}

LinearObjective ReducedLp::objective(int k, double sign) const {
  const auto j = static_cast<std::size_t>(k);
  if (kept_of_[j] >= 0) return {{kept_of_[j], sign}};
  LinearObjective objective;
  for (const ObjectiveTerm& t : eliminated_[static_cast<std::size_t>(eliminated_of_[j])].terms) {
    objective.push_back({t.variable, sign * t.coefficient});
  }
  return objective;
}

double ReducedLp::constant(int k) const {
  const int e = eliminated_of_[static_cast<std::size_t>(k)];
  return e < 0 ? 0.0 : eliminated_[static_cast<std::size_t>(e)].constant;
}

void ReducedLp::narrow(int k, const Interval& side, ActiveSetSimplex& simplex) {
  const auto j = static_cast<std::size_t>(k);
  if (kept_of_[j] >= 0) {
    box_[static_cast<std::size_t>(kept_of_[j])] = side;
    return;
  }
  const auto e = static_cast<std::size_t>(eliminated_of_[j]);
  const double constant = eliminated_[e].constant;
  simplex.set_row_sides(bound_row(e), side.lo - constant, side.hi - constant);
}

void ReducedLp::original_duals(const std::vector<double>& reduced, int k, double sign,
                               std::vector<double>& out) const {
  out.assign(static_cast<std::size_t>(original_.count()), 0.0);
  for (int r = 0; r < bound_rows_start_; ++r) {
    out[static_cast<std::size_t>(original_row_[static_cast<std::size_t>(r)])] =
        reduced[static_cast<std::size_t>(r)];
  }
  // (A^T y)_p over the rows mapped so far, for each eliminated p.
  std::vector<double> column_sum(eliminated_.size(), 0.0);
  for (int i = 0; i < original_.count(); ++i) {
    const double y = out[static_cast<std::size_t>(i)];
    if (y == 0.0) continue;
    const auto row = static_cast<std::size_t>(i);
    for (int e = original_.start[row]; e < original_.start[row + 1]; ++e) {
      const int p =
          eliminated_of_[static_cast<std::size_t>(original_.columns[static_cast<std::size_t>(e)])];
      if (p >= 0)
        column_sum[static_cast<std::size_t>(p)] +=
            y * original_.values[static_cast<std::size_t>(e)];
    }
  }
  // The reduced cost of x_p, c_p - (A^T y)_p - a_p y_e, must be the multiplier z of its bound
  // row, which the rigorous bound then takes from x_p's side.
  for (std::size_t e = 0; e < eliminated_.size(); ++e) {
    const EliminatedVariable& v = eliminated_[e];
    const double objective = v.variable == k ? sign : 0.0;
    const double z = reduced[static_cast<std::size_t>(bound_row(e))];
    out[static_cast<std::size_t>(v.equation)] = (objective - column_sum[e] - z) / v.coefficient;
  }
}

std::vector<ActiveConstraint> ReducedLp::reduced_active(
    const std::vector<ActiveConstraint>& active) const {
  std::vector<ActiveConstraint> reduced;
  const int rows = original_.count();
  for (const ActiveConstraint& c : active) {
    if (c.index < rows) {
      const int r = reduced_row_[static_cast<std::size_t>(c.index)];
      if (r >= 0) reduced.push_back({r, c.upper});
      continue;
    }
    const auto j = static_cast<std::size_t>(c.index - rows);
    if (kept_of_[j] >= 0) {
      reduced.push_back({rows_.count() + kept_of_[j], c.upper});
    } else {
      reduced.push_back({bound_row(static_cast<std::size_t>(eliminated_of_[j])), c.upper});
    }
  }
  return reduced;
}

}  // namespace singc::detail
