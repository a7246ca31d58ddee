// Private to the runtime: the LP-free refinement of a certified box. Inside a box that
// certify() proves, the set is a graph over the parameters, so its solution boxes follow from
// bisecting the parameters and contracting the unknowns with the same Krawczyk operator: a
// small dense product per piece instead of the 2n LPs of a shrink pass.
#pragma once

#include <singc/solver.hpp>

#include "certify/krawczyk.hpp"

#include <vector>

namespace singc::detail {

struct Refinement {
  std::vector<OpenBox> left;    ///< pieces the contraction could not narrow: search them as before
  ExploredShare explored;       ///< the share closed: the solutions and the pieces proved empty
  std::size_t pieces = 0;       ///< pieces contracted
  std::size_t solutions = 0;    ///< pieces given to on_solution: their measured sides below sigma
  std::size_t kept_coarse = 0;  ///< solutions wider than sigma, below certified_sigma, certified
};

/// Whether a box whose widest measured side is `width` is kept whole as a solution by
/// certified_sigma (SolverOptions::certified_sigma): narrower than it, and certify() proves it.
bool kept_whole(const QuadraticSystem& system, const Box& box, double width,
                double certified_sigma);

/// Refines `box` (shrunk by the search, certified by certify()) with the operator `lin`. Each
/// piece is pruned (interval_prune) and its unknowns narrowed to K ∩ X, which keeps every
/// solution in it: Krawczyk's image holds every zero of the box, whatever the preconditioner,
/// so no solution is lost even where the certificate's uniqueness does not reach. A piece
/// whose `measured` sides are all below sigma is a solution; otherwise its widest parameter
/// side is bisected, and a piece whose widest measured side is an unknown the contraction does
/// not narrow goes back to the search (left). With certified_sigma above sigma, a piece whose
/// measured sides are below it is a solution too when certify() proves it (as the search keeps
/// such boxes, SolverOptions::certified_sigma). Each solution goes to `on_solution` as it is
/// found, lower pieces first: kept until the refinement ends, a 32-sigma piece of the
/// Stewart-Gough slice's surface (a thousand boxes) raised the search's peak memory by 1 MB.
Refinement refine_certified(const QuadraticSystem& system, const OpenBox& box,
                            const Linearisation& lin, double sigma, double certified_sigma,
                            const std::vector<int>& measured, const SolutionCallback& on_solution);

}  // namespace singc::detail
