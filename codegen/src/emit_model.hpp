// The mechanism-specific half of a generated solver: NAME_model.hpp and NAME_model.cpp.
#pragma once

#include <string>

#include <singc/ir.hpp>

namespace singc {

/// The namespace that holds a mechanism's generated symbols, so that several mechanisms can
/// link into one program.
std::string model_namespace(const ir::Mechanism& mechanism);

std::string emit_model_header(const ir::Mechanism& mechanism);
std::string emit_model_source(const ir::Mechanism& mechanism);

}  // namespace singc
