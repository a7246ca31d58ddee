// One LP shrink pass: minimise and maximise every variable over the linear rows, the box and
// its relaxation cuts. The active-set simplex finds a vertex from a box corner and walks from
// LP to LP; CLP takes over where it fails. Bounds come from a rigorous dual bound, never from
// a solver's optimum, and emptiness from a certified Farkas ray.
#include "lp/active_set_simplex.hpp"
#include "lp/dual_bound.hpp"
#include "lp/lp_rows.hpp"
#include "lp/reduced_lp.hpp"

#include <singc/relaxation.hpp>
#include <singc/solver.hpp>

#include <ClpFactorization.hpp>
#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <span>

namespace singc {
namespace {

using detail::ActiveConstraint;
using detail::ActiveSetSimplex;
using detail::LinearObjective;
using detail::LpRows;
using detail::ReducedLp;
using detail::rigorous_lower_bound;

constexpr double inf = std::numeric_limits<double>::infinity();
// ClpSimplex startFinishOptions bits.
constexpr int keep_work_areas = 1;
constexpr int reuse_factorization = 2;
constexpr int dense_factorization_rows = 100;
// An LP is left unfinished once its vertex is within this fraction of the side's width of
// the side's bound: the minimum lies between the two, so finishing it could narrow the side
// by no more, and the rigorous bound is not needed. With 0.001 and 0.01, 21 and 27 % of the
// LPs stop so, after 4.4 and 4.6 pivots on average (planar_2dof IO at sigma 0.01). 0.003 made
// RI, RO, II and IO 4 to 10 % faster, and changed their boxes by 0.3 % or less, either way
// (docs/performance.md).
constexpr double worthwhile_gain = 0.003;

LpRows build_rows(const QuadraticSystem& system, const Box& box) {
  LpRows rows;
  for (const LinearRow& row : system.equations) rows.add(row.terms, row.rhs, row.rhs);
  for (const LinearRow& row : system.inequalities) rows.add(row.terms, row.rhs, inf);
  for (const Cut& cut : relaxation_cuts(system, box)) {
    const auto terms = std::span(cut.terms.data(), static_cast<std::size_t>(cut.term_count));
    rows.add(terms, cut.lower, cut.upper);
  }
  return rows;
}

/// Whether CLP's infeasibility ray certifies that the LP is infeasible. CLP's claim alone is
/// not trusted: on very thin boxes it can be wrong, and a wrong claim would lose solutions.
bool certified_infeasible(const ClpSimplex& lp, const LpRows& rows, const Box& box) {
  const double* ray = lp.internalRay();
  if (ray == nullptr) return false;
  // Any multipliers give a valid bound, so trying both signs of the ray is sound.
  for (double scale : {1.0, -1.0}) {
    if (rigorous_lower_bound(rows, box, -1, 0.0, ray, scale) > 0.0) return true;
  }
  return false;
}

/// CLP's optimum is exact to roughly its tolerances; the bound is widened by this much more.
double safety_margin(double value) {
  return 1e-9 * (1.0 + std::abs(value));
}

void load(ClpSimplex& lp, const LpRows& rows, const Box& box) {
  std::vector<int> lengths(static_cast<std::size_t>(rows.count()));
  for (int i = 0; i < rows.count(); ++i) {
    lengths[static_cast<std::size_t>(i)] =
        rows.start[static_cast<std::size_t>(i) + 1] - rows.start[static_cast<std::size_t>(i)];
  }
  const int n = static_cast<int>(box.size());
  const CoinPackedMatrix matrix(false, n, rows.count(),
                                static_cast<CoinBigIndex>(rows.values.size()), rows.values.data(),
                                rows.columns.data(), rows.start.data(), lengths.data());
  std::vector<double> lo(box.size()), hi(box.size()), objective(box.size(), 0.0);
  for (std::size_t j = 0; j < box.size(); ++j) {
    lo[j] = box[j].lo;
    hi[j] = box[j].hi;
  }
  lp.loadProblem(matrix, lo.data(), hi.data(), objective.data(), rows.lower.data(),
                 rows.upper.data());
}

/// Where the simplex may stop minimising sign * x_k over `reduced` (in its terms, without
/// x_k's constant): worthwhile_gain of the side's width past its bound.
double stop_at(const Interval& side, int k, double sign, const ReducedLp& reduced) {
  if (!std::isfinite(side.width())) return -inf;  // any bound is worth having
  const double bound = sign > 0.0 ? side.lo : -side.hi;
  return bound - sign * reduced.constant(k) + worthwhile_gain * side.width();
}

/// One LP of a pass: minimise sign * x_variable, which is `reduced` over the reduced LP.
struct Objective {
  int variable;
  double sign;
  LinearObjective reduced;
};

/// Every primary variable's minimum, then every maximum. Auxiliary bounds follow from the
/// primary ones by propagate_definitions, and the cuts use only primary bounds for squares;
/// shrinking them by LP roughly doubled the LPs for the same boxes (planar_2dof cspace at
/// sigma 0.5: 420099 LPs / 48 s against 226391 / 31 s). Minima first, then maxima, took 23%
/// fewer simplex pivots than min and max of each variable in turn (planar_2dof RI at sigma
/// 0.2): the minimising vertices of a thin piece of curve cluster at its ends.
std::vector<Objective> shrink_objectives(const QuadraticSystem& system, const ReducedLp& lp) {
  std::vector<Objective> objectives;
  for (double sign : {1.0, -1.0}) {
    for (int k = 0; k < static_cast<int>(system.variables.size()); ++k) {
      if (is_primary(system.variables[static_cast<std::size_t>(k)].kind)) {
        objectives.push_back({k, sign, lp.objective(k, sign)});
      }
    }
  }
  return objectives;
}

/// The active constraints of CLP's optimal basis: its non-basic columns and rows, each at
/// the side its value sits at.
std::vector<ActiveConstraint> clp_active_set(ClpSimplex& lp, const LpRows& rows, const Box& box) {
  std::vector<ActiveConstraint> active;
  const double* x = lp.primalColumnSolution();
  for (int j = 0; j < static_cast<int>(box.size()); ++j) {
    if (lp.getColumnStatus(j) == ClpSimplex::basic) continue;
    const Interval& side = box[static_cast<std::size_t>(j)];
    active.push_back({rows.count() + j, std::abs(x[j] - side.hi) < std::abs(x[j] - side.lo)});
  }
  const double* activity = lp.primalRowSolution();
  for (int i = 0; i < rows.count(); ++i) {
    if (lp.getRowStatus(i) == ClpSimplex::basic) continue;
    const auto ii = static_cast<std::size_t>(i);
    active.push_back(
        {i, std::abs(activity[i] - rows.upper[ii]) < std::abs(activity[i] - rows.lower[ii])});
  }
  return active;
}

/// Removes and returns the pending LP that looks cheapest from the simplex's vertex (fewest
/// improving directions; 0 means it is optimal there already), or the first one without it.
/// On planar_2dof RI at sigma 0.2 this took 35% fewer pivots than a fixed order.
Objective take_next(std::vector<Objective>& pending, const ActiveSetSimplex* simplex) {
  std::size_t pick = 0;
  if (simplex != nullptr) {
    int fewest = std::numeric_limits<int>::max();
    for (std::size_t i = 0; i < pending.size(); ++i) {
      const int count = simplex->improving_directions(pending[i].reduced);
      if (count < fewest) {
        fewest = count;
        pick = i;
      }
    }
  }
  Objective next = std::move(pending[pick]);
  pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(pick));
  return next;
}

/// CLP on the pass's LP, made and loaded on first use: the fallback when the active-set
/// simplex has no vertex or fails, which few passes need (making a ClpSimplex, with its
/// message tables, for every pass was 2.5 % of the time). It reads the box's current bounds
/// before each solve.
class ClpLp {
 public:
  ClpLp(const LpRows& rows, const Box& box) : rows_(rows), box_(box) {}

  /// Minimises sign * x_k; the result is in the returned model.
  ClpSimplex& solve(int k, double sign) {
    const bool loaded = lp_ != nullptr;
    if (!loaded) lp_ = std::make_unique<ClpSimplex>();
    ClpSimplex& lp = *lp_;
    if (!loaded) {
      lp.setLogLevel(0);
      lp.scaling(0);  // our rows are well scaled; unscaling would add its own infeasibilities
      load(lp, rows_, box_);
      // CLP's sparse factorization allocates large areas for every LP, which costs more than
      // solving our small LPs; its dense factorization is cheaper up to a hundred rows or so.
      if (rows_.count() <= dense_factorization_rows) {
        lp.factorization()->forceOtherFactorization(1);
      }
    } else {
      for (std::size_t j = 0; j < box_.size(); ++j) {
        lp.setColumnBounds(static_cast<int>(j), box_[j].lo, box_[j].hi);
      }
    }
    // Always minimise sign * x_k, so the dual convention stays that of a minimisation.
    lp.setObjectiveCoefficient(k, sign);
    // Keep CLP's work areas and factorization between the LPs of a pass (bits 1 and 2):
    // allocating them afresh for every LP costs more than solving it. After the first LP the
    // previous optimum stays feasible (bounds only narrow to it), so primal simplex warm-starts.
    if (!loaded) {
      lp.dual(0, keep_work_areas);
    } else {
      lp.primal(0, keep_work_areas | reuse_factorization);
    }
    lp.setObjectiveCoefficient(k, 0.0);
    return lp;
  }

 private:
  const LpRows& rows_;
  const Box& box_;
  std::unique_ptr<ClpSimplex> lp_;
};

/// What the search for the simplex's first vertex, from a box corner, established.
enum class FirstVertex { found, none, proven_empty };

/// The first vertex of the reduced LP; an infeasibility counts only with a Farkas certificate
/// whose rigorous bound over the original `rows` and `box` is positive.
FirstVertex first_vertex(ActiveSetSimplex& simplex, const ReducedLp& reduced, const LpRows& rows,
                         const Box& box) {
  switch (simplex.start_at_box_corner()) {
    case ActiveSetSimplex::Start::vertex:
      return FirstVertex::found;
    case ActiveSetSimplex::Start::infeasible: {
      std::vector<double> duals;
      reduced.original_duals(simplex.row_duals(), -1, 0.0, duals);
      return rigorous_lower_bound(rows, box, -1, 0.0, duals.data()) > 0.0
                 ? FirstVertex::proven_empty
                 : FirstVertex::none;
    }
    case ActiveSetSimplex::Start::failed:
      break;
  }
  return FirstVertex::none;
}

int equation_count(const QuadraticSystem& system) {
  return static_cast<int>(system.equations.size());
}

}  // namespace

bool lp_relaxation_feasible(const QuadraticSystem& system, const Box& box, SolverStats& stats) {
  const LpRows rows = build_rows(system, box);
  const ReducedLp reduced(rows, equation_count(system), box);
  ActiveSetSimplex simplex(reduced.rows(), reduced.box());
  ++stats.lps_solved;
  return first_vertex(simplex, reduced, rows, box) != FirstVertex::proven_empty;
}

bool lp_shrink_pass(const QuadraticSystem& system, Box& box, SolverStats& stats,
                    const std::vector<bool>& kept) {
  const LpRows rows = build_rows(system, box);
  // The simplex works on the LP with the equations solved out (reduced_lp.hpp); CLP and the
  // rigorous bounds on the original one.
  ReducedLp reduced(rows, equation_count(system), box);
  ActiveSetSimplex simplex(reduced.rows(), reduced.box());
  const FirstVertex start = first_vertex(simplex, reduced, rows, box);
  if (start == FirstVertex::proven_empty) return false;
  bool simplex_ready = start == FirstVertex::found;  // else CLP decides
  ClpLp clp(rows, box);
  std::vector<Objective> pending = shrink_objectives(system, reduced);
  if (!kept.empty())
    pending.erase(std::remove_if(pending.begin(), pending.end(),
                                 [&kept](const Objective& o) {
                                   return kept[static_cast<std::size_t>(o.variable)];
                                 }),
                  pending.end());
  std::vector<double> simplex_duals;
  while (!pending.empty()) {
    const Objective objective = take_next(pending, simplex_ready ? &simplex : nullptr);
    const int k = objective.variable;
    const double sign = objective.sign;
    const double* duals = nullptr;
    const ActiveSetSimplex::Outcome outcome =
        simplex_ready
            ? simplex.minimise(objective.reduced,
                               stop_at(box[static_cast<std::size_t>(k)], k, sign, reduced))
            : ActiveSetSimplex::Outcome::failed;
    if (outcome == ActiveSetSimplex::Outcome::stopped) {
      ++stats.lps_solved;
      continue;  // not worth finishing: the side stays
    }
    if (outcome == ActiveSetSimplex::Outcome::optimal) {
      reduced.original_duals(simplex.row_duals(), k, sign, simplex_duals);
      duals = simplex_duals.data();
    } else {
      simplex_ready = false;  // a failed minimise() leaves no vertex to walk on from
      ClpSimplex& lp = clp.solve(k, sign);
      if (lp.isProvenPrimalInfeasible() && certified_infeasible(lp, rows, box)) return false;
      if (lp.isProvenOptimal()) {
        duals = lp.dualRowSolution();
        simplex_ready = simplex.start(reduced.reduced_active(clp_active_set(lp, rows, box)));
      }
    }
    ++stats.lps_solved;
    if (duals == nullptr) continue;  // no proof either way: keep the bound
    const double bound = rigorous_lower_bound(rows, box, k, sign, duals);
    if (!std::isfinite(bound)) continue;
    Interval& side = box[static_cast<std::size_t>(k)];
    if (sign > 0.0) {
      side.lo = std::max(side.lo, bound - safety_margin(bound));
    } else {
      side.hi = std::min(side.hi, -bound + safety_margin(bound));
    }
    // The bound is rigorous, so crossing bounds prove the box empty.
    if (side.is_empty()) return false;
    reduced.narrow(k, side, simplex);
  }
  return true;
}

}  // namespace singc
