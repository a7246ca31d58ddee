// The frontend driver: the passes in order, each from one printable stage to the next.
#include <singc/frontend.hpp>

#include <fstream>
#include <sstream>

#include "parser.hpp"
#include "resolve.hpp"
#include "systems.hpp"
#include "velocity.hpp"

namespace singc {

ir::Mechanism compile_mechanism(std::string_view text, const std::string& file) {
  const ast::Mechanism syntax = parse(text, file);
  ir::Mechanism mechanism = resolve(syntax);
  mechanism.velocity = derive_velocity_matrix(mechanism);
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
