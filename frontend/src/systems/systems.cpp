// Assembly of each set's polynomial rows from Phi and L (method.md section 2), then the
// quadratic reduction, then the bounds that --emit-equations shows (the solver recomputes them
// for its own parameters). Kernel vectors get one unit variable per component, in [-1, 1], and
// a sign row c.v >= 0 (see SetBuilder::fix_sign): either v or -v satisfies it, so no
// configuration is lost, and the solver does not find every kernel vector twice.
#include "systems/systems.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include <singc/angle.hpp>

#include "systems/quadratic_form.hpp"

namespace singc {
namespace {

using GiNaC::ex;

/// Positions in L.columns of each group of columns.
struct ColumnGroups {
  std::vector<int> output, input, passive;
};

ColumnGroups column_groups(const ir::VelocityMatrix& L) {
  ColumnGroups g;
  for (int j = 0; j < int(L.columns.size()); ++j) {
    if (j < L.output_count) {
      g.output.push_back(j);
    } else if (j < L.output_count + L.input_count) {
      g.input.push_back(j);
    } else {
      g.passive.push_back(j);
    }
  }
  return g;
}

std::vector<int> joined(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// Phi(q) = 0 and cos^2 + sin^2 = 1 for every angle: the rows every system starts with.
std::vector<PolynomialRow> configuration_rows(const ir::Mechanism& m) {
  std::vector<PolynomialRow> rows;
  for (const auto& c : m.constraints) rows.push_back({c.polynomial, c.origin});
  for (const auto& limit : m.limits)
    if (!limit.in_range) rows.push_back({limit.polynomial, limit.origin, true});
  for (const auto& c : m.inequalities) rows.push_back({c.polynomial, c.origin, true});
  for (std::size_t q = 0; q < m.quantities.size(); ++q) {
    const ir::Quantity& angle = m.quantities[q];
    if (angle.kind != QuantityKind::angle) continue;
    ex circle = -1;
    for (const auto& v : m.configuration)
      if (v.quantity == int(q)) circle += GiNaC::pow(v.symbol, 2);
    rows.push_back({circle, "line " + std::to_string(angle.location.line) + ": angle " +
                                angle.name + ": cos^2 + sin^2 = 1"});
  }
  return rows;
}

/// The smallest prime above n.
int next_prime(int n) {
  for (int p = n + 1;; ++p) {
    bool prime = true;
    for (int d = 2; d * d <= p && prime; ++d) prime = p % d != 0;
    if (prime) return p;
  }
}

ex sum_of_squares(const std::vector<ex>& v) {
  ex s = 0;
  for (const ex& x : v) s += GiNaC::pow(x, 2);
  return s;
}

/// Collects the variables and rows of one set's system before its reduction.
class SetBuilder {
 public:
  explicit SetBuilder(const ir::Mechanism& m)
      : m_(m), variables_(m.configuration), rows_(configuration_rows(m)) {}

  /// A new unit variable, a component of a kernel vector.
  ex unit(const std::string& name) {
    return add({name, VariableKind::unit, -1, GiNaC::realsymbol(name), -1.0, 1.0});
  }
  /// A joint limit's slack s, g = s^2 with g <= 1: s in [0, 1], since only s^2 enters.
  ex slack(const std::string& name) {
    return add({name, VariableKind::slack, -1, GiNaC::realsymbol(name), 0.0, 1.0});
  }
  /// c.v >= 0 for the kernel vector v, with c = (1, 1/11, 1/13, 1/17, ...): of v and -v, one
  /// satisfies it, so fixing the sign this way loses no configuration and halves the search.
  /// Fixing it by v_1 >= 0 alone does not halve it where v_1 = 0 on a whole branch, as u_1 of
  /// planar_2dof's IO along its curve: boxes there held both u and -u, and their relaxation was
  /// too loose to shrink (IO at sigma 0.01: 19546 boxes in 69.8 s, against 13467 in 29.7 s). The
  /// first weight dominates, so where v_1 stays away from 0 this is about v_1 >= 0; the others
  /// are unlike each other, so that c.v = 0 is no branch of a mechanism's kernel.
  void fix_sign(const std::vector<ex>& v, const std::string& origin) {
    if (v.empty()) return;  // a set over no columns (RPM without passive joints): no sign
    ex row = v[0];
    int prime = 7;
    for (std::size_t k = 1; k < v.size(); ++k) {
      prime = next_prime(prime);
      row += v[k] / GiNaC::numeric(prime);
    }
    rows_.push_back({row, origin, true});
  }
  /// A new variable defined by `definition` (an expression over the others).
  ex defined(const std::string& name, const ex& definition, const std::string& origin) {
    const ex w = add({name, VariableKind::defined, -1, GiNaC::realsymbol(name)});
    rows_.push_back({w - definition, origin, false, int(variables_.size()) - 1});
    return w;
  }
  void equation(const ex& polynomial, const std::string& origin) {
    rows_.push_back({polynomial, origin});
  }
  void at_least_epsilon(const ex& polynomial, const std::string& origin) {
    rows_.push_back({polynomial - m_.epsilon, origin, true});
  }

  ir::QuadraticSystem reduce(const std::string& name, const std::string& description) const {
    ir::QuadraticSystem s = reduce_to_quadratic(name, description, variables_, rows_);
    compute_bounds(m_, s);
    return s;
  }

 private:
  ex add(ir::Variable v) {
    variables_.push_back(std::move(v));
    return variables_.back().symbol;
  }

  const ir::Mechanism& m_;
  std::vector<ir::Variable> variables_;
  std::vector<PolynomialRow> rows_;
};

/// The velocity of L's column j, "yB'".
const std::string& velocity(const ir::VelocityMatrix& L, int j) {
  return L.columns[j].name;
}
const std::string& velocity(const ir::Mechanism& m, int j) {
  return velocity(m.velocity, j);
}

/// "line 11" from a row's origin "line 11: yA^2 + xC^2 = L1^2".
std::string short_origin(const std::string& origin) {
  return origin.substr(0, origin.find(':'));
}

/// "yB" from "yB'": the name inside w(...).
std::string undashed(const std::string& velocity) {
  return velocity.substr(0, velocity.size() - 1);
}

/// The columns of a right-kernel set that one row alone settles, with their rows. A column
/// whose only entry over the rows left is a nonzero constant c reads c x_j + (the row's other
/// terms) = 0: whatever the other components are, x_j makes the row hold, and x_j = 0 where
/// they are all 0, so the set has x != 0 exactly where the other components are not all 0.
/// The column and its row drop out, repeatedly (a dropped row can leave another column with
/// one entry). Columns in `kept` (an epsilon condition is on them) stay. A spherical joint's
/// three rates, whose twists are constant about its centre, go this way (the 6-UPS platform's
/// forward set: 36 components to 18).
struct Settled {
  std::set<int> columns, rows;
};

Settled settled_columns(const GiNaC::matrix& L, const std::vector<int>& columns,
                        const std::vector<int>& kept) {
  Settled s;
  for (bool changed = true; changed;) {
    changed = false;
    for (const int j : columns) {
      if (s.columns.count(j) || std::find(kept.begin(), kept.end(), j) != kept.end()) continue;
      int entries = 0, last = -1;
      for (unsigned i = 0; i < L.rows(); ++i) {
        if (s.rows.count(int(i)) || L(i, j).is_zero()) continue;
        ++entries;
        last = int(i);
      }
      if (entries != 1 || !GiNaC::is_a<GiNaC::numeric>(L(last, j))) continue;
      s.columns.insert(j);
      s.rows.insert(last);
      changed = true;
    }
  }
  return s;
}

/// A right-kernel set: L_J x = 0 over the columns J, ||x||^2 = 1, and, when `nonzero` is not
/// empty, ||x restricted to nonzero||^2 >= epsilon. The columns that a row settles on its own
/// (settled_columns) are left out with their rows.
ir::QuadraticSystem right_kernel_set(const ir::Mechanism& m, const std::string& name,
                                     const std::string& description, const std::string& matrix,
                                     const std::vector<int>& all_columns,
                                     const std::vector<int>& nonzero, const std::string& norm) {
  SetBuilder b(m);
  const Settled settled = settled_columns(m.velocity.entries, all_columns, nonzero);
  std::vector<int> columns;
  for (const int j : all_columns)
    if (!settled.columns.count(j)) columns.push_back(j);
  std::map<int, ex> x;
  for (const int j : columns) x[j] = b.unit(velocity(m, j));
  for (unsigned i = 0; i < m.velocity.entries.rows(); ++i) {
    if (settled.rows.count(int(i))) continue;
    ex row = 0;
    for (const int j : columns) row += m.velocity.entries(i, j) * x[j];
    b.equation(row, "row " + std::to_string(i + 1) + " of " + matrix + " x = 0 (" +
                        short_origin(m.velocity.row_origins[i]) + ")");
  }
  std::vector<ex> all, some;
  for (const int j : columns) all.push_back(x[j]);
  for (const int j : nonzero) some.push_back(x[j]);
  b.equation(sum_of_squares(all) - 1, "||x||^2 = 1, x = (" + norm + ")");
  b.fix_sign(all, "the sign of x");
  if (!nonzero.empty()) {
    std::string names;
    for (const int j : nonzero) names += (names.empty() ? "" : ", ") + velocity(m, j);
    b.at_least_epsilon(sum_of_squares(some), "||(" + names + ")||^2 >= epsilon");
  }
  return b.reduce(name, description);
}

/// The row of column j's one entry over the components not `zeroed`, when that entry is a
/// constant: column j of L^T u is then c u_i. -1 otherwise; an entry that varies (with the
/// configuration or a parameter) may vanish, so it decides nothing.
int sole_constant_entry(const GiNaC::matrix& L, int j, const std::vector<bool>& zeroed) {
  int entries = 0, last = -1;
  for (unsigned i = 0; i < L.rows(); ++i) {
    if (zeroed[i] || L(i, j).is_zero()) continue;
    ++entries;
    last = int(i);
  }
  return entries == 1 && GiNaC::is_a<GiNaC::numeric>(L(last, j)) ? last : -1;
}

/// The components of u that the columns `zero` of L^T u = 0 force to 0: those of a column
/// c u_i (sole_constant_entry), repeated, since each such u_i leaves other columns with fewer
/// entries. None when all would go: then u would have no component.
std::vector<bool> forced_zero(const GiNaC::matrix& L, const std::vector<int>& zero) {
  std::vector<bool> zeroed(L.rows(), false);
  for (bool changed = true; changed;) {
    changed = false;
    for (const int j : zero) {
      const int i = sole_constant_entry(L, j, zeroed);
      if (i < 0) continue;
      zeroed[i] = true;
      changed = true;
    }
  }
  if (std::find(zeroed.begin(), zeroed.end(), false) == zeroed.end())
    return std::vector<bool>(L.rows(), false);
  return zeroed;
}

/// A left-kernel set: column j of L^T u is 0 for j in `zero` and defines w_j for j in
/// `nonzero`, ||u||^2 = 1, and, when `nonzero` is not empty, ||w||^2 >= epsilon.
///
/// Two reductions keep the LPs small (each column costs every pivot of the simplex): a
/// component that a column forces to 0 (forced_zero) is left out, with its squares, products
/// and cuts (planar_2dof's II: u5 = u6 = 0, from the columns x' and y'); and a w_j that is a
/// constant times one component (IO's w(x) = u5) is that expression, not a variable of its
/// own with a square of its own.
ir::QuadraticSystem left_kernel_set(SetBuilder b, const ir::VelocityMatrix& velocities,
                                    const std::string& name, const std::string& description,
                                    const std::string& rhs, const std::vector<int>& zero,
                                    const std::vector<int>& nonzero) {
  const GiNaC::matrix& L = velocities.entries;
  const std::vector<bool> zeroed = forced_zero(L, zero);
  std::vector<ex> u(L.rows(), 0), components;
  for (unsigned i = 0; i < L.rows(); ++i) {
    if (zeroed[i]) continue;
    u[i] = b.unit("u" + std::to_string(i + 1));
    components.push_back(u[i]);
  }
  auto column = [&](int j) {
    ex c = 0;
    for (std::size_t i = 0; i < u.size(); ++i) c += L(i, j) * u[i];
    return c;
  };
  for (const int j : zero) {
    const ex c = column(j);
    if (!c.is_zero()) b.equation(c, "column " + velocity(velocities, j) + " of L^T u = " + rhs);
  }
  std::vector<ex> w;
  for (const int j : nonzero) {
    const ex c = column(j);
    if (sole_constant_entry(L, j, zeroed) >= 0) {  // c u_i: no variable of its own
      w.push_back(c);
      continue;
    }
    const std::string q = undashed(velocity(velocities, j));
    w.push_back(b.defined("w(" + q + ")", c,
                          "w(" + q + ") = column " + velocity(velocities, j) + " of L^T u"));
  }
  b.equation(sum_of_squares(components) - 1, "||u||^2 = 1");
  b.fix_sign(components, "the sign of u");
  if (!w.empty()) b.at_least_epsilon(sum_of_squares(w), "||w||^2 >= epsilon");
  return b.reduce(name, description);
}

ir::QuadraticSystem left_kernel_set(const ir::Mechanism& m, const std::string& name,
                                    const std::string& description, const std::string& rhs,
                                    const std::vector<int>& zero, const std::vector<int>& nonzero) {
  return left_kernel_set(SetBuilder(m), m.velocity, name, description, rhs, zero, nonzero);
}

/// The set `workspace`: the configurations where the outputs cannot move in some direction with
/// every other freedom free to move within its limits. Each limit g >= 0 becomes g = s^2 with a
/// slack s and the velocity row rate * (its freedom's velocity) - 2 s s' = 0, with s' as one
/// more non-output column; then this is IO of the extended L: u^T L = (w_o, 0, 0, 0). Away from
/// a limit (s != 0) the slack's column forces u's component of that row to 0, and the freedom
/// moves freely; at it (s = 0) the row locks the freedom to first order (rate != 0 there), so
/// the set holds the boundaries of the workspace inside the limits and on each face of them.
ir::QuadraticSystem workspace_set(const ir::Mechanism& m) {
  SetBuilder b(m);
  ir::VelocityMatrix L = m.velocity;
  const unsigned rows = L.entries.rows(), columns = L.entries.cols();
  const unsigned limits = unsigned(m.limits.size());
  GiNaC::matrix extended(rows + limits, columns + limits);
  for (unsigned i = 0; i < rows; ++i)
    for (unsigned j = 0; j < columns; ++j) extended(i, j) = L.entries(i, j);
  for (unsigned k = 0; k < limits; ++k) {
    const ir::JointLimit& limit = m.limits[k];
    const ex s = b.slack(limit.name + ".s");
    b.equation(limit.polynomial - GiNaC::pow(s, 2),
               short_origin(limit.origin) + ": the limit of " + limit.name + " as g = s^2");
    extended(rows + k, unsigned(limit.column)) = limit.rate;
    extended(rows + k, columns + k) = -2 * s;
    L.columns.push_back({limit.name + ".s'"});
    L.row_origins.push_back(short_origin(limit.origin) + ": the rate of the limit of " +
                            limit.name);
  }
  L.entries = extended;
  // A fixed output's column is in neither group: its rate is held at 0 (VelocityColumn::fixed).
  std::vector<int> zero, outputs;
  for (int j = 0; j < int(L.columns.size()); ++j) {
    if (j >= L.output_count) {
      zero.push_back(j);
    } else if (!L.columns[j].fixed) {
      outputs.push_back(j);
    }
  }
  return left_kernel_set(
      b, L, "workspace",
      "workspace boundary: the outputs cannot move in some direction, joint limits included: "
      "L^T u = (w_o, 0, 0, 0) over L with a row g' - 2 s s' = 0 per limit g = s^2",
      "(w_o, 0, 0, 0)", zero, outputs);
}

/// `singular M`: M x = 0, ||x||^2 = 1, the configurations where M is rank deficient. The
/// kernel vector's components are "M.x1", "M.x2", ...
ir::QuadraticSystem rank_deficiency_set(const ir::Mechanism& m, const ir::SingularMatrix& M) {
  SetBuilder b(m);
  std::vector<ex> x;
  for (unsigned j = 0; j < M.entries.cols(); ++j)
    x.push_back(b.unit(M.name + ".x" + std::to_string(j + 1)));
  for (unsigned i = 0; i < M.entries.rows(); ++i) {
    ex row = 0;
    for (unsigned j = 0; j < M.entries.cols(); ++j) row += M.entries(i, j) * x[j];
    b.equation(row, "row " + std::to_string(i + 1) + " of " + M.name + " x = 0 (" + M.origin + ")");
  }
  b.equation(sum_of_squares(x) - 1, "||x||^2 = 1");
  b.fix_sign(x, "the sign of x");
  return b.reduce(
      M.name, M.name + " is rank deficient: " + M.name + " x = 0, ||x|| = 1 (" + M.origin + ")");
}

Interval primary_bounds(const ir::Mechanism& m, const ir::Variable& v) {
  if (has_own_bounds(v.kind)) return {v.lo, v.hi};
  const ir::Quantity& q = m.quantities[v.quantity];
  const Interval range{m.at_defaults(q.lo), m.at_defaults(q.hi)};
  if (v.kind == VariableKind::cosine) return cos_enclosure(range);
  if (v.kind == VariableKind::sine) return sin_enclosure(range);
  return range;
}

/// A reduced leg's own singularity (ir::LegSingularity) as a system of its own: the C-space
/// with the leg's polynomials g = 0, its U's gimbal lock u x d = 0.
ir::QuadraticSystem leg_singularity_set(const ir::Mechanism& m, std::size_t k) {
  const ir::LegSingularity& leg = m.leg_singularities[k];
  SetBuilder b(m);
  for (std::size_t a = 0; a < leg.polynomials.size(); ++a)
    b.equation(leg.polynomials[a],
               leg.origin + ": g" + std::to_string(a + 1) + " = 0 of u x d = 0");
  return b.reduce("lock" + std::to_string(k + 1),
                  "gimbal lock of " + leg.name + " (" + short_origin(leg.origin) +
                      "): u x d = 0, part of forward, inverse, RPM, II and IO");
}

/// The rate of each configuration variable along a motion of a serial arm that keeps its
/// outputs still, the inputs moving at `x` (their columns' units): cos q' = -sin q q', sin q' =
/// cos q q', an output coordinate's 0. Empty when some variable's rate is not known so (a
/// quantity without a column of its own, as the link frames of `singc --frames variables`).
std::vector<ex> rates_keeping_outputs(const ir::Mechanism& m, const std::map<int, ex>& x) {
  std::vector<ex> rates;
  for (const ir::Variable& v : m.configuration) {
    int column = -1;
    for (int j = 0; j < int(m.velocity.columns.size()); ++j)
      if (m.velocity.columns[j].quantity == v.quantity) column = j;
    if (column < 0) return {};
    if (column < m.velocity.output_count) {
      rates.push_back(0);
      continue;
    }
    if (v.kind == VariableKind::coordinate || !x.count(column)) return {};
    const VariableKind other =
        v.kind == VariableKind::cosine ? VariableKind::sine : VariableKind::cosine;
    ex partner = 0;
    for (const ir::Variable& w : m.configuration)
      if (w.quantity == v.quantity && w.kind == other) partner = w.symbol;
    rates.push_back((v.kind == VariableKind::cosine ? -partner : partner) * x.at(column));
  }
  return rates;
}

/// Whether m is a positioning arm of three revolute joints: three angle inputs, three
/// coordinate outputs (a point's position), no passive columns, a row per output.
bool is_3r_positioning_arm(const ir::Mechanism& m) {
  const ir::VelocityMatrix& L = m.velocity;
  if (L.output_count != 3 || L.input_count != 3 || L.columns.size() != 6 || L.entries.rows() != 3)
    return false;
  for (int j = 0; j < 6; ++j) {
    const int q = L.columns[j].quantity;
    if (q < 0 || L.columns[j].fixed) return false;
    const QuantityKind wanted = j < 3 ? QuantityKind::coordinate : QuantityKind::angle;
    if (m.quantities[q].kind != wanted) return false;
  }
  return true;
}

/// The input column of a serial arm's first joint: the one whose entries depend on no angle,
/// since that joint's axis is fixed in the base (its column is the axis times the output
/// point's offset). -1 when no column is so.
int fixed_axis_column(const ir::Mechanism& m) {
  const GiNaC::matrix& L = m.velocity.entries;
  for (int j = m.velocity.output_count; j < int(L.cols()); ++j) {
    bool constant_axis = true;
    for (unsigned i = 0; i < L.rows() && constant_axis; ++i)
      for (const ir::Variable& v : m.configuration)
        if (v.kind != VariableKind::coordinate && L(i, unsigned(j)).has(v.symbol))
          constant_axis = false;
    if (constant_axis) return j;
  }
  return -1;
}

/// Whether the angle quantity q's range is a constant holding 0.
bool range_holds_zero(const ir::Mechanism& m, int q) {
  const ir::Quantity& angle = m.quantities[q];
  if (m.depends_on_configuration(angle.lo) || !GiNaC::is_a<GiNaC::numeric>(angle.lo.evalf()) ||
      !GiNaC::is_a<GiNaC::numeric>(angle.hi.evalf()))
    return false;
  return m.at_defaults(angle.lo) <= 0 && m.at_defaults(angle.hi) >= 0;
}

/// The set `cusp` of a 3R positioning arm: the configurations where the kernel x of the arm's
/// Jacobian (L_O x = 0, the inverse set) is tangent to the inverse set, where several inverse
/// kinematic solutions meet (a cusp point of the workspace: three of them, Salunkhe et al.
/// 2022). With u the left kernel (u^T L_O = 0), the tangency is u^T (d/dt L_O) x = 0 along the
/// motion x, which keeps the outputs still; d_i = row i of (d/dt L_O) x is a variable of its
/// own, so that the row u.d is three products.
///
/// Turning the first joint turns the whole set about its axis, so its kernel direction alone
/// is always tangent to the set: there the tip is on that axis, and no cusp. The rates of the
/// other joints have ||.||^2 >= epsilon, and the first joint is held at 0 (when its range is a
/// constant holding 0): every cusp configuration is one of these turned about the axis, and the
/// search is over a plane instead of a solid (Wenger's 3R at sigma 0.1, beside another build:
/// 120 s for a hundredth of the search with the joint free, 2.5 s for all of it held). Not
/// built (nullopt) for other mechanisms, nor for an arm without a column of fixed axis.
std::optional<ir::QuadraticSystem> cusp_set(const ir::Mechanism& m) {
  if (!is_3r_positioning_arm(m)) return std::nullopt;
  const GiNaC::matrix& L = m.velocity.entries;
  // Without the first joint's column (an arm written as equations: every column of dPhi/dq
  // has angles), the tip on its axis could not be left out, and the set would hold all of it.
  const int first = fixed_axis_column(m);
  if (first < 0) return std::nullopt;
  SetBuilder b(m);
  std::map<int, ex> x;
  std::vector<ex> xs, us, others;
  for (int j = 3; j < 6; ++j) {
    xs.push_back(x[j] = b.unit(velocity(m, j)));
    if (j != first) others.push_back(x[j]);
  }
  const std::vector<ex> rates = rates_keeping_outputs(m, x);
  if (rates.empty()) return std::nullopt;
  // The first joint held at 0 is put into the rows below (cos 1, sin 0), which leaves out its
  // products, and is two rows of its own for the C-space's.
  GiNaC::exmap held;
  std::string description =
      "cusp points: L_O x = 0, u^T L_O = 0, ||x|| = ||u|| = 1, u^T (d/dt L_O) x = 0 (several "
      "inverse kinematic solutions meet)";
  const std::string joint = undashed(velocity(m, first));
  b.at_least_epsilon(sum_of_squares(others), "||x without " + velocity(m, first) +
                                                 "||^2 >= epsilon: not " + joint +
                                                 " alone, which turns the tip about its axis");
  description += ", ||x without " + velocity(m, first) + "||^2 >= epsilon";
  const int q = m.velocity.columns[first].quantity;
  if (range_holds_zero(m, q)) {
    for (const ir::Variable& v : m.configuration) {
      if (v.quantity != q) continue;
      held[v.symbol] = v.kind == VariableKind::cosine ? 1 : 0;
      b.equation(v.symbol - held[v.symbol],
                 joint + " = 0: the set turns about " + joint + "'s fixed axis");
    }
    description += ", " + joint + " = 0 (the others are these turned about its axis)";
  }
  for (unsigned i = 0; i < 3; ++i) us.push_back(b.unit("u" + std::to_string(i + 1)));
  for (unsigned i = 0; i < 3; ++i) {
    ex row = 0;
    for (int j = 3; j < 6; ++j) row += L(i, j) * x[j];
    b.equation(row.subs(held), "row " + std::to_string(i + 1) + " of L_O x = 0 (" +
                                   short_origin(m.velocity.row_origins[i]) + ")");
  }
  b.equation(sum_of_squares(xs) - 1, "||x||^2 = 1, x = (w_i)");
  b.fix_sign(xs, "the sign of x");
  for (int j = 3; j < 6; ++j) {
    ex column = 0;
    for (unsigned i = 0; i < 3; ++i) column += L(i, j) * us[i];
    b.equation(column.subs(held), "column " + velocity(m, j) + " of u^T L_O = 0");
  }
  b.equation(sum_of_squares(us) - 1, "||u||^2 = 1");
  b.fix_sign(us, "the sign of u");
  ex tangency = 0;
  for (unsigned i = 0; i < 3; ++i) {
    ex moved = 0;  // row i of (d/dt L_O) x
    for (int j = 3; j < 6; ++j) {
      ex rate = 0;
      for (std::size_t v = 0; v < m.configuration.size(); ++v)
        rate += L(i, j).diff(m.configuration[v].symbol) * rates[v];
      moved += rate * x[j];
    }
    const std::string name = "d" + std::to_string(i + 1);
    tangency += us[i] * b.defined(name, moved.subs(held).expand(),
                                  name + " = row " + std::to_string(i + 1) +
                                      " of (d/dt L_O) x, the outputs still");
  }
  b.equation(tangency, "u^T (d/dt L_O) x = 0: x is tangent to the inverse set");
  return b.reduce("cusp", description);
}

/// The sets of method.md section 2, over L's column groups, in the order the solver lists them.
/// A reduced leg's own singularities (its U's gimbal lock) are in forward, inverse, RPM, II and
/// IO, as in the full form (method.md section 9): there the lock's rate has a zero column, and
/// the leg cannot move its far end across the plane of its U's axes. Each is a system of its
/// own ("lock1", ...), an alternative of those five sets: the set is the union of its system's
/// solutions and theirs. Written into the sets' systems instead, as a unit s per lock with the
/// row s |g|^2 = 0 in the kernel's norm, the locks' units were in every LP of the set: the
/// Stewart-Gough slice's forward set at sigma 0.5 took 36 s against 7.8 s without them.
void add_velocity_sets(const ir::Mechanism& m, std::vector<ir::QuadraticSystem>& systems) {
  const ColumnGroups g = column_groups(m.velocity);
  const std::vector<int> op = joined(g.output, g.passive), ip = joined(g.input, g.passive);
  std::vector<std::string> locks;
  for (std::size_t k = 0; k < m.leg_singularities.size(); ++k)
    locks.push_back("lock" + std::to_string(k + 1));
  const auto with_locks = [&locks](ir::QuadraticSystem s) {
    s.alternatives = locks;
    return s;
  };
  systems.push_back(with_locks(
      right_kernel_set(m, "forward", "forward singularities: L_I x = 0, ||x|| = 1, x = (w_o, w_p)",
                       "L_I", op, {}, "w_o, w_p")));
  systems.push_back(with_locks(
      right_kernel_set(m, "inverse", "inverse singularities: L_O x = 0, ||x|| = 1, x = (w_i, w_p)",
                       "L_O", ip, {}, "w_i, w_p")));
  systems.push_back(right_kernel_set(
      m, "RI", "redundant input: L_O (w_i, w_p) = 0, ||(w_i, w_p)|| = 1, ||w_i||^2 >= epsilon",
      "L_O", ip, g.input, "w_i, w_p"));
  systems.push_back(right_kernel_set(
      m, "RO", "redundant output: L_I (w_o, w_p) = 0, ||(w_o, w_p)|| = 1, ||w_o||^2 >= epsilon",
      "L_I", op, g.output, "w_o, w_p"));
  systems.push_back(with_locks(left_kernel_set(
      m, "II", "impossible input: L^T u = (0, w_i, 0), ||u|| = 1, ||w_i||^2 >= epsilon",
      "(0, w_i, 0)", op, g.input)));
  systems.push_back(with_locks(left_kernel_set(
      m, "IO", "impossible output: L^T u = (w_o, 0, 0), ||u|| = 1, ||w_o||^2 >= epsilon",
      "(w_o, 0, 0)", ip, g.output)));
  systems.push_back(
      with_locks(right_kernel_set(m, "RPM", "redundant passive motion: L_P w_p = 0, ||w_p|| = 1",
                                  "L_P", g.passive, {}, "w_p")));
  systems.push_back(left_kernel_set(m, "IIM",
                                    "increased instantaneous mobility: L^T u = 0, ||u|| = 1", "0",
                                    joined(op, g.input), {}));
  for (std::size_t k = 0; k < m.leg_singularities.size(); ++k)
    systems.push_back(leg_singularity_set(m, k));
  if (std::optional<ir::QuadraticSystem> cusp = cusp_set(m)) systems.push_back(std::move(*cusp));
}

}  // namespace

std::vector<ir::QuadraticSystem> build_systems(const ir::Mechanism& m) {
  // A file of `singular` matrices may have no constraints (then no cspace); a file without
  // inputs and outputs has no L, and none of the velocity sets; one with outputs and other
  // inputs than outputs has only `workspace` of them. Without limits, the workspace boundary
  // of a mechanism with the sets of method.md is its IO set, which the solver computes for
  // `workspace` (no kernels twice).
  const bool velocity = !m.velocity.columns.empty(), square = m.absent_sets.empty();
  std::vector<ir::QuadraticSystem> systems;
  if (velocity || !m.constraints.empty() || m.singular.empty())
    systems.push_back(
        SetBuilder(m).reduce("cspace", "the configuration space: every assembly of the mechanism"));
  if (velocity && square) add_velocity_sets(m, systems);
  const bool free_output =
      std::any_of(m.velocity.columns.begin(), m.velocity.columns.begin() + m.velocity.output_count,
                  [](const ir::VelocityColumn& c) { return !c.fixed; });
  if (velocity && free_output && (!square || !m.limits.empty()) && m.absent_workspace.empty())
    systems.push_back(workspace_set(m));
  for (const ir::SingularMatrix& M : m.singular) systems.push_back(rank_deficiency_set(m, M));
  return systems;
}

std::string absent_sets(const ir::Mechanism& m) {
  const std::string sets = "forward, inverse, RI, RO, II, IO, RPM, IIM and all";
  const std::string applies = "; what applies is cspace" +
                              std::string(m.velocity.output_count > 0 ? ", workspace" : "") +
                              (m.singular.empty() ? "" : " and the singular sets");
  const int inputs = m.velocity.input_count, outputs = m.velocity.output_count;
  if (outputs == 0)
    return "the file names no outputs, so there is no velocity equation: " + sets +
           " need inputs and outputs, workspace needs outputs" + applies;
  if (inputs == 0)
    return "the file names no inputs: " + sets + " need as many inputs as outputs" + applies;
  if (inputs != outputs)
    return "a redundant mechanism (" + std::to_string(inputs) + " inputs, " +
           std::to_string(outputs) + (outputs == 1 ? " output): " : " outputs): ") + sets +
           " need as many inputs as outputs (method.md section 2)" + applies;
  return "";
}

std::string aspect_boundary(const ir::Mechanism& m) {
  if (m.velocity.columns.empty() || !m.absent_sets.empty()) return "";
  const ir::VelocityMatrix& L = m.velocity;
  const bool passive = int(L.columns.size()) > L.output_count + L.input_count;
  return passive ? "forward" : "inverse";
}

std::string absent_workspace(const ir::Mechanism& m) {
  const ir::VelocityMatrix& L = m.velocity;
  const bool free_output = std::any_of(L.columns.begin(), L.columns.begin() + L.output_count,
                                       [](const ir::VelocityColumn& c) { return !c.fixed; });
  // A reduced leg's range of directions is no joint limit with a rate of its own, so the
  // workspace boundary on it is not known here: the full form has it.
  if (!free_output || m.inequalities.empty()) return "";
  return "a reduced leg's range of directions is no joint limit with a rate, so the boundary "
         "of the workspace on it is not known; singc --legs full keeps the legs' joints and has "
         "workspace";
}

void compute_bounds(const ir::Mechanism& mechanism, ir::QuadraticSystem& s) {
  std::vector<Interval> box(s.variables.size(), Interval::entire());
  for (std::size_t i = 0; i < s.variables.size(); ++i)
    if (is_primary(s.variables[i].kind)) box[i] = primary_bounds(mechanism, s.variables[i]);
  GiNaC::exmap defaults;
  for (const auto& p : mechanism.parameters) defaults[p.symbol] = p.default_value;
  // Definitions may chain (a square of a defined variable of products), so iterate; each pass
  // settles at least one more level, and the chains are short.
  for (int pass = 0; pass < 8; ++pass) {
    for (const Square& d : s.squares) box[d.y] = sqr(box[d.x]);
    for (const Product& d : s.products) box[d.z] = box[d.x] * box[d.y];
    for (std::size_t i = 0; i < s.variables.size(); ++i) {
      if (s.variables[i].kind != VariableKind::defined) continue;
      const ir::LinearRow& row = s.equations[s.variables[i].row];
      Interval rest = GiNaC::ex_to<GiNaC::numeric>(row.rhs.subs(defaults).evalf()).to_double();
      double own = 1.0;
      for (const auto& t : row.terms) {
        const double c =
            GiNaC::ex_to<GiNaC::numeric>(t.coefficient.subs(defaults).evalf()).to_double();
        if (t.variable == int(i)) {
          own = c;
        } else {
          rest -= Interval(c) * box[t.variable];
        }
      }
      box[i] = rest * Interval(1.0 / own);
    }
  }
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    s.variables[i].lo = box[i].lo;
    s.variables[i].hi = box[i].hi;
  }
}

}  // namespace singc
