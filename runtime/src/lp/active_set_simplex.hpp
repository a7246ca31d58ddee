// A primal simplex for the small LPs of a shrink pass, which CLP solves at some 200 us each:
// it walks from vertex to vertex of {lower <= A x <= upper, x in box} keeping the inverse of
// the n x n matrix of the active constraints, which is small since the LPs have n columns and
// a few times n rows. It needs a vertex to start from and its answers are not trusted: the
// caller turns its row multipliers into a rigorous bound, and falls back to CLP on failure.
#pragma once

#include "lp/lp_rows.hpp"

#include <singc/box.hpp>

#include <cstddef>
#include <limits>
#include <new>
#include <vector>

namespace singc::detail {

/// Storage on 64-byte boundaries, so that rows padded to whole AVX vectors start on one.
template <typename T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t alignment{64};
  CacheLineAllocator() = default;
  template <typename U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), alignment)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, alignment); }
  template <typename U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
};

/// Doubles on 64-byte boundaries.
using AlignedVector = std::vector<double, CacheLineAllocator<double>>;

/// A constraint that holds with equality at the current vertex: a row at one of its sides,
/// or a variable at one of its bounds.
struct ActiveConstraint {
  int index = 0;       ///< a row (0 <= index < rows) or the variable index - rows
  bool upper = false;  ///< the upper side is active (else the lower)
};

/// One coefficient of a linear objective.
struct ObjectiveTerm {
  int variable = 0;
  double coefficient = 0.0;
};

/// sum(coefficient * x_variable), to be minimised: most are one term, sign * x_k.
using LinearObjective = std::vector<ObjectiveTerm>;

class ActiveSetSimplex {
 public:
  /// The LP over `rows` and `box`. The box is read at each minimise(): the caller may narrow
  /// it between calls, as long as the current vertex stays inside it.
  ActiveSetSimplex(const LpRows& rows, const Box& box);

  /// Starts at the vertex where the n constraints `active` hold with equality. False when
  /// they do not define one point (their matrix is singular or a side is infinite).
  bool start(const std::vector<ActiveConstraint>& active);

  enum class Start { vertex, infeasible, failed };

  /// Starts at the box corner where every variable is at its lower bound (the upper one if
  /// that is infinite) and pivots by dual simplex until every row holds. `infeasible` comes
  /// with a Farkas certificate in row_duals(): multipliers whose rigorous bound (objective 0)
  /// is positive when the LP has no point. `failed` needs CLP.
  Start start_at_box_corner();

  enum class Outcome { optimal, stopped, failed };

  /// Minimises the objective from the current vertex. It is `stopped` at the first vertex
  /// whose objective value is at most `stop_at`: the minimum lies below it, and the caller
  /// has said that is close enough; the vertex stays for the next LP. After `failed` (too
  /// many pivots, a basis that lost its accuracy) the object needs a new start().
  Outcome minimise(const LinearObjective& objective,
                   double stop_at = -std::numeric_limits<double>::infinity());
  Outcome minimise(int k, double sign) { return minimise(LinearObjective{{k, sign}}); }

  /// How many active constraints the objective could pivot away from at the current vertex:
  /// 0 when the vertex is already optimal for it. A cheap guess of the work minimise() would
  /// take, to order the LPs of a pass.
  int improving_directions(const LinearObjective& objective) const;

  /// Moves the sides of row `row` (read only at construction otherwise). The current vertex
  /// must stay within them, as for the box.
  void set_row_sides(int row, double lower, double upper);

  /// Multipliers y of the rows at the last optimum, such that the objective's gradient is
  /// A^T y plus a combination of bound constraints: y_i > 0 at a lower side, y_i < 0 at an
  /// upper side, 0 for inactive rows.
  const std::vector<double>& row_duals() const { return row_duals_; }
  /// The current vertex.
  std::vector<double> point() const;
  /// The objective's value at the current vertex.
  double value(const LinearObjective& objective) const;
  /// Pivots taken since construction.
  long pivots() const { return pivots_; }

 private:
  /// Makes `active` the active set (flags only: no inverse, no point). False when it is not
  /// n distinct constraints with finite sides.
  bool set_active(const std::vector<ActiveConstraint>& active);
  int variables() const { return static_cast<int>(box_.size()); }
  int constraints() const { return rows_.count() + variables(); }
  /// The constraint's normal, signed to point into its feasible side, times `scale`, added
  /// to `out`.
  void add_normal(const ActiveConstraint& c, double scale, std::vector<double>& out) const;
  /// The objective's multipliers of the active constraints, lambda = N^{-T} c: scale times
  /// the returned row. A one-term objective's is a row of N^{-1} as it stands; others are
  /// summed into multipliers_.
  struct Multipliers {
    const double* row;
    double scale;
  };
  Multipliers multipliers(const LinearObjective& objective) const;
  /// How far the objective's multipliers are from rebuilding it (0 in exact arithmetic).
  double dual_residual(const LinearObjective& objective) const;
  /// The constraint's right-hand side: its normal times x at the vertex.
  double side_value(const ActiveConstraint& c) const;
  bool is_fixed(const ActiveConstraint& c) const {
    const auto i = static_cast<std::size_t>(c.index);
    return lower_[i] == upper_[i];
  }
  /// Reads the box's bounds; true when the side of an active bound moved, which moves the
  /// vertex.
  bool refresh_bounds();
  /// fixed_ from the active set and the sides.
  void refresh_fixed();
  /// The inverse from a fresh factorization, and the point from it. False when the active
  /// normals are (nearly) singular.
  bool refactor();
  /// refactor() once enough rank-one updates have piled up; false only when it fails.
  bool refactor_when_due();
  void recompute_point();
  /// Row k of N^{-1}: times sign, the multipliers of the active constraints for the
  /// objective sign * x_k.
  const double* inverse_row(int k) const;
  /// How many pivots an LP (or the dual phase) may take before it counts as failed.
  int pivot_limit() const;
  int entering(const LinearObjective& objective, bool bland) const;
  Start restore_feasibility(std::vector<double>& multipliers);
  /// The most violated inactive side, or false when every one holds within the tolerance.
  bool most_violated(ActiveConstraint& side, double& violation) const;
  void fill_farkas_certificate(const ActiveConstraint& violated, const AlignedVector& alpha);
  /// h^T N^{-1} for the normal h of `c`, into `out`.
  void normal_times_inverse(const ActiveConstraint& c, AlignedVector& out) const;
  /// Sets the rows' rates from the variables' (the direction d, already in place).
  void compute_row_rates();
  /// out = A x, by row_groups_.
  void multiply_rows(const double* x, double* out) const;
  bool ratio_test(int leaving, ActiveConstraint& blocking, double& step, double& rate);
  /// The first pass of the ratio test: reach_ for every constraint, and the longest step that
  /// violates no side by more than the tolerance.
  double harris_step();
  /// The second pass: among the constraints reached within `longest`, the first of those
  /// approached fastest (the best-conditioned pivot), or -1 if none moves.
  int fastest_within(double longest) const;
  /// d = column `position` of N^{-1}: the edge that leaves that active constraint.
  void load_edge(int position);
  void move(double step);
  void replace(int position, const ActiveConstraint& blocking, double rate);
  void fill_row_duals(const LinearObjective& objective);

  const LpRows& rows_;
  const Box& box_;
  /// The rows of one length, their terms one row after the other.
  struct RowGroup {
    int length = 0;
    std::vector<int> rows, columns;
    std::vector<double> values;
  };
  // The rows again, grouped by length: A x is then loops of a fixed length, without the
  // short, unpredictable inner loops of the compressed rows, which were a quarter of the
  // solver's time.
  std::vector<RowGroup> row_groups_;
  std::vector<ActiveConstraint> active_;
  // Per constraint, rows first and then variables: its sides, its value at the vertex, its
  // rate along the current edge, the step that reaches it, and whether it is active.
  std::vector<double> lower_, upper_, value_, rate_, reach_;
  // 1 or 0, as doubles so that the ratio test's vector loop can mask with them.
  std::vector<double> is_active_;
  // Per position of the active set, whether its constraint is fixed (an equation, or a bound
  // with equal sides): it can never leave. Kept, since pricing asks for every position at
  // every LP.
  std::vector<char> fixed_;
  /// The inverse of the matrix whose rows are the active normals, row-major, each row padded
  /// with zeros to stride_ (whole vector registers): its rows give the multipliers of an objective
  /// x_k, and are what the rank-one updates combine, whole vectors at a time.
  std::size_t stride_ = 0;
  AlignedVector inverse_;
  std::vector<double> row_duals_;
  mutable std::vector<double> multipliers_;  // multipliers() of a many-term objective
  // replace()'s row of the rank-one update, kept to not allocate
  AlignedVector update_;
  int updates_since_refactor_ = 0;
  bool active_row_moved_ = false;  // set_row_sides() moved an active row: the vertex moves
  long pivots_ = 0;
};

}  // namespace singc::detail
