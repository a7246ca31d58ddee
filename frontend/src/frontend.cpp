// The frontend driver: the passes in order, each from one printable stage to the next.
#include <singc/frontend.hpp>

#include <fstream>
#include <sstream>

#include "parser.hpp"
#include "resolve.hpp"
#include "slice.hpp"
#include "systems.hpp"
#include "velocity.hpp"

namespace singc {
namespace {

/// A linkage needs as many inputs as it has degrees of freedom.
void check_mobility(const ir::Mechanism& mechanism, const linkage::Linkage& linkage) {
  const int inputs = mechanism.velocity.input_count;
  const int mobility = linkage::mobility(mechanism);
  if (inputs == mobility) return;
  throw CompileError(linkage.inputs.front().location,
                     std::to_string(inputs) + (inputs == 1 ? " input" : " inputs") +
                         " but the mobility is " + std::to_string(mobility) +
                         " (the dimension of the kernel of L at an assembled configuration): "
                         "name one input per degree of freedom");
}

/// Whether the file names inputs and outputs; without them (a file of `singular` matrices)
/// there is no velocity equation.
bool has_roles(const ir::Mechanism& mechanism) {
  for (const auto& q : mechanism.quantities)
    if (q.role != Role::passive) return true;
  return false;
}

}  // namespace

ir::Mechanism compile_mechanism(std::string_view text, const std::string& file,
                                const std::vector<Fix>& fixes) {
  const ast::Mechanism syntax = parse(text, file);
  Resolved resolved = resolve(syntax);
  ir::Mechanism mechanism = std::move(resolved.mechanism);
  if (resolved.linkage) {
    linkage::derive(*resolved.linkage, mechanism);
    check_mobility(mechanism, *resolved.linkage);
  } else if (has_roles(mechanism)) {
    mechanism.velocity = derive_velocity_matrix(mechanism);
  }
  if (!fixes.empty()) fix_quantities(mechanism, fixes);
  mechanism.systems = build_systems(mechanism);
  return mechanism;
}

ir::Mechanism compile_file(const std::string& path, const std::vector<Fix>& fixes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CompileError({path, 0, 0}, "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return compile_mechanism(text.str(), path, fixes);
}

}  // namespace singc
