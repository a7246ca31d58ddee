// Private to the runtime: a straight segment of a chart's axes proven free of the boundary set,
// for `cuspidal` where the chart has too many axes to pave (a 6R arm's): boxes along it, each
// with det M of one proven sign over it, consecutive ones sharing a point of the segment.
#pragma once

#include "sets/boundary_over_chart.hpp"
#include "sets/quantity_chart.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace singc::detail {

struct FreeSegment {
  /// Points of the axes, the ends first and last, angles continuous (a turn past pi goes on).
  /// Each two consecutive ones lie in one box of `boxes`.
  std::vector<std::vector<double>> waypoints;
  std::size_t boxes = 0;
};

/// A segment from `from` to `to` (points of the axes) on which det M keeps the proven sign
/// `sign` (1 or -1): the short way round first, then with circle axes the long way, shorter
/// tries first. Each try is rejected at the first of a few points where the sign is not
/// `sign`, then covered with boxes (halved where the test is not sharp enough) that the
/// C-space covers whole. So the segment lies in one aspect, and so do its two ends. Nothing
/// when no try is proven.
std::optional<FreeSegment> free_segment(const BoundaryOverChart& tester, const QuantityChart& chart,
                                        const std::vector<double>& from,
                                        const std::vector<double>& to, int sign);

}  // namespace singc::detail
