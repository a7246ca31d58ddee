// The active-set simplex of active_set_simplex.hpp: a dual phase to a first vertex, then
// Dantzig pricing with Bland's rule after degenerate steps, a Harris ratio test, and rank-one
// updates of the explicit inverse, refactored with Eigen at a start from given constraints
// and every so many pivots.
#include "lp/active_set_simplex.hpp"

#include "system/eigen_dense.hpp"

#include <algorithm>
#include <cmath>
#include <experimental/simd>
#include <limits>
#include <type_traits>

namespace singc::detail {
namespace {

namespace stdx = std::experimental;
/// As many doubles as one vector register holds (2 without AVX, 8 with AVX-512): the unit of
/// the vector loops.
using Lanes = stdx::native_simd<double>;

/// a * b + c, in one fused instruction where the machine has one (the runtime is built with
/// -ffp-contract=off, so it is asked for here): the simplex's answers are not trusted, so
/// its rounding may differ. 3 % on planar_2dof IO.
Lanes multiply_add(const Lanes& a, const Lanes& b, const Lanes& c) {
#ifdef __FMA__
  return stdx::fma(a, b, c);
#else
  return a * b + c;
#endif
}

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double optimality_tolerance = 1e-10;
constexpr double feasibility_tolerance = 1e-9;
constexpr double rate_tolerance = 1e-9;
constexpr double min_reciprocal_condition = 1e-12;
// Refactoring takes as long as some 30 pivots; with the check of dual_residual() at every
// optimum, refactoring every 1000 pivots rather than 50 made planar_2dof RI at sigma 0.2 take
// 13 s instead of 17 s for the same boxes.
constexpr int refactor_interval = 1000;
constexpr double dual_residual_tolerance = 1e-9;
constexpr int degenerate_steps_before_bland = 5;

/// A number that orders constraints for Bland's rule.
int key(const ActiveConstraint& c) {
  return 2 * c.index + (c.upper ? 1 : 0);
}

}  // namespace

ActiveSetSimplex::ActiveSetSimplex(const LpRows& rows, const Box& box)
    : rows_(rows),
      box_(box),
      lower_(static_cast<std::size_t>(constraints())),
      upper_(lower_.size()),
      value_(lower_.size(), 0.0),
      rate_(lower_.size(), 0.0),
      reach_(lower_.size(), inf),
      is_active_(lower_.size(), 0.0),
      stride_((box.size() + Lanes::size() - 1) / Lanes::size() * Lanes::size()),
      row_duals_(static_cast<std::size_t>(rows.count()), 0.0),
      update_(stride_, 0.0) {
  std::copy(rows.lower.begin(), rows.lower.end(), lower_.begin());
  std::copy(rows.upper.begin(), rows.upper.end(), upper_.begin());
  std::vector<int> group_of;  // row length -> index into row_groups_, or -1
  for (int i = 0; i < rows.count(); ++i) {
    const auto row = static_cast<std::size_t>(i);
    const int length = rows.start[row + 1] - rows.start[row];
    if (static_cast<std::size_t>(length) >= group_of.size()) {
      group_of.resize(static_cast<std::size_t>(length) + 1, -1);
    }
    int& group = group_of[static_cast<std::size_t>(length)];
    if (group < 0) {
      group = static_cast<int>(row_groups_.size());
      row_groups_.push_back({length, {}, {}, {}});
    }
    RowGroup& g = row_groups_[static_cast<std::size_t>(group)];
    g.rows.push_back(i);
    g.columns.insert(g.columns.end(), rows.columns.begin() + rows.start[row],
                     rows.columns.begin() + rows.start[row + 1]);
    g.values.insert(g.values.end(), rows.values.begin() + rows.start[row],
                    rows.values.begin() + rows.start[row + 1]);
  }
}

namespace {

/// out[row] = the row times x for each row of a group, `length` terms each (fixed at compile
/// time for the common lengths, so that the inner loop unrolls).
template <int fixed_length, typename Group>
void multiply_group(const Group& g, const double* x, double* out) {
  const int n = fixed_length > 0 ? fixed_length : g.length;
  const int* columns = g.columns.data();
  const double* values = g.values.data();
  for (const int row : g.rows) {
    double sum = 0.0;
    for (int t = 0; t < n; ++t) sum += values[t] * x[columns[t]];
    out[row] = sum;
    columns += n;
    values += n;
  }
}

}  // namespace

void ActiveSetSimplex::multiply_rows(const double* x, double* out) const {
  for (const RowGroup& g : row_groups_) {
    switch (g.length) {
      case 1:
        multiply_group<1>(g, x, out);
        break;
      case 2:
        multiply_group<2>(g, x, out);
        break;
      case 3:
        multiply_group<3>(g, x, out);
        break;
      case 4:
        multiply_group<4>(g, x, out);
        break;
      default:
        multiply_group<0>(g, x, out);
    }
  }
}

std::vector<double> ActiveSetSimplex::point() const {
  return {value_.begin() + rows_.count(), value_.end()};
}

void ActiveSetSimplex::add_normal(const ActiveConstraint& c, double scale,
                                  std::vector<double>& out) const {
  const double s = c.upper ? -scale : scale;
  if (c.index < rows_.count()) {
    const auto i = static_cast<std::size_t>(c.index);
    for (int e = rows_.start[i]; e < rows_.start[i + 1]; ++e) {
      out[static_cast<std::size_t>(rows_.columns[static_cast<std::size_t>(e)])] +=
          s * rows_.values[static_cast<std::size_t>(e)];
    }
  } else {
    out[static_cast<std::size_t>(c.index - rows_.count())] += s;
  }
}

double ActiveSetSimplex::side_value(const ActiveConstraint& c) const {
  const auto i = static_cast<std::size_t>(c.index);
  return c.upper ? -upper_[i] : lower_[i];
}

bool ActiveSetSimplex::refresh_bounds() {
  const auto m = static_cast<std::size_t>(rows_.count());
  bool moved_any = false, active_moved = false;
  for (std::size_t j = 0; j < box_.size(); ++j) {
    const bool moved = lower_[m + j] != box_[j].lo || upper_[m + j] != box_[j].hi;
    moved_any = moved_any || moved;
    active_moved = active_moved || (moved && is_active_[m + j] != 0.0);
    lower_[m + j] = box_[j].lo;
    upper_[m + j] = box_[j].hi;
  }
  // Only a bound's sides can change whether it is fixed; set_active() and replace() keep
  // fixed_ for changes of the active set.
  if (moved_any) refresh_fixed();
  return active_moved;
}

void ActiveSetSimplex::refresh_fixed() {
  fixed_.resize(active_.size());
  for (std::size_t w = 0; w < active_.size(); ++w) fixed_[w] = is_fixed(active_[w]) ? 1 : 0;
}

bool ActiveSetSimplex::start(const std::vector<ActiveConstraint>& active) {
  return set_active(active) && refactor();
}

bool ActiveSetSimplex::set_active(const std::vector<ActiveConstraint>& active) {
  if (static_cast<int>(active.size()) != variables()) return false;
  refresh_bounds();
  std::fill(is_active_.begin(), is_active_.end(), 0.0);
  for (const ActiveConstraint& c : active) {
    if (c.index < 0 || c.index >= constraints()) return false;
    if (!std::isfinite(side_value(c))) return false;
    double& flag = is_active_[static_cast<std::size_t>(c.index)];
    if (flag != 0.0) return false;  // both sides of one constraint do not make a vertex
    flag = 1.0;
  }
  active_ = active;
  refresh_fixed();
  return true;
}

bool ActiveSetSimplex::refactor() {
  const int n = variables();
  Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> row(static_cast<std::size_t>(n));
  for (int w = 0; w < n; ++w) {
    std::fill(row.begin(), row.end(), 0.0);
    add_normal(active_[static_cast<std::size_t>(w)], 1.0, row);
    for (int j = 0; j < n; ++j) normals(w, j) = row[static_cast<std::size_t>(j)];
  }
  // Partial pivoting is several times cheaper than full pivoting here, and a poorly
  // conditioned basis only costs accuracy in the multipliers, which the rigorous bound absorbs.
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(normals);
  if (!(lu.rcond() > min_reciprocal_condition)) return false;
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> inverse =
      lu.inverse();
  if (!inverse.allFinite()) return false;
  inverse_.assign(static_cast<std::size_t>(n) * stride_, 0.0);
  for (int i = 0; i < n; ++i) {
    std::copy(
        inverse.data() + static_cast<std::ptrdiff_t>(i) * n,
        inverse.data() + static_cast<std::ptrdiff_t>(i + 1) * n,
        inverse_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(i) * stride_));
  }
  updates_since_refactor_ = 0;
  recompute_point();
  return true;
}

bool ActiveSetSimplex::refactor_when_due() {
  return updates_since_refactor_ < refactor_interval || refactor();
}

const double* ActiveSetSimplex::inverse_row(int k) const {
  return &inverse_[static_cast<std::size_t>(k) * stride_];
}

int ActiveSetSimplex::pivot_limit() const {
  return 20 * variables() + 100;
}

void ActiveSetSimplex::recompute_point() {
  // x = N^{-1} b: the point where every active constraint holds with equality.
  const auto n = static_cast<std::size_t>(variables());
  const auto m = static_cast<std::size_t>(rows_.count());
  double* x = &value_[m];
  std::vector<double> b(n);
  for (std::size_t w = 0; w < n; ++w) b[w] = side_value(active_[w]);
  for (std::size_t i = 0; i < n; ++i) {
    const double* row = &inverse_[i * stride_];
    double sum = 0.0;
    for (std::size_t w = 0; w < n; ++w) sum += row[w] * b[w];
    x[i] = sum;
  }
  multiply_rows(x, value_.data());
}

ActiveSetSimplex::Multipliers ActiveSetSimplex::multipliers(
    const LinearObjective& objective) const {
  // lambda = N^{-T} c, so lambda_w = sum_t c_t N^{-1}(variable_t, w).
  if (objective.size() == 1) {
    return {inverse_row(objective.front().variable), objective.front().coefficient};
  }
  const auto n = static_cast<std::size_t>(variables());
  multipliers_.assign(n, 0.0);
  for (const ObjectiveTerm& t : objective) {
    const double* row = inverse_row(t.variable);
    for (std::size_t w = 0; w < n; ++w) multipliers_[w] += t.coefficient * row[w];
  }
  return {multipliers_.data(), 1.0};
}

int ActiveSetSimplex::entering(const LinearObjective& objective, bool bland) const {
  // A negative multiplier is an active constraint worth leaving.
  const auto n = static_cast<std::size_t>(variables());
  int best = -1;
  double best_value = -optimality_tolerance;
  const Multipliers lambdas = multipliers(objective);
  if (!bland) {
    // Most multipliers are not the best so far: with the fixed ones read as 0 the one
    // branch left is predictable (a branch on each sign was 7 % of the solver's time).
    for (std::size_t w = 0; w < n; ++w) {
      const double lambda = fixed_[w] ? 0.0 : lambdas.scale * lambdas.row[w];
      if (lambda < best_value) {
        best = static_cast<int>(w);
        best_value = lambda;
      }
    }
    return best;
  }
  for (std::size_t w = 0; w < n; ++w) {
    const double lambda = lambdas.scale * lambdas.row[w];
    if (lambda >= -optimality_tolerance || fixed_[w]) continue;
    if (best < 0 || key(active_[w]) < key(active_[static_cast<std::size_t>(best)])) {
      best = static_cast<int>(w);
    }
  }
  return best;
}

int ActiveSetSimplex::improving_directions(const LinearObjective& objective) const {
  const auto n = static_cast<std::size_t>(variables());
  int count = 0;
  const Multipliers lambdas = multipliers(objective);
  for (std::size_t w = 0; w < n; ++w) {
    count += (lambdas.scale * lambdas.row[w] < -optimality_tolerance) & !fixed_[w];
  }
  return count;
}

void ActiveSetSimplex::set_row_sides(int row, double lower, double upper) {
  const auto i = static_cast<std::size_t>(row);
  if (lower_[i] == lower && upper_[i] == upper) return;
  lower_[i] = lower;
  upper_[i] = upper;
  if (is_active_[i] == 0.0) return;
  active_row_moved_ = true;
  refresh_fixed();
}

void ActiveSetSimplex::compute_row_rates() {
  multiply_rows(&rate_[static_cast<std::size_t>(rows_.count())], rate_.data());
}

bool ActiveSetSimplex::ratio_test(int leaving, ActiveConstraint& blocking, double& step,
                                  double& rate) {
  compute_row_rates();
  // The leaving constraint may reach its other side; the other active ones do not move.
  const double was_active = is_active_[static_cast<std::size_t>(leaving)];
  is_active_[static_cast<std::size_t>(leaving)] = 0.0;
  // Harris: the longest step that violates no side by more than the tolerance, then, among
  // the sides reached within it, the one approached fastest (the best-conditioned pivot).
  const double longest = harris_step();
  const int c = fastest_within(longest);
  is_active_[static_cast<std::size_t>(leaving)] = was_active;
  if (c < 0) return false;
  const auto reached = static_cast<std::size_t>(c);
  blocking = {c, rate_[reached] > 0.0};
  step = std::max(0.0, reach_[reached]);
  rate = std::abs(rate_[reached]);
  return true;
}

namespace {

/// Constraints c to c + Lanes::size() of a per-constraint array.
Lanes lanes_at(const std::vector<double>& v, std::size_t c) {
  return Lanes(&v[c], stdx::element_aligned);
}

/// The first of constraints [0, count) with the largest positive value, or -1: the values
/// lanes at a time (`at_lanes(c)`, constraints c to c + Lanes::size()), then the rest one at
/// a time (`at(c)`). Each lane keeps the first of its largest (a later one must be larger),
/// and the lanes' winners give the first overall, as one scalar loop would, without a second
/// pass to find where the largest was. `largest` is set to it (0 if none).
template <typename AtLanes, typename At>
int first_largest(std::size_t count, const AtLanes& at_lanes, const At& at, double& largest) {
  constexpr std::size_t width = Lanes::size();
  Lanes best(0.0), best_index(-1.0);
  Lanes index([](auto lane) { return static_cast<double>(lane); });
  std::size_t c = 0;
  for (; c + width <= count; c += width, index += static_cast<double>(width)) {
    const Lanes values = at_lanes(c);
    const auto better = values > best;
    stdx::where(better, best) = values;
    stdx::where(better, best_index) = index;
  }
  largest = 0.0;
  int first = -1;
  for (std::size_t lane = 0; lane < width; ++lane) {
    const int i = static_cast<int>(best_index[lane]);
    if (best[lane] > largest || (best[lane] == largest && largest > 0.0 && i < first)) {
      largest = best[lane];
      first = i;
    }
  }
  for (; c < count; ++c) {
    const double value = at(c);
    if (value > largest) {
      largest = value;
      first = static_cast<int>(c);
    }
  }
  return first;
}

/// The steps of the ratio test for one constraint, or lanes of them: `reach` to its side,
/// NaN if the edge does not move it (inactive or too slow), and `bound`, Harris's step with
/// the tolerance, infinite for those. Written once for scalars and SIMD vectors.
template <typename V>
void constraint_steps(V rate, V lower, V upper, V value, V active, V& reach, V& bound) {
  using std::abs;
  const V magnitude = abs(rate);
  V slack = upper - value;
  const V below = value - lower;
  if constexpr (std::is_same_v<V, double>) {
    if (!(rate > 0.0)) slack = below;
    const bool moves = magnitude > rate_tolerance && active == 0.0;
    reach = moves ? slack / magnitude : std::numeric_limits<double>::quiet_NaN();
    bound = moves ? (slack + feasibility_tolerance) / magnitude : inf;
  } else {
    stdx::where(!(rate > 0.0), slack) = below;
    const auto still = !(magnitude > rate_tolerance) || active != 0.0;
    reach = slack / magnitude;
    bound = (slack + feasibility_tolerance) / magnitude;
    stdx::where(still, reach) = std::numeric_limits<double>::quiet_NaN();
    stdx::where(still, bound) = inf;
  }
}

}  // namespace

double ActiveSetSimplex::harris_step() {
  // Lanes::size() constraints at a time (4 with AVX2, 8 with AVX-512): with one at a time, the
  // divisions' latency and the unpredictable branches were a third of the solver's time.
  constexpr std::size_t width = Lanes::size();
  const std::size_t count = lower_.size();
  Lanes longest(inf);
  std::size_t c = 0;
  for (; c + width <= count; c += width) {
    Lanes reach, bound;
    constraint_steps(lanes_at(rate_, c), lanes_at(lower_, c), lanes_at(upper_, c),
                     lanes_at(value_, c), lanes_at(is_active_, c), reach, bound);
    reach.copy_to(&reach_[c], stdx::element_aligned);
    longest = stdx::min(longest, bound);
  }
  double shortest = stdx::hmin(longest);
  for (; c < count; ++c) {
    double bound = inf;
    constraint_steps(rate_[c], lower_[c], upper_[c], value_[c], is_active_[c], reach_[c], bound);
    shortest = std::min(shortest, bound);
  }
  return shortest;
}

int ActiveSetSimplex::fastest_within(double longest) const {
  // Lanes at a time, as harris_step(): one at a time, the branch on each constraint was 9 %
  // of the solver's time. reach_ is NaN for the constraints the edge does not move, so they
  // fail the test.
  const Lanes within(longest);
  double fastest = 0.0;
  return first_largest(
      lower_.size(),
      [&](std::size_t c) {
        Lanes magnitude = stdx::abs(lanes_at(rate_, c));
        stdx::where(!(lanes_at(reach_, c) <= within), magnitude) = 0.0;
        return magnitude;
      },
      [&](std::size_t c) { return reach_[c] <= longest ? std::abs(rate_[c]) : 0.0; }, fastest);
}

void ActiveSetSimplex::load_edge(int position) {
  const auto n = static_cast<std::size_t>(variables());
  double* d = &rate_[static_cast<std::size_t>(rows_.count())];
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = inverse_[i * stride_ + static_cast<std::size_t>(position)];
  }
}

void ActiveSetSimplex::move(double step) {
  for (std::size_t c = 0; c < value_.size(); ++c) value_[c] += step * rate_[c];
}

void ActiveSetSimplex::normal_times_inverse(const ActiveConstraint& c, AlignedVector& out) const {
  // h^T N^{-1} from the sparse normal h: the rows of N^{-1} at h's non-zeros, combined (out
  // has stride_ entries, the padding 0).
  std::fill(out.begin(), out.end(), 0.0);
  const auto add_row = [&](std::size_t i, double h) {
    const double* row = &inverse_[i * stride_];
    const Lanes scale(h);
    for (std::size_t j = 0; j < stride_; j += Lanes::size()) {
      Lanes sum(&out[j], stdx::vector_aligned);
      sum = multiply_add(scale, Lanes(row + j, stdx::vector_aligned), sum);
      sum.copy_to(&out[j], stdx::vector_aligned);
    }
  };
  const double s = c.upper ? -1.0 : 1.0;
  if (c.index < rows_.count()) {
    const auto i = static_cast<std::size_t>(c.index);
    for (int e = rows_.start[i]; e < rows_.start[i + 1]; ++e) {
      add_row(static_cast<std::size_t>(rows_.columns[static_cast<std::size_t>(e)]),
              s * rows_.values[static_cast<std::size_t>(e)]);
    }
  } else {
    add_row(static_cast<std::size_t>(c.index - rows_.count()), s);
  }
}

void ActiveSetSimplex::replace(int position, const ActiveConstraint& blocking, double rate) {
  // Row `position` of N becomes h, the blocking side's normal, with h.d = rate. Sherman-
  // Morrison: N'^{-1} = N^{-1} - d (h^T N^{-1} - e_p^T) / rate.
  const auto n = static_cast<std::size_t>(variables());
  const auto p = static_cast<std::size_t>(position);
  const double* d = &rate_[static_cast<std::size_t>(rows_.count())];
  AlignedVector& f = update_;
  normal_times_inverse(blocking, f);
  f[p] -= 1.0;
  for (double& v : f) v /= rate;
  for (std::size_t i = 0; i < n; ++i) {
    if (d[i] == 0.0) continue;
    double* row = &inverse_[i * stride_];
    const Lanes scale(d[i]);
    for (std::size_t j = 0; j < stride_; j += Lanes::size()) {
      Lanes r(row + j, stdx::vector_aligned);
      r = multiply_add(-scale, Lanes(&f[j], stdx::vector_aligned), r);
      r.copy_to(row + j, stdx::vector_aligned);
    }
  }
  is_active_[static_cast<std::size_t>(active_[p].index)] = 0.0;
  is_active_[static_cast<std::size_t>(blocking.index)] = 1.0;
  active_[p] = blocking;
  fixed_[p] = is_fixed(blocking) ? 1 : 0;
  ++updates_since_refactor_;
  ++pivots_;
}

ActiveSetSimplex::Start ActiveSetSimplex::start_at_box_corner() {
  std::vector<ActiveConstraint> corner;
  for (int j = 0; j < variables(); ++j) {
    const Interval& side = box_[static_cast<std::size_t>(j)];
    corner.push_back({rows_.count() + j, !std::isfinite(side.lo)});
  }
  if (!set_active(corner)) return Start::failed;
  // The corner's normals are +-e_j: the inverse is that diagonal, no factorization needed.
  const auto n = corner.size();
  inverse_.assign(n * stride_, 0.0);
  for (std::size_t j = 0; j < n; ++j) inverse_[j * stride_ + j] = corner[j].upper ? -1.0 : 1.0;
  updates_since_refactor_ = 0;
  recompute_point();
  // Any basis is dual feasible for the sum of its own normals, so the dual simplex can start
  // from the corner with every multiplier 1.
  std::vector<double> multipliers(corner.size(), 1.0);
  return restore_feasibility(multipliers);
}

namespace {

/// How far a constraint's value lies outside its sides, or lanes of them: 0 within the
/// tolerance, and for an active constraint.
template <typename V>
V excess(V lower, V upper, V value, V active) {
  using std::abs;
  using std::max;
  const V tolerance = feasibility_tolerance * (1.0 + abs(value));
  V out = max(lower - value, value - upper);
  if constexpr (std::is_same_v<V, double>) {
    return out > tolerance && active == 0.0 ? out : 0.0;
  } else {
    stdx::where(!(out > tolerance) || active != 0.0, out) = 0.0;
    return out;
  }
}

}  // namespace

bool ActiveSetSimplex::most_violated(ActiveConstraint& side, double& violation) const {
  // The first of the largest excesses, lanes at a time.
  const int c = first_largest(
      value_.size(),
      [this](std::size_t c) {
        return excess(lanes_at(lower_, c), lanes_at(upper_, c), lanes_at(value_, c),
                      lanes_at(is_active_, c));
      },
      [this](std::size_t c) { return excess(lower_[c], upper_[c], value_[c], is_active_[c]); },
      violation);
  if (c < 0) return false;
  const auto i = static_cast<std::size_t>(c);
  side = {c, value_[i] > upper_[i]};
  return true;
}

ActiveSetSimplex::Start ActiveSetSimplex::restore_feasibility(std::vector<double>& multipliers) {
  // Dual simplex: the most violated side joins the active set, and the active constraint
  // that leaves is the one whose multiplier reaches zero first, so that every multiplier of
  // the objective sum(multipliers_w normal_w) stays >= 0.
  const auto n = static_cast<std::size_t>(variables());
  AlignedVector alpha(stride_);  // normal_times_inverse() fills stride_ entries
  for (int pivot = 0; pivot < pivot_limit(); ++pivot) {
    ActiveConstraint violated;
    double violation = 0.0;
    if (!most_violated(violated, violation)) return Start::vertex;
    normal_times_inverse(violated, alpha);  // the new normal over the active ones
    int leaving = -1;
    for (std::size_t w = 0; w < n; ++w) {
      if (alpha[w] <= rate_tolerance || fixed_[w]) continue;
      const auto best = static_cast<std::size_t>(leaving);
      const bool better =
          leaving < 0 || multipliers[w] * alpha[best] < multipliers[best] * alpha[w];
      if (better) leaving = static_cast<int>(w);
    }
    if (leaving < 0) {
      // The violated side is a non-positive combination of the active ones: no point
      // satisfies them all.
      fill_farkas_certificate(violated, alpha);
      return Start::infeasible;
    }
    const auto q = static_cast<std::size_t>(leaving);
    const double theta = multipliers[q] / alpha[q];
    for (std::size_t w = 0; w < n; ++w)
      multipliers[w] = std::max(0.0, multipliers[w] - theta * alpha[w]);
    multipliers[q] = theta;
    // Move along the leaving constraint's edge until the violated side holds.
    load_edge(leaving);
    compute_row_rates();
    move(violation / alpha[q]);
    replace(leaving, violated, alpha[q]);
    if (!refactor_when_due()) return Start::failed;
  }
  return Start::failed;
}

void ActiveSetSimplex::fill_farkas_certificate(const ActiveConstraint& violated,
                                               const AlignedVector& alpha) {
  // h = sum_w alpha_w n_w with alpha_w <= 0, so h + sum_w (-alpha_w) n_w = 0 while the same
  // combination of the sides is positive (the violation). Rows carry their multipliers in y;
  // the rigorous bound takes the bounds' part from the box.
  std::fill(row_duals_.begin(), row_duals_.end(), 0.0);
  auto add = [this](const ActiveConstraint& c, double multiplier) {
    if (c.index < rows_.count()) {
      row_duals_[static_cast<std::size_t>(c.index)] += c.upper ? -multiplier : multiplier;
    }
  };
  add(violated, 1.0);
  for (std::size_t w = 0; w < active_.size(); ++w) add(active_[w], -alpha[w]);
}

double ActiveSetSimplex::value(const LinearObjective& objective) const {
  double sum = 0.0;
  for (const ObjectiveTerm& t : objective) {
    sum += t.coefficient * value_[static_cast<std::size_t>(rows_.count() + t.variable)];
  }
  return sum;
}

ActiveSetSimplex::Outcome ActiveSetSimplex::minimise(const LinearObjective& objective,
                                                     double stop_at) {
  const int max_pivots = pivot_limit();
  int degenerate_steps = 0;
  // The caller narrows the box between LPs, mostly at sides that are not active: then the
  // vertex stays where it is, and the O(n^2) recomputation of it (6 % of the time) is skipped.
  if (refresh_bounds() || active_row_moved_) recompute_point();
  active_row_moved_ = false;
  for (int pivot = 0; pivot <= max_pivots; ++pivot) {
    if (value(objective) <= stop_at) return Outcome::stopped;
    const int w = entering(objective, degenerate_steps >= degenerate_steps_before_bland);
    if (w < 0) {
      // The rank-one updates drift; at an optimum, check that the multipliers still rebuild
      // the objective, and refactor once if not.
      if (dual_residual(objective) <= dual_residual_tolerance || updates_since_refactor_ == 0) {
        fill_row_duals(objective);
        return Outcome::optimal;
      }
      if (!refactor()) return Outcome::failed;
      continue;
    }
    if (pivot == max_pivots) break;
    // Leave constraint w along the edge where every other active constraint stays at
    // equality and w's normal grows at rate 1: d = column w of N^{-1}.
    load_edge(w);
    ActiveConstraint blocking;
    double step = 0.0, rate = 0.0;
    if (!ratio_test(active_[static_cast<std::size_t>(w)].index, blocking, step, rate)) break;
    move(step);
    // The blocking side's normal points into its feasible side, which d leaves: h.d = -rate.
    replace(w, blocking, -rate);
    degenerate_steps = step > 0.0 ? 0 : degenerate_steps + 1;
    if (!refactor_when_due()) return Outcome::failed;
  }
  return Outcome::failed;
}

double ActiveSetSimplex::dual_residual(const LinearObjective& objective) const {
  // max |sum_w lambda_w normal_w - c|.
  const auto n = static_cast<std::size_t>(variables());
  std::vector<double> rebuilt(n, 0.0);
  const Multipliers lambdas = multipliers(objective);
  for (std::size_t w = 0; w < n; ++w)
    add_normal(active_[w], lambdas.scale * lambdas.row[w], rebuilt);
  for (const ObjectiveTerm& t : objective) {
    rebuilt[static_cast<std::size_t>(t.variable)] -= t.coefficient;
  }
  double largest = 0.0;
  for (double r : rebuilt) largest = std::max(largest, std::abs(r));
  return largest;
}

void ActiveSetSimplex::fill_row_duals(const LinearObjective& objective) {
  const auto n = static_cast<std::size_t>(variables());
  std::fill(row_duals_.begin(), row_duals_.end(), 0.0);
  const Multipliers lambdas = multipliers(objective);
  for (std::size_t w = 0; w < n; ++w) {
    const ActiveConstraint& c = active_[w];
    if (c.index >= rows_.count()) continue;  // a bound: the rigorous bound takes it from the box
    // Multipliers of the wrong sign (within the optimality tolerance) become zero: any
    // multipliers give a valid bound, and these would only select the other, maybe infinite,
    // side of their row.
    const double lambda = lambdas.scale * lambdas.row[w];
    const double y = is_fixed(c) ? lambda : std::max(lambda, 0.0);
    row_duals_[static_cast<std::size_t>(c.index)] = c.upper ? -y : y;
  }
}

}  // namespace singc::detail
