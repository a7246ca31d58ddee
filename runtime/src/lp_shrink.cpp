// One LP shrink pass with CLP: minimise and maximise every variable over the linear rows, the
// box and its relaxation cuts. Bounds are taken from a rigorous dual bound, not CLP's optimum.
#include <singc/relaxation.hpp>
#include <singc/solver.hpp>

#include <ClpFactorization.hpp>
#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <cmath>
#include <limits>
#include <span>

namespace singc {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
// ClpSimplex startFinishOptions bits.
constexpr int keep_work_areas = 1;
constexpr int reuse_factorization = 2;
constexpr int dense_factorization_rows = 100;

/// The LP rows in compressed row form: equations, inequalities, then cuts.
struct LpRows {
  std::vector<int> start{0};
  std::vector<int> columns;
  std::vector<double> values;
  std::vector<double> lower;
  std::vector<double> upper;

  template <typename Terms>
  void add(const Terms& terms, double lo, double hi) {
    for (const LinearTerm& t : terms) {
      columns.push_back(t.column);
      values.push_back(t.coefficient);
    }
    start.push_back(static_cast<int>(columns.size()));
    lower.push_back(lo);
    upper.push_back(hi);
  }
  int count() const { return static_cast<int>(lower.size()); }
};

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

/// A lower bound on min(sign * x_k) over {x in box : lower <= A x <= upper} that holds for
/// any multipliers y = scale * duals (Neumaier and Shcherbina, 2004): with d = c - A^T y,
///   c.x = y.(A x) + d.x >= sum_i y_i (y_i > 0 ? lower_i : upper_i) + sum_j min(d_j [x_j]),
/// all in outward-rounded arithmetic. CLP's duals make it tight; their errors only loosen it.
/// With k = -1 the objective is 0, and a bound > 0 proves the LP infeasible (Farkas).
double rigorous_lower_bound(const LpRows& rows, const Box& box, int k, double sign,
                            const double* duals, double scale = 1.0) {
  std::vector<Interval> reduced(box.size(), Interval(0.0));
  if (k >= 0) reduced[static_cast<std::size_t>(k)] = sign;
  Interval total = 0.0;
  for (int i = 0; i < rows.count(); ++i) {
    const double y = scale * duals[i];
    const double side =
        y > 0.0 ? rows.lower[static_cast<std::size_t>(i)] : rows.upper[static_cast<std::size_t>(i)];
    if (y == 0.0 || !std::isfinite(side) || !std::isfinite(y)) continue;  // y_i = 0 is valid
    total += Interval(y) * Interval(side);
    for (int e = rows.start[static_cast<std::size_t>(i)];
         e < rows.start[static_cast<std::size_t>(i) + 1]; ++e) {
      Interval& d = reduced[static_cast<std::size_t>(rows.columns[static_cast<std::size_t>(e)])];
      d -= Interval(y) * Interval(rows.values[static_cast<std::size_t>(e)]);
    }
  }
  for (std::size_t j = 0; j < box.size(); ++j) total += reduced[j] * box[j];
  return total.lo;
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

}  // namespace

bool lp_shrink_pass(const QuadraticSystem& system, Box& box, SolverStats& stats) {
  const LpRows rows = build_rows(system, box);
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.scaling(0);  // our rows are well scaled; unscaling would add its own infeasibilities
  load(lp, rows, box);
  // CLP's sparse factorization allocates large areas for every LP, which costs more than
  // solving our small LPs; its dense factorization is cheaper up to a hundred rows or so.
  if (rows.count() <= dense_factorization_rows) lp.factorization()->forceOtherFactorization(1);
  bool first = true;
  for (int k = 0; k < static_cast<int>(box.size()); ++k) {
    // Auxiliary bounds follow from the primary ones by propagate_definitions, and the cuts use
    // only primary bounds for squares; shrinking them by LP roughly doubled the LPs for the
    // same boxes (planar_2dof cspace at sigma 0.5: 420099 LPs / 48 s against 226391 / 31 s).
    if (!is_primary(system.variables[static_cast<std::size_t>(k)].kind)) continue;
    for (double sign : {1.0, -1.0}) {
      // Always minimise sign * x_k, so the dual convention stays that of a minimisation.
      lp.setObjectiveCoefficient(k, sign);
      // The previous optimum stays feasible after tightening, so primal simplex warm-starts.
      // Keep CLP's work areas and factorization between the LPs of a pass (bits 1 and 2):
      // allocating them afresh for every LP costs more than solving it.
      if (first) {
        lp.dual(0, keep_work_areas);
        first = false;
      } else {
        lp.primal(0, keep_work_areas | reuse_factorization);
      }
      ++stats.lps_solved;
      if (lp.isProvenPrimalInfeasible() && certified_infeasible(lp, rows, box)) return false;
      if (!lp.isProvenOptimal()) continue;  // no proof either way: keep the bound
      const double bound = rigorous_lower_bound(rows, box, k, sign, lp.dualRowSolution());
      if (!std::isfinite(bound)) continue;
      Interval& side = box[static_cast<std::size_t>(k)];
      if (sign > 0.0) {
        side.lo = std::max(side.lo, bound - safety_margin(bound));
        lp.setColumnLower(k, side.lo);
      } else {
        side.hi = std::min(side.hi, -bound + safety_margin(bound));
        lp.setColumnUpper(k, side.hi);
      }
      // The bound is rigorous, so crossing bounds prove the box empty.
      if (side.is_empty()) return false;
    }
    lp.setObjectiveCoefficient(k, 0.0);
  }
  return true;
}

}  // namespace singc
