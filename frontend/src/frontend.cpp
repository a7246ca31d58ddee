// The frontend driver: the passes in order, each from one printable stage to the next.
#include <singc/frontend.hpp>

#include <fstream>
#include <sstream>

#include "parser.hpp"
#include "resolve.hpp"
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

}  // namespace

ir::Mechanism compile_mechanism(std::string_view text, const std::string& file) {
  const ast::Mechanism syntax = parse(text, file);
  Resolved resolved = resolve(syntax);
  ir::Mechanism mechanism = std::move(resolved.mechanism);
  if (resolved.linkage) {
    linkage::derive(*resolved.linkage, mechanism);
    check_mobility(mechanism, *resolved.linkage);
  } else {
    mechanism.velocity = derive_velocity_matrix(mechanism);
  }
  mechanism.systems = build_systems(mechanism);
  return mechanism;
}

ir::Mechanism compile_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CompileError({path, 0, 0}, "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return compile_mechanism(text.str(), path);
}

}  // namespace singc
