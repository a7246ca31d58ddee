// What both linkage passes share: the dispatch between them, and the bookkeeping of the
// quantities and configuration variables they declare.
#include "linkage.hpp"

namespace singc::linkage {

Derivation derive(const Linkage& linkage, ir::Mechanism& mechanism, const SpatialOptions& options) {
  return linkage.spatial ? derive_spatial(linkage, mechanism, options)
                         : derive_planar(linkage, mechanism);
}

int rate_count(JointKind kind) {
  switch (kind) {
    case JointKind::revolute:
    case JointKind::prismatic:
      return 1;
    case JointKind::cylindrical:
    case JointKind::universal:
      return 2;
    case JointKind::spherical:
      return 3;
    case JointKind::free:
      return 6;
    case JointKind::fixed:
      break;
  }
  return 0;
}

int add_quantity(ir::Mechanism& m, const std::string& name, QuantityKind kind, const GiNaC::ex& lo,
                 const GiNaC::ex& hi, const SourceLocation& at) {
  const int q = int(m.quantities.size());
  m.quantities.push_back({name, kind, Role::passive, lo, hi, at, {}});
  return q;
}

GiNaC::ex add_variable(ir::Mechanism& m, const std::string& name, VariableKind kind, int quantity) {
  m.configuration.push_back({name, kind, quantity, GiNaC::realsymbol(name)});
  return m.configuration.back().symbol;
}

void assign_roles(const Linkage& l, ir::Mechanism& m,
                  const std::function<std::vector<int>(const Velocity&)>& quantities_of) {
  using Roles = std::pair<const std::vector<Velocity>*, Role>;
  for (const auto& [list, role] : {Roles{&l.inputs, Role::input}, Roles{&l.outputs, Role::output}})
    for (const Velocity& v : *list)
      for (const int q : quantities_of(v)) {
        m.quantities[q].role = role;
        m.quantities[q].role_location = v.location;
      }
}

}  // namespace singc::linkage
