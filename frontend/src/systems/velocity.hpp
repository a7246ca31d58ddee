// Pass 3: the velocity matrix L = dPhi/dq of method.md section 1, columns grouped
// output | input | passive. An angle's column is -sin * dPhi/dcos + cos * dPhi/dsin.
#pragma once

#include "singc/ir.hpp"

namespace singc {

/// Computes L from mechanism.constraints and the quantities' roles.
ir::VelocityMatrix derive_velocity_matrix(const ir::Mechanism& mechanism);

}  // namespace singc
