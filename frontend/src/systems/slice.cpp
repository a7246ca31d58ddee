// A compile-time slice replaces the fixed quantities' variables by parameters after L is
// derived, so the velocity columns of the fixed quantities survive: the forward set of a slice
// is where the whole mechanism is forward singular, at those values.
#include "systems/slice.hpp"

#include <algorithm>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

namespace singc {
namespace {

using GiNaC::ex;

int quantity_index(const ir::Mechanism& m, const std::string& name) {
  for (std::size_t q = 0; q < m.quantities.size(); ++q)
    if (m.quantities[q].name == name) return int(q);
  std::string names;
  for (const auto& q : m.quantities) names += (names.empty() ? "" : ", ") + q.name;
  // A leg reduced to its length has no U or S angles.
  const bool reduced = std::any_of(m.legs.begin(), m.legs.end(),
                                   [](const ir::LegReading& leg) { return leg.reduced; });
  throw FixError("--fix " + name + ": the mechanism has no coordinate or angle '" + name +
                 "' (it has " + names + ")" +
                 (reduced ? "; its legs are reduced to their lengths, without their U and S "
                            "angles: singc --legs full keeps them"
                          : ""));
}

/// Whether the fixed value is in the quantity's range; an angle's modulo 2 pi.
void check_in_range(const ir::Mechanism& m, const ir::Quantity& q, const Fix& f) {
  const double lo = m.at_defaults(q.lo), hi = m.at_defaults(q.hi);
  double value = f.value;
  if (q.kind == QuantityKind::angle) {
    if (hi - lo >= 2 * std::numbers::pi) return;
    value = lo + std::fmod(std::fmod(value - lo, 2 * std::numbers::pi) + 2 * std::numbers::pi,
                           2 * std::numbers::pi);
  } else if (f.degrees) {
    throw FixError("--fix " + q.name + ": '" + q.name +
                   "' is a coordinate; only angles take a deg suffix");
  }
  // Rounding of the degrees' conversion or of the modulo must not refuse a range's end.
  const double slack = 1e-12 * (1 + std::abs(lo) + std::abs(hi));
  if (value >= lo - slack && value <= hi + slack) return;
  std::ostringstream s;
  s << "--fix " << q.name << "=" << f.value << ": outside its range [" << lo << ", " << hi << "]"
    << (q.kind == QuantityKind::angle ? " (radians)" : "");
  throw FixError(s.str());
}

/// The fixed quantity's variables in terms of its new parameter P: P itself, or cos P, sin P.
void add_substitutions(const ir::Mechanism& m, int q, const GiNaC::realsymbol& P,
                       GiNaC::exmap& subs) {
  for (const auto& v : m.configuration) {
    if (v.quantity != q) continue;
    subs[v.symbol] = v.kind == VariableKind::cosine ? GiNaC::cos(P)
                     : v.kind == VariableKind::sine ? GiNaC::sin(P)
                                                    : ex(P);
  }
}

/// Drops the fixed quantities and their variables, renumbering the quantity indices left.
void remove_quantities(ir::Mechanism& m, const std::set<int>& fixed) {
  std::map<int, int> renumbered;
  std::vector<ir::Quantity> kept;
  for (std::size_t q = 0; q < m.quantities.size(); ++q) {
    if (fixed.count(int(q))) continue;
    renumbered[int(q)] = int(kept.size());
    kept.push_back(m.quantities[q]);
  }
  m.quantities = std::move(kept);
  std::vector<ir::Variable> configuration;
  for (auto v : m.configuration) {
    if (fixed.count(v.quantity)) continue;
    v.quantity = renumbered.at(v.quantity);
    configuration.push_back(std::move(v));
  }
  m.configuration = std::move(configuration);
  for (auto& column : m.velocity.columns) {
    column.fixed = column.fixed || fixed.count(column.quantity) > 0;
    column.quantity =
        column.quantity < 0 || fixed.count(column.quantity) ? -1 : renumbered.at(column.quantity);
  }
}

/// The conditions g >= 0 (their polynomials already fixed) that still have a configuration
/// variable. One that the fixes leave without any is a condition on them alone: met at the
/// fixed values (else refused, `refusal` saying why) and then dropped, since it constrains
/// nothing.
template <class Condition, class Refusal>
std::vector<Condition> conditions_left(const ir::Mechanism& m, std::vector<Condition> conditions,
                                       Refusal refusal) {
  std::vector<Condition> kept;
  for (auto& c : conditions) {
    if (m.depends_on_configuration(c.polynomial)) {
      kept.push_back(std::move(c));
    } else if (m.at_defaults(c.polynomial) < -1e-12) {
      throw FixError(refusal(c));
    }
  }
  return kept;
}

void fix_limits(ir::Mechanism& m, const GiNaC::exmap& subs) {
  for (auto& limit : m.limits) {
    limit.polynomial = limit.polynomial.subs(subs).expand();
    limit.rate = limit.rate.subs(subs).expand();
  }
  m.limits = conditions_left(m, std::move(m.limits), [](const ir::JointLimit& limit) {
    return "--fix puts joint " + limit.name + " outside its limits (" + limit.origin + ")";
  });
}

/// A reduced leg's inequalities, like the limits, and its singularities.
void fix_legs(ir::Mechanism& m, const GiNaC::exmap& subs) {
  for (auto& c : m.inequalities) c.polynomial = c.polynomial.subs(subs).expand();
  m.inequalities = conditions_left(m, std::move(m.inequalities), [](const ir::Constraint& c) {
    return "--fix puts a leg outside its range of directions (" + c.origin + ")";
  });
  // A singularity's polynomials that become numbers still say where it is: a parameter of the
  // slice may move it (--param).
  for (auto& leg : m.leg_singularities)
    for (GiNaC::ex& g : leg.polynomials) g = g.subs(subs).expand();
}

}  // namespace

SliceSymbols slice_symbols(const std::vector<Fix>& fixes) {
  SliceSymbols out;
  for (const Fix& f : fixes) out.emplace(f.quantity, GiNaC::realsymbol(f.quantity));
  return out;
}

void fix_quantities(ir::Mechanism& m, const std::vector<Fix>& fixes, const SliceSymbols& symbols) {
  GiNaC::exmap subs;
  std::set<int> fixed;
  for (const Fix& f : fixes) {
    const int q = quantity_index(m, f.quantity);
    if (!fixed.insert(q).second) throw FixError("--fix " + f.quantity + " is given twice");
    check_in_range(m, m.quantities[q], f);
    const GiNaC::realsymbol& P = symbols.at(f.quantity);
    m.parameters.push_back({f.quantity, f.value, P, m.quantities[q].location});
    add_substitutions(m, q, P, subs);
  }
  for (auto& c : m.constraints) {
    c.polynomial = c.polynomial.subs(subs).expand();
    if (!m.depends_on_configuration(c.polynomial))
      throw FixError("--fix leaves no coordinate or angle in the constraint of " + c.origin);
  }
  fix_limits(m, subs);
  fix_legs(m, subs);
  if (!m.velocity.columns.empty())
    m.velocity.entries = GiNaC::ex_to<GiNaC::matrix>(m.velocity.entries.subs(subs).expand());
  for (auto& M : m.singular) M.entries = GiNaC::ex_to<GiNaC::matrix>(M.entries.subs(subs).expand());
  for (auto& link : m.drawing.links)
    for (auto& p : link.points)
      for (GiNaC::ex* e : {&p.x, &p.y, &p.z}) *e = e->subs(subs).expand();
  if (fixed.size() == m.quantities.size())
    throw FixError("--fix fixes every coordinate and angle: nothing is left to search");
  remove_quantities(m, fixed);
}

}  // namespace singc
