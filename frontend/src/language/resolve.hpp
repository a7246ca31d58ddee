// Pass 2: names and meaning. For links and joints, names become indices and numbers
// expressions in the parameters; the linkage pass derives the equations. Declarations become
// parameters, quantities and configuration variables; each constraint becomes a polynomial in the
// configuration variables, with cosines and sines of angle sums expanded. Everything that is not
// polynomial is an error here.
#pragma once

#include <optional>

#include "language/ast.hpp"
#include "linkage/linkage.hpp"
#include "singc/ir.hpp"

namespace singc {

struct Resolved {
  ir::Mechanism mechanism;                  // name, file and parameters always
  std::optional<linkage::Linkage> linkage;  // for links and joints
};

/// For equations, fills name, file, parameters, quantities, configuration and constraints;
/// for links and joints, name, file and parameters, and the linkage with its names resolved.
Resolved resolve(const ast::Mechanism& mechanism);

}  // namespace singc
