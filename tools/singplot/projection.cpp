// Projection of result boxes on the chosen axes, with angle wrapping at pi.
#include "projection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "colors.hpp"

namespace singplot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-9;

std::string available_columns(const Result& r) {
  std::string list;
  for (const std::string& c : r.columns) list += (list.empty() ? "" : ", ") + c;
  return list;
}

}  // namespace

bool looks_like_angle(const std::vector<Result>& results, const std::string& name) {
  bool wraps = false;
  for (const Result& r : results) {
    const int c = r.column(name);
    if (c < 0) continue;
    for (const ResultBox& b : r.boxes) {
      const Interval s = b.sides[static_cast<std::size_t>(c)];
      if (s.lo < -kPi - kTolerance || s.lo > kPi + kTolerance) return false;
      if (s.hi - s.lo > 2 * kPi + kTolerance) return false;
      if (s.hi > kPi + kTolerance) wraps = true;
      if (s.lo <= -kPi + kTolerance && s.hi >= kPi - kTolerance) wraps = true;
    }
  }
  return wraps;
}

std::vector<Axis> resolve_axes(const std::vector<Result>& results,
                               const std::vector<std::string>& names,
                               const std::optional<std::vector<std::string>>& angles) {
  std::vector<Axis> axes;
  for (const std::string& name : names) {
    for (const Result& r : results)
      if (r.column(name) < 0)
        throw InputError("no column '" + name + "' in " + r.file +
                         " (available: " + available_columns(r) + ")");
    const bool angle = angles ? std::count(angles->begin(), angles->end(), name) > 0
                              : looks_like_angle(results, name);
    axes.push_back({name, angle});
  }
  return axes;
}

std::vector<Interval> wrap_angle(Interval side) {
  if (side.hi - side.lo >= 2 * kPi) return {{-kPi, kPi}};
  if (side.hi <= kPi) return {side};
  return {{side.lo, kPi}, {-kPi, side.hi - 2 * kPi}};
}

std::vector<ProjectedBox> project(const std::vector<Result>& results, const std::vector<Axis>& axes,
                                  bool degrees) {
  std::vector<ProjectedBox> out;
  for (const Result& r : results) {
    std::vector<std::size_t> columns;
    for (const Axis& a : axes) columns.push_back(static_cast<std::size_t>(r.column(a.name)));
    for (std::size_t row = 0; row < r.boxes.size(); ++row) {
      const ResultBox& b = r.boxes[row];
      // Start from one piece and multiply by each axis's pieces (at most 2 per angle axis).
      std::vector<ProjectedBox> pieces(1);
      pieces[0].types = b.types;
      pieces[0].deciding = deciding_type(b.types);
      pieces[0].component = b.component;
      pieces[0].result = static_cast<std::size_t>(&r - results.data());
      pieces[0].row = row;
      for (std::size_t k = 0; k < axes.size(); ++k) {
        const Interval side = b.sides[columns[k]];
        const std::vector<Interval> parts =
            axes[k].angle ? wrap_angle(side) : std::vector<Interval>{side};
        std::vector<ProjectedBox> next;
        for (const ProjectedBox& p : pieces)
          for (Interval part : parts) {
            if (axes[k].angle && degrees) part = {part.lo * 180 / kPi, part.hi * 180 / kPi};
            ProjectedBox q = p;
            q.sides[k] = part;
            next.push_back(std::move(q));
          }
        pieces = std::move(next);
      }
      for (ProjectedBox& p : pieces) out.push_back(std::move(p));
    }
  }
  return out;
}

Range axis_range(const std::vector<ProjectedBox>& boxes, std::size_t k, const Axis& axis,
                 bool degrees, const std::optional<Range>& limit) {
  if (limit) return *limit;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const ProjectedBox& b : boxes) {
    if (std::isfinite(b.sides[k].lo)) lo = std::min(lo, b.sides[k].lo);
    if (std::isfinite(b.sides[k].hi)) hi = std::max(hi, b.sides[k].hi);
  }
  if (!(lo <= hi)) return {-1, 1};  // no finite bound at all
  const double margin = hi > lo ? 0.04 * (hi - lo) : 1.0;
  Range range{lo - margin, hi + margin};
  if (axis.angle) {
    const double half_turn = degrees ? 180.0 : kPi;
    range.lo = std::max(range.lo, -half_turn);
    range.hi = std::min(range.hi, half_turn);
  }
  return range;
}

}  // namespace singplot
