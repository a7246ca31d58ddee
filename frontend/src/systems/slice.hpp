// Slices: quantities fixed at compile time (`singc --fix NAME=V`), eliminated from every
// system so that the solver searches only the free ones.
#pragma once

#include <singc/frontend.hpp>
#include <singc/ir.hpp>

#include <map>

namespace singc {

using SliceSymbols = std::map<std::string, GiNaC::realsymbol>;

/// Fixes each named quantity at its value: it becomes a parameter of the same name with that
/// default (so the solver's --param moves the slice), and its configuration variables are
/// replaced by the value in Phi, in L and in the singular matrices. Its column stays in L, so
/// each set is the slice of the mechanism's set, not the set of a mechanism with that joint
/// locked. Throws FixError for an unknown name, a name fixed twice, a value outside the
/// quantity's range, a coordinate in degrees, or a constraint or mechanism left without
/// variables.
/// `symbols` names the parameter symbol each fixed quantity becomes (slice_symbols()), so that
/// a pass before this one may already have written expressions in it.
void fix_quantities(ir::Mechanism& mechanism, const std::vector<Fix>& fixes,
                    const SliceSymbols& symbols);

/// One parameter symbol per fixed quantity, by name.
SliceSymbols slice_symbols(const std::vector<Fix>& fixes);

}  // namespace singc
