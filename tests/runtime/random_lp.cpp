// The random LPs of random_lp.hpp and CLP's answers for them.
#include "random_lp.hpp"

#include <catch2/catch.hpp>

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace singc::test {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

}  // namespace

using detail::ActiveConstraint;

RandomLp random_lp(std::mt19937& rng, int n, int m, int equalities, bool interior) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> slack(0.0, 2.0);
  RandomLp lp;
  for (int j = 0; j < n; ++j) {
    const double lo = unit(rng);
    lp.box.push_back({lo, lo + 0.1 + slack(rng)});
  }
  std::uniform_int_distribution<int> column(0, n - 1);
  for (int i = 0; i < m; ++i) {
    std::vector<Term> terms;
    for (int t = 0; t < 3; ++t) {
      const int c = column(rng);
      if (std::none_of(terms.begin(), terms.end(), [c](const Term& x) { return x.column == c; }))
        terms.push_back({c, unit(rng)});
    }
    double at_corner = 0.0;
    for (const Term& t : terms) {
      const Interval& side = lp.box[t.column];
      at_corner += t.coefficient * (interior ? side.mid() : side.lo);
    }
    if (i < equalities) {
      lp.rows.add(terms, at_corner, at_corner);
    } else {
      const double lo = i % 3 == 0 ? -inf : at_corner - slack(rng);
      const double hi = i % 3 == 1 ? inf : at_corner + slack(rng);
      lp.rows.add(terms, lo, hi);
    }
  }
  return lp;
}

double clp_minimum(const RandomLp& lp, int k, double sign) {
  const int n = static_cast<int>(lp.box.size());
  std::vector<int> lengths;
  for (int i = 0; i < lp.rows.count(); ++i)
    lengths.push_back(lp.rows.start[i + 1] - lp.rows.start[i]);
  const CoinPackedMatrix matrix(
      false, n, lp.rows.count(), static_cast<CoinBigIndex>(lp.rows.values.size()),
      lp.rows.values.data(), lp.rows.columns.data(), lp.rows.start.data(), lengths.data());
  std::vector<double> lo, hi, objective(static_cast<std::size_t>(n), 0.0);
  for (const Interval& side : lp.box) {
    lo.push_back(side.lo);
    hi.push_back(side.hi);
  }
  objective[static_cast<std::size_t>(k)] = sign;
  ClpSimplex clp;
  clp.setLogLevel(0);
  clp.loadProblem(matrix, lo.data(), hi.data(), objective.data(), lp.rows.lower.data(),
                  lp.rows.upper.data());
  clp.dual();
  REQUIRE(clp.isProvenOptimal());
  return clp.objectiveValue();
}

double dual_bound(const RandomLp& lp, int k, double sign, const std::vector<double>& y) {
  std::vector<double> reduced(lp.box.size(), 0.0);
  if (k >= 0) reduced[static_cast<std::size_t>(k)] = sign;
  double total = 0.0;
  for (int i = 0; i < lp.rows.count(); ++i) {
    if (y[i] == 0.0) continue;
    total += y[i] * (y[i] > 0.0 ? lp.rows.lower[i] : lp.rows.upper[i]);
    for (int e = lp.rows.start[i]; e < lp.rows.start[i + 1]; ++e)
      reduced[lp.rows.columns[e]] -= y[i] * lp.rows.values[e];
  }
  for (std::size_t j = 0; j < lp.box.size(); ++j)
    total += std::min(reduced[j] * lp.box[j].lo, reduced[j] * lp.box[j].hi);
  return total;
}

bool feasible(const RandomLp& lp, const std::vector<double>& x, double tolerance) {
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (x[j] < lp.box[j].lo - tolerance || x[j] > lp.box[j].hi + tolerance) return false;
  }
  for (int i = 0; i < lp.rows.count(); ++i) {
    const double a = lp.rows.activity(i, x.data());
    if (a < lp.rows.lower[i] - tolerance || a > lp.rows.upper[i] + tolerance) return false;
  }
  return true;
}

std::vector<ActiveConstraint> lower_corner(const RandomLp& lp) {
  std::vector<ActiveConstraint> active;
  for (int j = 0; j < static_cast<int>(lp.box.size()); ++j)
    active.push_back({lp.rows.count() + j, false});
  return active;
}

}  // namespace singc::test
