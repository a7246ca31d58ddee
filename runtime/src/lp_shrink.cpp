// One LP shrink pass with CLP: minimise and maximise every variable over the linear rows, the
// box and its relaxation cuts. Bounds are taken from a rigorous dual bound, not CLP's optimum.
#include <singc/relaxation.hpp>
#include <singc/solver.hpp>

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

namespace singc {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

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
/// any multipliers y (Neumaier and Shcherbina, 2004): with d = c - A^T y,
///   c.x = y.(A x) + d.x >= sum_i y_i (y_i > 0 ? lower_i : upper_i) + sum_j min(d_j [x_j]),
/// all in outward-rounded arithmetic. CLP's duals make it tight; their errors only loosen it.
double rigorous_lower_bound(const LpRows& rows, const Box& box, int k, double sign,
                            const double* duals) {
  std::vector<Interval> reduced(box.size(), Interval(0.0));
  reduced[static_cast<std::size_t>(k)] = sign;
  Interval total = 0.0;
  for (int i = 0; i < rows.count(); ++i) {
    double y = duals[i];
    const double side = y > 0.0 ? rows.lower[static_cast<std::size_t>(i)]
                                : rows.upper[static_cast<std::size_t>(i)];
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

/// CLP's optimum is exact to roughly its tolerances; the bound is widened by this much more.
double safety_margin(double value) { return 1e-9 * (1.0 + std::abs(value)); }

void load(ClpSimplex& lp, const LpRows& rows, const Box& box) {
  std::vector<int> lengths(static_cast<std::size_t>(rows.count()));
  for (int i = 0; i < rows.count(); ++i) {
    lengths[static_cast<std::size_t>(i)] = rows.start[static_cast<std::size_t>(i) + 1] -
                                           rows.start[static_cast<std::size_t>(i)];
  }
  const int n = static_cast<int>(box.size());
  const CoinPackedMatrix matrix(false, n, rows.count(), static_cast<CoinBigIndex>(rows.values.size()),
                                rows.values.data(), rows.columns.data(), rows.start.data(),
                                lengths.data());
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
  bool first = true;
  for (int k = 0; k < static_cast<int>(box.size()); ++k) {
    for (double sign : {1.0, -1.0}) {
      // Always minimise sign * x_k, so the dual convention stays that of a minimisation.
      lp.setObjectiveCoefficient(k, sign);
      // The previous optimum stays feasible after tightening, so primal simplex warm-starts.
      if (first) {
        lp.dual();
        first = false;
      } else {
        lp.primal();
      }
      ++stats.lps_solved;
      if (lp.isProvenPrimalInfeasible()) { fprintf(stderr, "DBG infeasible k=%d sign=%g first=%d sec=%d\n", k, sign, int(stats.lps_solved), lp.secondaryStatus()); return false; }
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
      if (side.is_empty()) { fprintf(stderr, "DBG crossing k=%d sign=%g bound=%.17g\n", k, sign, bound); return false; }
    }
    lp.setObjectiveCoefficient(k, 0.0);
  }
  return true;
}

}  // namespace singc
