// Differentiation is symbolic (GiNaC), on the constraints already written in the cosine and
// sine variables, so every entry of L stays a polynomial in the configuration variables.
#include "systems/velocity.hpp"

namespace singc {
namespace {

const GiNaC::realsymbol& variable_of(const ir::Mechanism& m, int quantity, VariableKind kind) {
  for (const auto& v : m.configuration)
    if (v.quantity == quantity && v.kind == kind) return v.symbol;
  throw std::logic_error("internal error: no variable for quantity " + std::to_string(quantity));
}

/// d(phi)/dt for the quantity's time derivative, up to the factor q'.
GiNaC::ex column_entry(const ir::Mechanism& m, const GiNaC::ex& phi, int quantity) {
  if (m.quantities[quantity].kind == QuantityKind::coordinate)
    return phi.diff(variable_of(m, quantity, VariableKind::coordinate)).expand();
  const auto& c = variable_of(m, quantity, VariableKind::cosine);
  const auto& s = variable_of(m, quantity, VariableKind::sine);
  return (-s * phi.diff(c) + c * phi.diff(s)).expand();
}

}  // namespace

ir::VelocityMatrix derive_velocity_matrix(const ir::Mechanism& mechanism) {
  ir::VelocityMatrix L;
  for (const Role role : {Role::output, Role::input, Role::passive})
    for (std::size_t q = 0; q < mechanism.quantities.size(); ++q)
      if (mechanism.quantities[q].role == role)
        L.columns.push_back({mechanism.quantities[q].name + "'", int(q)});
  bool found_output = false;
  for (const auto& q : mechanism.quantities) {
    L.output_count += q.role == Role::output;
    L.input_count += q.role == Role::input;
    if (q.role == Role::output && !found_output) {
      L.first_output = q.role_location;
      found_output = true;
    }
  }
  L.entries = GiNaC::matrix(mechanism.constraints.size(), L.columns.size());
  for (std::size_t i = 0; i < mechanism.constraints.size(); ++i) {
    L.row_origins.push_back(mechanism.constraints[i].origin);
    for (std::size_t j = 0; j < L.columns.size(); ++j)
      L.entries(i, j) =
          column_entry(mechanism, mechanism.constraints[i].polynomial, L.columns[j].quantity);
  }
  return L;
}

}  // namespace singc
