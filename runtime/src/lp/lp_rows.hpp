// The rows of a shrink pass's LP in compressed row form, shared by CLP's loader, the
// active-set simplex and the rigorous dual bound.
#pragma once

#include <cstddef>
#include <vector>

namespace singc::detail {

/// lower <= A x <= upper, row by row: the system's equations, its inequalities, then the cuts.
struct LpRows {
  std::vector<int> start{0};  ///< row i's terms are [start[i], start[i + 1])
  std::vector<int> columns;
  std::vector<double> values;
  std::vector<double> lower;
  std::vector<double> upper;

  template <typename Terms>
  void add(const Terms& terms, double lo, double hi) {
    for (const auto& t : terms) {
      columns.push_back(t.column);
      values.push_back(t.coefficient);
    }
    start.push_back(static_cast<int>(columns.size()));
    lower.push_back(lo);
    upper.push_back(hi);
  }
  int count() const { return static_cast<int>(lower.size()); }

  /// Row i times x.
  double activity(int i, const double* x) const {
    double sum = 0.0;
    const auto row = static_cast<std::size_t>(i);
    for (auto e = static_cast<std::size_t>(start[row]);
         e < static_cast<std::size_t>(start[row + 1]); ++e) {
      sum += values[e] * x[static_cast<std::size_t>(columns[e])];
    }
    return sum;
  }
};

}  // namespace singc::detail
