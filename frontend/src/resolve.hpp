// Pass 2: names and meaning. Declarations become parameters, quantities and configuration
// variables; each constraint becomes a polynomial in the configuration variables, with cosines
// and sines of angle sums expanded. Everything that is not polynomial is an error here.
#pragma once

#include "ast.hpp"
#include "singc/ir.hpp"

namespace singc {

/// Fills name, file, parameters, quantities, configuration and constraints of the result.
ir::Mechanism resolve(const ast::Mechanism& mechanism);

}  // namespace singc
