// The rigorous dual bound of a shrink pass's LP: from any row multipliers, a lower bound on
// the LP's minimum that holds in spite of floating-point rounding. It is what makes a side
// narrower, so every bound the solver takes from an LP rests on it.
#pragma once

#include "lp/lp_rows.hpp"

#include <singc/box.hpp>

namespace singc::detail {

/// A lower bound on min(sign * x_k) over {x in box : lower <= A x <= upper} that holds for
/// any multipliers y = scale * duals (Neumaier and Shcherbina, 2004): with r = c - A^T y,
///   c.x = y.(A x) + r.x >= sum_i y_i (y_i > 0 ? lower_i : upper_i) + sum_j min(r_j [x_j]).
/// With k = -1 the objective is 0, and a bound > 0 proves the LP infeasible (Farkas).
/// Good multipliers make it tight; their errors only loosen it. A row whose selected side
/// is infinite counts as y_i = 0. -inf when a reduced cost meets an infinite side.
double rigorous_lower_bound(const LpRows& rows, const Box& box, int k, double sign,
                            const double* duals, double scale = 1.0);

}  // namespace singc::detail
