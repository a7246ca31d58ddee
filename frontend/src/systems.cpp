// Assembly of each set's polynomial rows from the mechanism, then the quadratic reduction and
// the bounds that --emit-equations shows (the solver recomputes them for its own parameters).
#include "systems.hpp"

#include <singc/angle.hpp>

#include "quadratic_form.hpp"

namespace singc {
namespace {

double at_defaults(const ir::Mechanism& m, const GiNaC::ex& e) {
  GiNaC::exmap defaults;
  for (const auto& p : m.parameters) defaults[p.symbol] = p.default_value;
  return GiNaC::ex_to<GiNaC::numeric>(e.subs(defaults).evalf()).to_double();
}

Interval primary_bounds(const ir::Mechanism& m, const ir::Variable& v) {
  if (v.kind == VariableKind::unit) return {-1.0, 1.0};
  const ir::Quantity& q = m.quantities[v.quantity];
  const Interval range{at_defaults(m, q.lo), at_defaults(m, q.hi)};
  if (v.kind == VariableKind::cosine) return cos_enclosure(range);
  if (v.kind == VariableKind::sine) return sin_enclosure(range);
  return range;
}

}  // namespace

ir::QuadraticSystem configuration_space(const ir::Mechanism& mechanism) {
  std::vector<PolynomialRow> rows;
  for (const auto& c : mechanism.constraints) rows.push_back({c.polynomial, c.origin});
  for (std::size_t q = 0; q < mechanism.quantities.size(); ++q) {
    const ir::Quantity& angle = mechanism.quantities[q];
    if (angle.kind != QuantityKind::angle) continue;
    GiNaC::ex circle = -1;
    for (const auto& v : mechanism.configuration)
      if (v.quantity == int(q)) circle += GiNaC::pow(v.symbol, 2);
    rows.push_back({circle, "line " + std::to_string(angle.location.line) + ": angle " +
                                angle.name + ": cos^2 + sin^2 = 1"});
  }
  ir::QuadraticSystem system =
      reduce_to_quadratic("cspace", "the configuration space: every assembly of the mechanism",
                          mechanism.configuration, rows);
  compute_bounds(mechanism, system);
  return system;
}

void compute_bounds(const ir::Mechanism& mechanism, ir::QuadraticSystem& system) {
  std::vector<Interval> box(system.variables.size());
  for (std::size_t i = 0; i < system.variables.size(); ++i)
    if (is_primary(system.variables[i].kind))
      box[i] = primary_bounds(mechanism, system.variables[i]);
  // Definitions were created after the variables they use, so one pass in order is enough;
  // interleave squares and products by the index of the variable they define.
  const std::size_t first_aux =
      system.variables.size() - system.squares.size() - system.products.size();
  std::vector<int> square_of(system.variables.size(), -1), product_of(system.variables.size(), -1);
  for (std::size_t k = 0; k < system.squares.size(); ++k) square_of[system.squares[k].y] = int(k);
  for (std::size_t k = 0; k < system.products.size(); ++k)
    product_of[system.products[k].z] = int(k);
  for (std::size_t i = first_aux; i < system.variables.size(); ++i) {
    if (square_of[i] >= 0) box[i] = sqr(box[system.squares[square_of[i]].x]);
    if (product_of[i] >= 0) {
      const Product& p = system.products[product_of[i]];
      box[i] = box[p.x] * box[p.y];
    }
  }
  for (std::size_t i = 0; i < system.variables.size(); ++i) {
    system.variables[i].lo = box[i].lo;
    system.variables[i].hi = box[i].hi;
  }
}

}  // namespace singc
