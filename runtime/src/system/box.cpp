// Small queries on boxes used by the solver and the tests.
#include <singc/box.hpp>

namespace singc {

bool is_empty(const Box& box) {
  for (const Interval& side : box) {
    if (side.is_empty()) return true;
  }
  return false;
}

bool contains(const Box& box, const std::vector<double>& point) {
  if (box.size() != point.size()) return false;
  for (std::size_t i = 0; i < box.size(); ++i) {
    if (!box[i].contains(point[i])) return false;
  }
  return true;
}

bool is_subset(const Box& inner, const Box& outer) {
  if (inner.size() != outer.size()) return false;
  for (std::size_t i = 0; i < inner.size(); ++i) {
    if (!(outer[i].lo <= inner[i].lo && inner[i].hi <= outer[i].hi)) return false;
  }
  return true;
}

bool side_by_side_less(const Box& a, const Box& b) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i].lo != b[i].lo) return a[i].lo < b[i].lo;
    if (a[i].hi != b[i].hi) return a[i].hi < b[i].hi;
  }
  return a.size() < b.size();
}

double max_primary_width(const Box& box, const std::vector<int>& primary) {
  const int i = largest_primary_side(box, primary);
  return i < 0 ? 0.0 : box[static_cast<std::size_t>(i)].width();
}

int largest_primary_side(const Box& box, const std::vector<int>& primary) {
  int best = -1;
  double best_width = -1.0;
  for (int i : primary) {
    const double w = box[static_cast<std::size_t>(i)].width();
    if (w > best_width) {
      best = i;
      best_width = w;
    }
  }
  return best;
}

}  // namespace singc
