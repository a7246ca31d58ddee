// Pass 1: text to syntax tree. Checks only the grammar; names and degrees are checked later.
#pragma once

#include <string>
#include <string_view>

#include "language/ast.hpp"

namespace singc {

/// Parses a whole .sym file. Throws CompileError at the first syntax error.
ast::Mechanism parse(std::string_view text, const std::string& file);

}  // namespace singc
