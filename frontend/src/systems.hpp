// Pass 5: the systems the solver can compute, one per set of method.md section 2, each
// reduced to quadratic form. The configuration space is the first; the singularity sets
// build on the same configuration variables and velocity matrix.
#pragma once

#include "singc/ir.hpp"

namespace singc {

/// The C-space system: Phi(q) = 0 and cos^2 + sin^2 = 1 for every angle.
ir::QuadraticSystem configuration_space(const ir::Mechanism& mechanism);

/// Initial bounds of every variable at the parameters' default values: ranges for coordinates,
/// enclosures of cos/sin over the angle ranges, interval evaluation for the auxiliaries.
void compute_bounds(const ir::Mechanism& mechanism, ir::QuadraticSystem& system);

}  // namespace singc
