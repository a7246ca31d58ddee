// The LP of a shrink pass with its equations solved out: each equation that has a variable of
// its own (one no other equation has) is solved for it, and that variable is replaced by the
// equation's other terms everywhere. The simplex then works on a basis smaller by the number
// of equations, which it would otherwise carry as active constraints that never leave.
#pragma once

#include "lp/active_set_simplex.hpp"
#include "lp/lp_rows.hpp"

#include <singc/box.hpp>

#include <vector>

namespace singc::detail {

/// x_variable = constant + sum(terms): an equation solved for its own variable. The terms are
/// over the kept variables, by their index in the reduced LP.
struct EliminatedVariable {
  int variable = 0;          ///< its index in the original LP
  int equation = 0;          ///< its row in the original LP
  double coefficient = 0.0;  ///< its coefficient there
  double constant = 0.0;
  std::vector<ObjectiveTerm> terms;
};

/// The reduced LP over the kept variables and the map back. Its rows are, in order: the
/// equations not solved out, every other original row with the eliminated variables
/// replaced, and one row per eliminated variable holding its bounds. Nothing it computes is
/// trusted: the caller maps its multipliers back to the original rows (original_duals) and
/// takes bounds from them with the rigorous dual bound over the original LP.
class ReducedLp {
 public:
  /// `rows` starts with `equations` equations (lower == upper); `box` is the original box.
  ReducedLp(const LpRows& rows, int equations, const Box& box);

  const LpRows& rows() const { return rows_; }
  /// The kept variables' sides; the simplex reads them at every LP.
  const Box& box() const { return box_; }
  const std::vector<EliminatedVariable>& eliminated() const { return eliminated_; }

  /// The objective sign * x_k (original index) over the kept variables, constant dropped.
  LinearObjective objective(int k, double sign) const;
  /// That dropped constant of x_k: 0 for a kept variable.
  double constant(int k) const;

  /// Takes the original box's new side of variable k into the reduced LP: the kept box, or
  /// the sides of an eliminated variable's row in `simplex`.
  void narrow(int k, const Interval& side, ActiveSetSimplex& simplex);

  /// Row multipliers of the original LP for the objective sign * x_k (k = -1: none, for a
  /// Farkas certificate) from those of the reduced LP. Each eliminated equation's multiplier
  /// is the one that leaves its variable the reduced cost its bound row had, so in exact
  /// arithmetic the original multipliers prove the same bound.
  void original_duals(const std::vector<double>& reduced, int k, double sign,
                      std::vector<double>& out) const;

  /// The reduced form of an active set of the original LP (CLP's optimum): eliminated
  /// equations leave, an eliminated variable's bound becomes its row.
  std::vector<ActiveConstraint> reduced_active(const std::vector<ActiveConstraint>& active) const;

 private:
  void choose_eliminations(const LpRows& original, int equations);
  void build_rows(const LpRows& original, int equations, const Box& box);
  int bound_row(std::size_t e) const { return bound_rows_start_ + static_cast<int>(e); }

  const LpRows& original_;
  LpRows rows_;
  Box box_;
  std::vector<EliminatedVariable> eliminated_;
  std::vector<int> kept_of_;        // original variable -> kept index, or -1
  std::vector<int> eliminated_of_;  // original variable -> index into eliminated_, or -1
  std::vector<int> original_row_;   // reduced row -> original row (-1 for a bound row)
  std::vector<int> reduced_row_;    // original row -> reduced row (-1 if solved out)
  int bound_rows_start_ = 0;
};

}  // namespace singc::detail
