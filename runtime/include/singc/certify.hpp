// Certificates of solution boxes: a box holds one smooth, single-sheeted piece of its system's
// solution set when, with d of its variables taken as parameters (d = variables - residuals, the
// set's dimension), a parametric Krawczyk test proves that for every value of the parameters in
// the box the other variables have exactly one solution in the box, and every inequality of the
// system holds on the whole box.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>

#include <string>
#include <vector>

namespace singc {

struct Certificate {
  bool certified = false;
  /// The variables taken as parameters, in increasing order (none for isolated points).
  std::vector<int> parameters;
  /// Where the proof holds: the solution box with each other variable's side widened by a
  /// quarter of its width (a side far narrower than the box counted at a floor on the scale of
  /// its variable), or, when that fails, inflated from the Krawczyk image (a side whose image
  /// fits becomes that image widened by a tenth, one whose image spills the hull of both
  /// widened by a quarter), within the whole width around the side. It holds every solution of
  /// the solution box, though an unknown's side may end narrower than the box's. For every
  /// value of the parameters in their sides there is exactly one solution in the region, so
  /// the set inside the solution box is part of one smooth sheet, a graph over the parameters.
  /// (A tight hull of a piece of the set is swept from side to side by the parameters: without
  /// the room, Krawczyk's image could at best touch its sides.)
  Box region;
  /// Why the box is not certified (empty when it is): a Jacobian of deficient rank at its
  /// centre (a self-intersection, a bifurcation, a point where the set is not a manifold), the
  /// Krawczyk image not inside the box (the box too wide for the linearisation, or a side
  /// where the set leaves the box through a bound it may not cross), an inequality that may
  /// fail somewhere in the box.
  std::string reason;
};

/// The residuals' Jacobian at a point x (residual_count() x variables, row-major), from the
/// system's tables: a linear row's coefficients, y - x^2 gives (1, -2x), z - xy gives
/// (1, -y, -x).
std::vector<double> jacobian_at(const QuadraticSystem& system, const std::vector<double>& x);

/// Tries to certify `box` (a box of `system`, every side finite, as solve() reports them). It
/// works on the system with its squares substituted (each y = x^2 replaced by its definition
/// in the rows that use it): the variables are the others, the residuals the linear rows and
/// the products' rows. The parameters are the d columns that Gaussian elimination of its
/// Jacobian at the box's centre does not take as pivots (each product's row pivots on the
/// variable it defines, the linear rows by complete pivoting among the rest: a
/// well-conditioned basis, and primary parameters). With U the other variables and c their
/// centre, the Krawczyk image is
///   K = c - Y F(c, P) + (I - Y J_U(box)) (box_U - c),
/// over the region (Certificate::region), with F(c, P) the residuals' enclosure over the
/// parameter sides at u = c, J_U(box) the enclosure of their Jacobian over the whole region and
/// Y the inverse of the centre's J_U; enclosed in floating point with bounds of every rounding
/// error (midpoint-radius products). K strictly inside the region's unknown sides proves, for
/// every parameter value, exactly one solution of the other variables there (the mean value
/// form of F in u holds for each fixed p, and K is Krawczyk's operator for it), and so of the
/// system, whose squares follow.
Certificate certify(const QuadraticSystem& system, const Box& box);

/// Whether certify() proves a point of the set of `system` in `box` (a box of `system`, as
/// solve() reports a union's): a solution of `system` itself, or of one of its alternatives
/// over the box's configuration sides (QuadraticSystem::alternatives).
bool certified_in_set(const QuadraticSystem& system, const Box& box);

}  // namespace singc
