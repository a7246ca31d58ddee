// The frontend's public API: a .sym file in, the intermediate representation out, and the
// readable rendering of that IR that `singc --emit-equations` prints.
#pragma once

#include <string>
#include <string_view>

#include <singc/ir.hpp>

namespace singc {

/// Runs every frontend pass on the text of a .sym file: parse, resolve names, derive the
/// velocity matrix, build each set's system in quadratic form. Throws CompileError.
ir::Mechanism compile_mechanism(std::string_view text, const std::string& file);

/// Reads and compiles a file; an unreadable file is a CompileError at its line 0.
ir::Mechanism compile_file(const std::string& path);

/// The IR as text: variables with bounds and roles, L with its column groups, each system's
/// rows with the line they came from. Stable for the same input.
std::string print_equations(const ir::Mechanism& mechanism);

}  // namespace singc
