// Random LPs for the tests of the LP internals, and CLP's answers as the reference: the
// active-set simplex and the reduced LP are both checked against them.
#pragma once

#include <singc/box.hpp>

#include <random>
#include <vector>

#include "lp/active_set_simplex.hpp"
#include "lp/lp_rows.hpp"

namespace singc::test {

struct Term {
  int column;
  double coefficient;
};

/// A random LP whose box corner `lower` satisfies every row: inequalities with slack on one or
/// both sides, and equalities through the corner (which make the corner a degenerate vertex).
struct RandomLp {
  Box box;
  detail::LpRows rows;
};

/// n variables and m rows of up to 3 terms, the first `equalities` of them equations. The rows
/// go through the lower corner, or the box's centre when `interior`.
RandomLp random_lp(std::mt19937& rng, int n, int m, int equalities, bool interior = false);

/// CLP's optimum of sign * x_k (the reference).
double clp_minimum(const RandomLp& lp, int k, double sign);

/// The weak-duality bound of the multipliers y with objective sign * x_k, or 0 when k < 0: min
/// over the box of (c - A^T y).x plus y times the sides they select. It never exceeds the
/// minimum, and meets it for optimal y.
double dual_bound(const RandomLp& lp, int k, double sign, const std::vector<double>& y);

/// x within the box and every row, up to the tolerance.
bool feasible(const RandomLp& lp, const std::vector<double>& x, double tolerance);

/// Every variable at its lower bound.
std::vector<detail::ActiveConstraint> lower_corner(const RandomLp& lp);

}  // namespace singc::test
