// QuantityChart (quantity_chart.hpp): which C-spaces are graphs over their free quantities,
// and the enclosure of the configuration over a box of them.
#include "sets/quantity_chart.hpp"

#include <singc/angle.hpp>

#include <cmath>
#include <numbers>

namespace singc::detail {
namespace {

/// x / a for a non-zero constant a, outward rounded.
Interval divide(Interval x, double a) {
  const double p = x.lo / a, q = x.hi / a;
  return {rounding::down(std::min(p, q)), rounding::up(std::max(p, q))};
}

/// The cuts of an angle's range: its ends and the multiples of pi/2 strictly inside.
std::vector<double> quarter_cuts(Interval range) {
  const double quarter = 0.5 * std::numbers::pi;
  std::vector<double> cuts{range.lo};
  for (double k = std::floor(range.lo / quarter) + 1; k * quarter < range.hi; ++k)
    if (k * quarter > range.lo) cuts.push_back(k * quarter);
  cuts.push_back(range.hi);
  return cuts;
}

/// The variables of each quantity: cos, sin, value (-1 where it has none).
struct QuantityVariables {
  std::vector<int> cosine, sine, value;
};

QuantityVariables quantity_variables(const QuadraticSystem& s) {
  QuantityVariables out;
  out.cosine.assign(s.quantities.size(), -1);
  out.sine = out.value = out.cosine;
  for (std::size_t v = 0; v < s.variables.size(); ++v) {
    const SystemVariable& var = s.variables[v];
    if (var.quantity < 0) continue;
    const auto q = std::size_t(var.quantity);
    if (var.kind == VariableKind::cosine) out.cosine[q] = int(v);
    if (var.kind == VariableKind::sine) out.sine[q] = int(v);
    if (var.kind == VariableKind::coordinate) out.value[q] = int(v);
  }
  return out;
}

/// The angle whose cos^2 + sin^2 = 1 `row` is, or -1.
int circle_of(const QuadraticSystem& s, const LinearRow& row, const QuantityVariables& vars) {
  if (row.terms.size() != 2 || row.rhs != 1.0) return -1;
  std::vector<int> operand;
  for (const LinearTerm& t : row.terms) {
    if (t.coefficient != 1.0) return -1;
    for (const Square& q : s.squares)
      if (q.y == t.column) operand.push_back(q.x);
  }
  if (operand.size() != 2) return -1;
  for (std::size_t q = 0; q < s.quantities.size(); ++q) {
    const int c = vars.cosine[q], n = vars.sine[q];
    if (c >= 0 && ((operand[0] == c && operand[1] == n) || (operand[0] == n && operand[1] == c)))
      return int(q);
  }
  return -1;
}

/// Whether an inequality involves only the cos and sin of one angle: the chord of its range.
bool is_chord(const LinearRow& row, const QuadraticSystem& s) {
  int quantity = -1;
  for (const LinearTerm& t : row.terms) {
    const SystemVariable& v = s.variables[std::size_t(t.column)];
    if (v.kind != VariableKind::cosine && v.kind != VariableKind::sine) return false;
    if (quantity >= 0 && v.quantity != quantity) return false;
    quantity = v.quantity;
  }
  return true;
}

}  // namespace

std::optional<QuantityChart> QuantityChart::of(const QuadraticSystem& cspace) {
  for (const SystemVariable& v : cspace.variables)
    if (!is_configuration(v.kind) && v.kind != VariableKind::square &&
        v.kind != VariableKind::product)
      return std::nullopt;
  for (const LinearRow& row : cspace.inequalities)
    if (!is_chord(row, cspace)) return std::nullopt;

  // How often each variable appears: in rows, and as an operand of a definition.
  std::vector<int> uses(cspace.variables.size(), 0);
  std::vector<bool> operand(cspace.variables.size(), false);
  for (const LinearRow& row : cspace.equations)
    for (const LinearTerm& t : row.terms) ++uses[std::size_t(t.column)];
  for (const Square& q : cspace.squares) operand[std::size_t(q.x)] = true;
  for (const Product& p : cspace.products)
    operand[std::size_t(p.x)] = operand[std::size_t(p.y)] = true;

  const QuantityVariables vars = quantity_variables(cspace);
  QuantityChart chart;
  chart.cspace_ = &cspace;
  std::vector<bool> circle(cspace.quantities.size(), false),
      defined(cspace.variables.size(), false);
  for (std::size_t r = 0; r < cspace.equations.size(); ++r) {
    const LinearRow& row = cspace.equations[r];
    if (const int q = circle_of(cspace, row, vars); q >= 0) {
      circle[std::size_t(q)] = true;
      continue;
    }
    int own = -1;
    for (const LinearTerm& t : row.terms) {
      const auto v = std::size_t(t.column);
      if (cspace.variables[v].kind == VariableKind::coordinate && uses[v] == 1 && !operand[v] &&
          t.coefficient != 0.0 &&
          !cspace.quantities[std::size_t(cspace.variables[v].quantity)].fixed)
        own = t.column;
    }
    if (own < 0) return std::nullopt;
    defined[std::size_t(own)] = true;
    chart.definitions_.push_back({int(r), own});
  }
  // A definition's other terms must be free of defined coordinates: then any order evaluates.
  for (const Definition& d : chart.definitions_)
    for (const LinearTerm& t : cspace.equations[std::size_t(d.row)].terms)
      if (t.column != d.variable && defined[std::size_t(t.column)]) return std::nullopt;

  for (std::size_t q = 0; q < cspace.quantities.size(); ++q) {
    const SystemQuantity& quantity = cspace.quantities[q];
    if (quantity.fixed) continue;
    Axis axis{int(q), quantity.kind == QuantityKind::angle, {}, false};
    if (axis.angle) {
      if (vars.cosine[q] < 0) continue;
      if (!circle[q]) return std::nullopt;
      const Interval range = quantity.range;
      axis.circle = !(range.width() < 2.0 * std::numbers::pi);
      axis.cuts = quarter_cuts(axis.circle ? Interval(-std::numbers::pi, std::numbers::pi) : range);
    } else {
      const int v = vars.value[q];
      if (v < 0 || defined[std::size_t(v)]) continue;
      const Interval range = cspace.initial_box[std::size_t(v)];
      if (!std::isfinite(range.lo) || !std::isfinite(range.hi)) return std::nullopt;
      axis.cuts = {range.lo, range.hi};
    }
    chart.axes_.push_back(std::move(axis));
    chart.cosine_.push_back(vars.cosine[q]);
    chart.sine_.push_back(vars.sine[q]);
    chart.value_.push_back(vars.value[q]);
  }
  if (chart.axes_.empty()) return std::nullopt;
  return chart;
}

bool QuantityChart::enclose(const std::vector<Interval>& sides, Box& box) const {
  const QuadraticSystem& s = *cspace_;
  box = s.initial_box;
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    if (axes_[a].angle) {
      auto c = std::size_t(cosine_[a]), n = std::size_t(sine_[a]);
      box[c] = intersect(box[c], cos_enclosure(sides[a]));
      box[n] = intersect(box[n], sin_enclosure(sides[a]));
    } else {
      auto v = std::size_t(value_[a]);
      box[v] = intersect(box[v], sides[a]);
    }
  }
  if (!propagate_definitions(s, box)) return false;
  for (const Definition& d : definitions_) {
    Interval rest(s.equations[std::size_t(d.row)].rhs);
    double own = 0.0;
    for (const LinearTerm& t : s.equations[std::size_t(d.row)].terms) {
      if (t.column == d.variable)
        own = t.coefficient;
      else
        rest -= Interval(t.coefficient) * box[std::size_t(t.column)];
    }
    Interval& side = box[std::size_t(d.variable)];
    side = intersect(side, divide(rest, own));
    if (side.is_empty()) return false;
  }
  return propagate_definitions(s, box);
}

}  // namespace singc::detail
