// Private to the runtime: the parts of a parametric Krawczyk operator, shared by certify()
// and by the LP-free refinement of certified boxes (refine.hpp).
#pragma once

#include <singc/box.hpp>
#include <singc/certify.hpp>
#include <singc/quadratic_system.hpp>

#include "certify/substituted_system.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace singc::detail {

/// A dense row-major matrix, small: the systems have tens of residuals.
struct Matrix {
  std::size_t rows = 0, cols = 0;
  std::vector<double> a;
  double& operator()(std::size_t i, std::size_t j) { return a[i * cols + j]; }
  double operator()(std::size_t i, std::size_t j) const { return a[i * cols + j]; }
};

/// The residuals' Jacobian over a box, entry (r, v) at r * variables + v; zero where a residual
/// does not have the variable.
std::vector<Interval> jacobian_over(const QuadraticSystem& s, const Box& box);

/// Whether every inequality a.x >= b holds at every point of the box.
bool inequalities_hold(const QuadraticSystem& s, const Box& box);

/// A split of the variables at a point, in the system with its squares substituted (`form`):
/// the unknowns, the m columns that Gaussian elimination of its Jacobian there takes as pivots
/// (each product's defined variable, then complete pivoting on the rest: a well-conditioned
/// basis), the d others the parameters, and the inverse of the unknowns' block (the
/// preconditioner).
struct Linearisation {
  std::vector<int> unknowns, parameters;
  Matrix inverse;
  /// The inverse's transpose: its columns contiguous, so that the image's products run over
  /// all rows at once (in SIMD lanes) instead of one dependent sum per row.
  Matrix inverse_columns;
  std::shared_ptr<const SubstitutedSystem> form;
  /// The image's linear part from the slopes at the centre instead of the Jacobian over the box
  /// (SubstitutedSystem::slopes): about half as wide, it proves a solution for every parameter
  /// value and keeps every solution of the box in the image, but not that the solution is the
  /// only one.
  bool slopes = false;
};

/// The linearisation at `point`, with `parameters` (kept variables of the form) among its
/// parameters; nullopt when the Jacobian there has deficient rank (on the other variables).
/// (Choosing the pivots on the Jacobian scaled by the box's sides, J diag(w) or J diag(1/w),
/// certified fewer boxes of the 2-DOF arm's RI and the Stewart-Gough slice: measured.)
std::optional<Linearisation> linearise(const QuadraticSystem& s, const std::vector<double>& point,
                                       const std::vector<int>& parameters = {});

/// Krawczyk's image of the unknowns' sides of `box` for the parameters over their sides, centred
/// at the unknowns' midpoints c (one interval per unknown, in lin.unknowns order):
///   K = c - Y F(c, P) + (I - Y J_U(box)) (X - c).
/// Every solution in `box` has its unknowns in K (for any Y); K strictly inside X proves one
/// solution in X for every parameter value in P. With `stop_outside` the rows end at the first
/// that is not strictly inside its side (a test of a certificate need not go on).
std::vector<Interval> krawczyk_image(const Linearisation& lin, const Box& box,
                                     bool stop_outside = false);

/// certify(), also giving the operator that proved a certified box (left alone otherwise).
/// With `slopes` its image is enclosed by slopes (Linearisation::slopes): the certificate then
/// proves a solution for every parameter value in the region, not that it is unique there.
Certificate certify_with(const QuadraticSystem& s, const Box& box,
                         std::optional<Linearisation>& lin, bool slopes = false);

}  // namespace singc::detail
