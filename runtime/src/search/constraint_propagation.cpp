// HC4-style constraint propagation (Benhamou et al. 1999), the contractor run before every LP
// pass: each row's terms narrowed by the others, each square's and product's operands by their
// result, the definitions forward again, until no side narrows by a twentieth. Cheap next to an
// LP, and on wide boxes, where the relaxations are loose, it removes much of what the LPs would
// search: the 2-DOF manipulator's RI at sigma 0.01, 6751 boxes processed instead of 11057
// (docs/performance.md).
#include <singc/solver.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace singc {
namespace {

// Rounds until no side narrows by more than kSignificant of its width: 2 rounds gave 331861
// LPs on that RI, 4 307918, 10 290289 in more time; this rule 293682 in the least.
constexpr int kMaxRounds = 8;
constexpr double kSignificant = 0.05;
constexpr double kSlack = 1e-12;
constexpr double kTiny = 1e-300;

// Rounded outward, except where the operation is exact (checked by the error-free transforms
// TwoSum and FMA): a bound of 0 stays 0, where stepping it would write sides like
// [-1.5e-323, 0] into the results after a few rounds.
bool exact_sum(double a, double b, double s) {
  const double b_part = s - a;
  return (a - (s - b_part)) + (b - b_part) == 0.0;
}
double add_down(double a, double b) {
  const double s = a + b;
  return exact_sum(a, b, s) ? s : rounding::down(s);
}
double add_up(double a, double b) {
  const double s = a + b;
  return exact_sum(a, b, s) ? s : rounding::up(s);
}
/// Whether p, the rounded a b, is the exact product (a normal result, or a zero factor).
bool exact_product(double a, double b, double p) {
  return a == 0.0 || b == 0.0 ||
         (std::abs(p) >= std::numeric_limits<double>::min() && std::fma(a, b, -p) == 0.0);
}
/// Whether q, the rounded n / d, is the exact quotient.
bool exact_quotient(double n, double d, double q) {
  return n == 0.0 ||
         (std::abs(q) >= std::numeric_limits<double>::min() && std::fma(q, d, -n) == 0.0);
}

/// c x for a point c, rounded outward.
Interval scaled(double c, Interval x) {
  double lo = c * x.lo, hi = c * x.hi;
  bool lo_exact = exact_product(c, x.lo, lo), hi_exact = exact_product(c, x.hi, hi);
  if (lo > hi) {
    std::swap(lo, hi);
    std::swap(lo_exact, hi_exact);
  }
  if (std::isnan(lo) || std::isnan(hi)) return Interval::entire();
  return {lo_exact ? lo : rounding::down(lo), hi_exact ? hi : rounding::up(hi)};
}

/// num / den for a den without 0, outward rounded; the whole line otherwise.
Interval divide(Interval num, Interval den) {
  if (!(den.lo > 0.0 || den.hi < 0.0)) return Interval::entire();
  double lo = Interval::entire().hi, hi = Interval::entire().lo;
  for (const double n : {num.lo, num.hi}) {
    for (const double d : {den.lo, den.hi}) {
      const double q = n / d;
      if (std::isnan(q)) return Interval::entire();
      const bool exact = exact_quotient(n, d, q);
      lo = std::min(lo, exact ? q : rounding::down(q));
      hi = std::max(hi, exact ? q : rounding::up(q));
    }
  }
  return {lo, hi};
}

/// The root's bounds, rounded outward unless exact.
double sqrt_down(double y) {
  const double r = std::sqrt(y);
  return std::fma(r, r, -y) == 0.0 ? r : rounding::down(r);
}
double sqrt_up(double y) {
  const double r = std::sqrt(y);
  return std::fma(r, r, -y) == 0.0 ? r : rounding::up(r);
}

/// x narrowed to q, widened by kSlack of each bound's magnitude: the LPs keep a margin as
/// well, and without one a point computed in floating point on a turning point of a curve, an
/// ulp outside it, was cut off (a bound of 0 stays 0).
bool narrow(Interval& x, Interval q) {
  // A bound below kTiny that is not 0 comes from rounding near a true 0: it is moved out to
  // kTiny, as subnormal bounds like 2e-323 are more than some readers take (C++'s stod).
  q = {q.lo - kSlack * std::abs(q.lo), q.hi + kSlack * std::abs(q.hi)};
  if (q.lo != 0.0 && std::abs(q.lo) < kTiny) q.lo = -kTiny;
  if (q.hi != 0.0 && std::abs(q.hi) < kTiny) q.hi = kTiny;
  // + 0.0 turns a bound of -0 (an exact 0 / negative quotient) into 0, as results print it.
  x = intersect(x, Interval{q.lo + 0.0, q.hi + 0.0});
  return !x.is_empty();
}

/// HC4's backward step over the linear equations and inequalities, the squares and the
/// products: each variable of a row narrowed to what the row's other terms leave it, x of y = x^2
/// to +-sqrt(y), each factor of z = x y to z over the other. False when a side becomes empty.
bool propagate_backward(const QuadraticSystem& system, Box& box) {
  auto at = [&box](int i) -> Interval& { return box[static_cast<std::size_t>(i)]; };
  for (const LinearRow& row : system.equations) {
    double lo = -row.rhs, hi = -row.rhs;  // sum - rhs, rounded outward
    for (const LinearTerm& t : row.terms) {
      const Interval v = scaled(t.coefficient, at(t.column));
      lo = add_down(lo, v.lo);
      hi = add_up(hi, v.hi);
    }
    if (!std::isfinite(lo) || !std::isfinite(hi)) continue;
    for (const LinearTerm& t : row.terms) {
      const Interval v = scaled(t.coefficient, at(t.column));
      // a_j x_j = -(the others - rhs): the others' enclosure is the sum's without this term.
      const Interval others{add_down(lo, -v.lo), add_up(hi, -v.hi)};
      if (!narrow(at(t.column), divide(-others, Interval(t.coefficient)))) return false;
    }
  }
  for (const LinearRow& row : system.inequalities) {
    double hi = 0.0;  // the row's largest value, rounded up
    for (const LinearTerm& t : row.terms) hi = add_up(hi, scaled(t.coefficient, at(t.column)).hi);
    if (!std::isfinite(hi)) continue;
    for (const LinearTerm& t : row.terms) {
      // a_j x_j >= rhs - (the others' largest value)
      const double others = add_up(hi, -scaled(t.coefficient, at(t.column)).hi);
      const Interval least{add_down(row.rhs, -others), Interval::entire().hi};
      if (!narrow(at(t.column), divide(least, Interval(t.coefficient)))) return false;
    }
  }
  for (const Square& q : system.squares) {
    const Interval y = at(q.y);
    Interval& x = at(q.x);
    if (y.hi < 0.0) return false;
    const double r = sqrt_up(y.hi) * (1 + kSlack);
    if (!narrow(x, Interval{-r, r})) return false;
    if (y.lo > 0.0) {
      const double s = sqrt_down(y.lo) * (1 - kSlack);
      if (x.lo > -s) x.lo = std::max(x.lo, s);
      if (x.hi < s) x.hi = std::min(x.hi, -s);
    }
    if (x.is_empty()) return false;
  }
  for (const Product& p : system.products) {
    if (!narrow(at(p.x), divide(at(p.z), at(p.y)))) return false;
    if (!narrow(at(p.y), divide(at(p.z), at(p.x)))) return false;
  }
  return true;
}

/// Whether some side of `after` is narrower than its side in `before` by more than `share` of
/// that width.
bool narrowed_by(const Box& before, const Box& after, double share) {
  for (std::size_t i = 0; i < before.size(); ++i) {
    const double w = before[i].width();
    if (std::isfinite(w) && w - after[i].width() > share * w) return true;
  }
  return false;
}

}  // namespace

bool propagate_constraints(const QuadraticSystem& system, Box& box) {
  if (is_empty(box) || !propagate_definitions(system, box)) return false;
  for (int round = 0; round < kMaxRounds; ++round) {
    const Box before = box;
    if (!propagate_backward(system, box) || !propagate_definitions(system, box)) return false;
    if (!narrowed_by(before, box, kSignificant)) break;
  }
  return true;
}

}  // namespace singc
