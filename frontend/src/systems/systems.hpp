// Pass 5: the systems the solver can compute, one per set of method.md section 2, each
// reduced to quadratic form: the configuration space, then forward, inverse, RI, RO, II, IO,
// RPM and IIM, then the workspace boundary, all over the same configuration variables (first,
// in the same order).
#pragma once

#include <string>
#include <vector>

#include "singc/ir.hpp"

namespace singc {

/// Every system of the mechanism, cspace first. The sets of method.md section 2 need as many
/// inputs as outputs; without them (m.absent_sets, from absent_sets(), set first) a mechanism
/// with outputs has `workspace` only.
std::vector<ir::QuadraticSystem> build_systems(const ir::Mechanism& mechanism);

/// Why the sets of method.md section 2 are not among the mechanism's systems, and what applies
/// instead; empty when they are.
std::string absent_sets(const ir::Mechanism& mechanism);

/// The set that bounds the aspects by default (see ir::Mechanism::aspect_boundary); empty when
/// the mechanism lacks the sets of method.md section 2.
std::string aspect_boundary(const ir::Mechanism& mechanism);

/// Why the set `workspace` is not built although the outputs move (see
/// ir::Mechanism::absent_workspace); empty when it is, or when IO is the workspace boundary.
std::string absent_workspace(const ir::Mechanism& mechanism);

/// Initial bounds of every variable at the parameters' default values: ranges for coordinates,
/// enclosures of cos/sin over the angle ranges, the fixed bounds of unit variables, interval
/// evaluation for squares, products and defined variables.
void compute_bounds(const ir::Mechanism& mechanism, ir::QuadraticSystem& system);

}  // namespace singc
