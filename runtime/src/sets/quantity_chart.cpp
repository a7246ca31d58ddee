// QuantityChart (quantity_chart.hpp): which C-spaces are graphs over their free quantities,
// and the enclosure of the configuration over a box of them.
#include "sets/quantity_chart.hpp"

#include <singc/angle.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singc::detail {
namespace {

/// How far past a coordinate's range, relative to its size, an enclosure may go by rounding
/// (see cover()).
constexpr double kRoundingSlack = 1e-12;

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

/// The axis of an angle with the range `range`: a whole turn, or its range, cut at the quarter
/// turns.
QuantityChart::Axis angle_axis(int quantity, Interval range) {
  QuantityChart::Axis axis{quantity, true, {}, !(range.width() < 2.0 * std::numbers::pi)};
  axis.cuts = quarter_cuts(axis.circle ? Interval(-std::numbers::pi, std::numbers::pi) : range);
  return axis;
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

/// sqrt of a non-negative interval, outward rounded.
Interval root(Interval x) {
  return {rounding::down(std::sqrt(std::max(0.0, rounding::down(x.lo)))),
          rounding::up(std::sqrt(rounding::up(x.hi)))};
}

/// x / r for an interval r of one sign, outward rounded.
Interval quotient(Interval x, Interval r) {
  const double p[4] = {x.lo / r.lo, x.lo / r.hi, x.hi / r.lo, x.hi / r.hi};
  return {rounding::down(*std::min_element(p, p + 4)), rounding::up(*std::max_element(p, p + 4))};
}

/// The other operand of a product z = x * y that has `operand`, or -1.
int partner_in(const Product& p, int operand) {
  if (p.x == operand) return p.y;
  if (p.y == operand) return p.x;
  return -1;
}

}  // namespace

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

std::optional<QuantityChart> QuantityChart::chained(const QuadraticSystem& cspace) {
  const std::size_t n = cspace.variables.size();
  const QuantityVariables vars = quantity_variables(cspace);
  QuantityChart chart;
  chart.cspace_ = &cspace;
  chart.chained_ = true;
  std::vector<bool> known(n, false), circle(cspace.quantities.size(), false);
  std::vector<bool> used(cspace.equations.size(), false);
  for (std::size_t r = 0; r < cspace.equations.size(); ++r)
    if (const int q = circle_of(cspace, cspace.equations[r], vars); q >= 0) {
      if (cspace.quantities[std::size_t(q)].fixed) return std::nullopt;
      circle[std::size_t(q)] = used[r] = true;
      known[std::size_t(vars.cosine[std::size_t(q)])] = true;
      known[std::size_t(vars.sine[std::size_t(q)])] = true;
    }
  // A pinned variable (a --fix) is known; squares and products once their operands are.
  for (std::size_t v = 0; v < n; ++v) {
    const int q = cspace.variables[v].quantity;
    if (q >= 0 && cspace.quantities[std::size_t(q)].fixed) known[v] = true;
  }
  const auto operands_known = [&] {
    for (const Square& q : cspace.squares)
      if (known[std::size_t(q.x)]) known[std::size_t(q.y)] = true;
    for (const Product& p : cspace.products)
      if (known[std::size_t(p.x)] && known[std::size_t(p.y)]) known[std::size_t(p.z)] = true;
  };
  operands_known();
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t r = 0; r < cspace.equations.size(); ++r) {
      if (used[r]) continue;
      int unknown = -1, count = 0;
      for (const LinearTerm& t : cspace.equations[r].terms)
        if (!known[std::size_t(t.column)] && t.coefficient != 0.0) unknown = t.column, ++count;
      if (count != 1 || cspace.variables[std::size_t(unknown)].kind != VariableKind::coordinate)
        continue;
      known[std::size_t(unknown)] = used[r] = progress = true;
      Definition d{int(r), unknown, {}, {}};
      for (const LinearTerm& t : cspace.equations[r].terms) {
        for (std::size_t k = 0; k < cspace.squares.size(); ++k)
          if (cspace.squares[k].y == t.column) d.squares.push_back(int(k));
        for (std::size_t k = 0; k < cspace.products.size(); ++k)
          if (cspace.products[k].z == t.column) d.products.push_back(int(k));
      }
      chart.definitions_.push_back(std::move(d));
      operands_known();
    }
  }
  if (std::find(used.begin(), used.end(), false) != used.end()) return std::nullopt;
  if (std::find(known.begin(), known.end(), false) != known.end()) return std::nullopt;
  for (std::size_t q = 0; q < cspace.quantities.size(); ++q) {
    const SystemQuantity& quantity = cspace.quantities[q];
    if (quantity.fixed || quantity.kind != QuantityKind::angle) continue;
    if (!circle[q]) return std::nullopt;
    chart.add_axis(angle_axis(int(q), quantity.range), vars);
  }
  if (chart.axes_.empty()) return std::nullopt;
  return chart;
}

std::optional<QuantityChart> QuantityChart::of(const QuadraticSystem& cspace) {
  for (const SystemVariable& v : cspace.variables)
    if (!is_configuration(v.kind) && v.kind != VariableKind::square &&
        v.kind != VariableKind::product)
      return std::nullopt;
  for (const LinearRow& row : cspace.inequalities)
    if (!is_chord(row, cspace)) return std::nullopt;

  // How often each variable appears: in rows, and as an operand of a definition.
  const std::size_t n = cspace.variables.size();
  std::vector<int> uses(n, 0), operand(n, 0);
  for (const LinearRow& row : cspace.equations)
    for (const LinearTerm& t : row.terms) ++uses[std::size_t(t.column)];
  for (const Square& q : cspace.squares) ++operand[std::size_t(q.x)];
  for (const Product& p : cspace.products) ++operand[std::size_t(p.x)], ++operand[std::size_t(p.y)];
  const auto fixed = [&](std::size_t v) {
    const int q = cspace.variables[v].quantity;
    return q >= 0 && cspace.quantities[std::size_t(q)].fixed;
  };

  const QuantityVariables vars = quantity_variables(cspace);
  QuantityChart chart;
  chart.cspace_ = &cspace;
  std::vector<bool> circle(cspace.quantities.size(), false), defined(n, false);
  for (std::size_t r = 0; r < cspace.equations.size(); ++r) {
    const LinearRow& row = cspace.equations[r];
    if (const int q = circle_of(cspace, row, vars); q >= 0) {
      circle[std::size_t(q)] = true;
      continue;
    }
    // A coordinate of its own, or failing one a product of its own (r cos q of a polar pair):
    // a spatial arm's tip row also holds products of angles that no other row has.
    int own = -1;
    for (const VariableKind wanted : {VariableKind::coordinate, VariableKind::product})
      for (const LinearTerm& t : row.terms) {
        const auto v = std::size_t(t.column);
        if (own < 0 && cspace.variables[v].kind == wanted && uses[v] == 1 && operand[v] == 0 &&
            t.coefficient != 0.0 && !fixed(v))
          own = t.column;
      }
    if (own < 0) return chained(cspace);
    defined[std::size_t(own)] = true;
    chart.definitions_.push_back({int(r), own, {}, {}});
  }
  // A definition's other terms must be free of defined variables: then any order evaluates.
  for (const Definition& d : chart.definitions_)
    for (const LinearTerm& t : cspace.equations[std::size_t(d.row)].terms)
      if (t.column != d.variable && defined[std::size_t(t.column)]) return chained(cspace);

  // The polar pairs: an angle whose cos and sin appear only in its circle and in the defined
  // products r cos q, r sin q, with a length r of one sign that appears nowhere else.
  std::vector<bool> polar_quantity(cspace.quantities.size(), false), explained(n, false);
  for (std::size_t q = 0; q < cspace.quantities.size(); ++q) {
    const int c = vars.cosine[q], s = vars.sine[q];
    if (c < 0 || cspace.quantities[q].fixed || !circle[q] || uses[std::size_t(c)] != 0 ||
        uses[std::size_t(s)] != 0 || operand[std::size_t(c)] != 2 || operand[std::size_t(s)] != 2 ||
        cspace.quantities[q].range.width() < 2.0 * std::numbers::pi)
      continue;
    // cos^2 q and sin^2 q in the circle row only: no other row reads the angle.
    bool squares_alone = true;
    for (const Square& sq : cspace.squares)
      if ((sq.x == c || sq.x == s) && uses[std::size_t(sq.y)] != 1) squares_alone = false;
    if (!squares_alone) continue;
    Polar polar{c, s, -1, -1, -1};
    for (const Product& p : cspace.products) {
      if (!defined[std::size_t(p.z)]) continue;
      if (const int r = partner_in(p, c); r >= 0) polar.radius = r, polar.cosine_product = p.z;
    }
    for (const Product& p : cspace.products)
      if (defined[std::size_t(p.z)] && polar.radius >= 0 && partner_in(p, s) == polar.radius)
        polar.sine_product = p.z;
    if (polar.sine_product < 0) continue;
    const auto r = std::size_t(polar.radius);
    const Interval length = cspace.initial_box[r];
    if (cspace.variables[r].kind != VariableKind::coordinate || fixed(r) || uses[r] != 0 ||
        operand[r] != 2 || !(length.lo > 0.0 || length.hi < 0.0) || !std::isfinite(length.lo) ||
        !std::isfinite(length.hi))
      continue;
    polar_quantity[q] = polar_quantity[std::size_t(cspace.variables[r].quantity)] = true;
    explained[std::size_t(polar.cosine_product)] = explained[std::size_t(polar.sine_product)] =
        true;
    chart.polars_.push_back(polar);
  }
  // A row-defined product of free quantities would tie them: not a graph.
  for (const Product& p : cspace.products)
    if (defined[std::size_t(p.z)] && !explained[std::size_t(p.z)]) return std::nullopt;

  for (std::size_t q = 0; q < cspace.quantities.size(); ++q) {
    const SystemQuantity& quantity = cspace.quantities[q];
    if (quantity.fixed || polar_quantity[q]) continue;
    if (quantity.kind == QuantityKind::angle) {
      if (vars.cosine[q] < 0) continue;
      if (!circle[q]) return std::nullopt;
      chart.add_axis(angle_axis(int(q), quantity.range), vars);
    } else {
      const int v = vars.value[q];
      if (v < 0 || defined[std::size_t(v)]) continue;
      const Interval range = cspace.initial_box[std::size_t(v)];
      if (!std::isfinite(range.lo) || !std::isfinite(range.hi)) return std::nullopt;
      chart.add_axis({int(q), false, {range.lo, range.hi}, false}, vars);
    }
  }
  if (chart.axes_.empty()) return std::nullopt;
  return chart;
}

QuantityChart::Cover QuantityChart::cover(const std::vector<Interval>& sides, Box& box) const {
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
  if (!propagate_definitions(s, box)) return Cover::none;
  // Whole while every defined side falls inside the side its range allows. A range passed by
  // rounding alone counts as held: the frontend bounds a point by the arm's reach, which the
  // stretched arm meets exactly, and an enclosure there exceeds it by a few ulps.
  bool whole = true;
  const auto narrow = [&](int variable, Interval value, bool derived) {
    Interval& side = box[std::size_t(variable)];
    const double slack = derived && std::isfinite(side.lo) && std::isfinite(side.hi)
                             ? kRoundingSlack * (1 + std::abs(side.lo) + std::abs(side.hi))
                             : 0.0;
    whole = whole && side.lo - slack <= value.lo && value.hi <= side.hi + slack;
    side = intersect(side, value);
    return !side.is_empty();
  };
  for (const Definition& d : definitions_) {
    if (chained_) evaluate_operands(d, box);
    Interval rest(s.equations[std::size_t(d.row)].rhs);
    double own = 0.0;
    for (const LinearTerm& t : s.equations[std::size_t(d.row)].terms) {
      if (t.column == d.variable)
        own = t.coefficient;
      else
        rest -= Interval(t.coefficient) * box[std::size_t(t.column)];
    }
    // A coordinate's range may be the frontend's reach bound; a product's is its operands'.
    // Along a chain of link frames each range is one that no configuration leaves (a
    // rotation's entry in [-1, 1], an origin within the links' reach): an enclosure past it
    // is the enclosure's width, not the C-space's edge.
    const bool was_whole = whole;
    if (!narrow(d.variable, divide(rest, own), true)) return Cover::none;
    if (chained_) whole = was_whole;
  }
  for (const Polar& p : polars_) {
    const Interval x = box[std::size_t(p.cosine_product)], y = box[std::size_t(p.sine_product)];
    const Interval length = root(sqr(x) + sqr(y));
    const bool positive = box[std::size_t(p.radius)].lo > 0.0;
    // A length's range is a joint's limit, as written: no slack.
    if (!narrow(p.radius, positive ? length : -length, false)) return Cover::none;
    // cos q and sin q are x / r and y / r, on the circle by construction: their sides may only
    // narrow (an overestimate past +-1 says nothing of the C-space's edge).
    const Interval r = box[std::size_t(p.radius)];
    Interval& c = box[std::size_t(p.cosine)];
    Interval& n = box[std::size_t(p.sine)];
    c = intersect(c, quotient(x, r));
    n = intersect(n, quotient(y, r));
    if (c.is_empty() || n.is_empty()) return Cover::none;
  }
  if (!propagate_definitions(s, box)) return Cover::none;
  return whole ? Cover::whole : Cover::part;
}

void QuantityChart::add_axis(Axis axis, const QuantityVariables& vars) {
  const auto q = std::size_t(axis.quantity);
  axes_.push_back(std::move(axis));
  cosine_.push_back(vars.cosine[q]);
  sine_.push_back(vars.sine[q]);
  value_.push_back(vars.value[q]);
}

void QuantityChart::evaluate_operands(const Definition& d, Box& box) const {
  const QuadraticSystem& s = *cspace_;
  for (const int k : d.squares) {
    const Square& q = s.squares[std::size_t(k)];
    box[std::size_t(q.y)] = intersect(box[std::size_t(q.y)], sqr(box[std::size_t(q.x)]));
  }
  for (const int k : d.products) {
    const Product& p = s.products[std::size_t(k)];
    box[std::size_t(p.z)] =
        intersect(box[std::size_t(p.z)], box[std::size_t(p.x)] * box[std::size_t(p.y)]);
  }
}

int QuantityChart::axis_of(int quantity) const {
  for (std::size_t a = 0; a < axes_.size(); ++a)
    if (axes_[a].quantity == quantity) return int(a);
  return -1;
}

namespace {

std::vector<Interval> point_sides(const std::vector<double>& axes) {
  std::vector<Interval> sides;
  for (const double v : axes) sides.emplace_back(v);
  return sides;
}

}  // namespace

bool QuantityChart::on_cspace(const std::vector<double>& axes) const {
  Box box;
  return cover(point_sides(axes), box) != Cover::none;
}

std::vector<double> QuantityChart::quantities_at(const std::vector<double>& axes) const {
  const QuadraticSystem& s = *cspace_;
  Box box;
  cover(point_sides(axes), box);
  const QuantityVariables vars = quantity_variables(s);
  std::vector<double> out(s.quantities.size());
  for (std::size_t q = 0; q < out.size(); ++q) {
    const auto mid = [&](int v) { return v < 0 ? 0.0 : box[std::size_t(v)].mid(); };
    out[q] = s.quantities[q].kind == QuantityKind::angle
                 ? std::atan2(mid(vars.sine[q]), mid(vars.cosine[q]))
                 : mid(vars.value[q]);
  }
  for (std::size_t a = 0; a < axes_.size(); ++a) out[std::size_t(axes_[a].quantity)] = axes[a];
  return out;
}

}  // namespace singc::detail
