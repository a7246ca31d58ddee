// Boxes: one interval per solver variable, the objects that branch-and-prune refines.
#pragma once

#include <singc/interval.hpp>

#include <cstddef>
#include <vector>

namespace singc {

/// An interval per solver variable, in the system's variable order.
using Box = std::vector<Interval>;

/// True when some side of the box is empty (lo > hi or NaN).
bool is_empty(const Box& box);

/// True when the point (one value per variable) lies in the box.
bool contains(const Box& box, const std::vector<double>& point);

/// True when every side of `inner` lies in the same side of `outer` (boxes of equal size).
bool is_subset(const Box& inner, const Box& outer);

/// Orders boxes of equal size side by side: by side 0's lower end, then its upper end, then
/// side 1's, ... (a strict weak order when no side is NaN): a sort key that threads cannot
/// change.
bool side_by_side_less(const Box& a, const Box& b);

/// Width of the widest side among the variables listed in `primary` (0 when there are none).
double max_primary_width(const Box& box, const std::vector<int>& primary);

/// Index (into the box) of the widest side among `primary`; the first one on ties, -1 if none.
int largest_primary_side(const Box& box, const std::vector<int>& primary);

}  // namespace singc
