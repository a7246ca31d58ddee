// Connected components of boxes (see singc/components.hpp): a sweep along one side finds the
// pairs that overlap there, the other sides decide, union-find joins.
#include <singc/components.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "sets/union_find.hpp"

namespace singc {
namespace {

constexpr double kTurn = 2 * M_PI;

using detail::UnionFind;

bool overlap(double alo, double ahi, double blo, double bhi, double tolerance) {
  return alo - tolerance <= bhi && blo - tolerance <= ahi;
}

/// Whether two sides touch within the tolerance: on the line, or on the circle with b turned
/// by a whole turn either way.
bool touch(const Interval& a, const Interval& b, bool angle, double tolerance) {
  if (!angle) return overlap(a.lo, a.hi, b.lo, b.hi, tolerance);
  for (const double shift : {-kTurn, 0.0, kTurn})
    if (overlap(a.lo, a.hi, b.lo + shift, b.hi + shift, tolerance)) return true;
  return false;
}

/// The side to sweep along: a coordinate if there is one (no wrap), the widest spread of
/// them; else side 0, an angle, swept with copies of the boxes near the seam.
std::size_t sweep_side(const std::vector<std::vector<Interval>>& boxes,
                       const std::vector<bool>& angle) {
  std::size_t best = 0;
  double spread = -1;
  for (std::size_t k = 0; k < angle.size(); ++k) {
    if (angle[k]) continue;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& box : boxes) {
      lo = std::min(lo, box[k].lo);
      hi = std::max(hi, box[k].hi);
    }
    if (hi - lo > spread) {
      spread = hi - lo;
      best = k;
    }
  }
  return best;
}

/// One box's interval on the sweep side, perhaps turned by a whole turn.
struct Entry {
  double lo, hi;
  std::size_t box;
};

}  // namespace

std::vector<int> connected_components(const std::vector<std::vector<Interval>>& boxes,
                                      const std::vector<bool>& angle, double tolerance) {
  for (const auto& box : boxes)
    if (box.size() != angle.size())
      throw std::invalid_argument("connected_components: a box with another number of sides");
  if (boxes.empty()) return {};
  const std::size_t side = angle.empty() ? 0 : sweep_side(boxes, angle);
  const bool wraps = !angle.empty() && angle[side];
  std::vector<Entry> entries;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const Interval& s = angle.empty() ? Interval{0, 0} : boxes[b][side];
    entries.push_back({s.lo, s.hi, b});
    // Near the seam, a turned copy meets the boxes on the other side of it.
    if (wraps && s.hi + tolerance >= M_PI) entries.push_back({s.lo - kTurn, s.hi - kTurn, b});
    if (wraps && s.lo - tolerance <= -M_PI) entries.push_back({s.lo + kTurn, s.hi + kTurn, b});
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.lo < b.lo; });
  UnionFind components(boxes.size());
  // The sweep: `open` holds the entries whose sweep interval may still meet the next one's.
  std::vector<const Entry*> open;
  for (const Entry& e : entries) {
    std::erase_if(open, [&](const Entry* o) { return o->hi + tolerance < e.lo; });
    for (const Entry* o : open) {
      if (o->box == e.box || components.find(o->box) == components.find(e.box)) continue;
      bool all = true;
      for (std::size_t k = 0; all && k < angle.size(); ++k)
        all = touch(boxes[o->box][k], boxes[e.box][k], angle[k], tolerance);
      if (all) components.join(o->box, e.box);
    }
    open.push_back(&e);
  }
  std::vector<int> id(boxes.size(), -1), renamed(boxes.size(), -1);
  int next = 0;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const std::size_t root = components.find(b);
    if (renamed[root] < 0) renamed[root] = next++;
    id[b] = renamed[root];
  }
  return id;
}

}  // namespace singc
