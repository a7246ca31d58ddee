// Finding point-like groups of boxes on the page (union-find over a grid of the page's pixels)
// and drawing their markers.
#include "markers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <unordered_map>
#include <utility>

#include "decorations.hpp"

namespace singplot {
namespace {

/// Footprints this many pixels apart still touch: anti-aliasing and rounding leave such gaps
/// between boxes that touch in the data.
constexpr double kGap = 1.0;
/// A group this wide or high makes its type a curve or surface on the plot.
constexpr double kCurveExtent = 4 * kMarkerDiameter;
constexpr double kOutline = 1.2;

PixelRect merged(const PixelRect& a, const PixelRect& b) {
  return {std::min(a.left, b.left), std::min(a.top, b.top), std::max(a.right, b.right),
          std::max(a.bottom, b.bottom)};
}

bool large(const PixelRect& r, double extent) {
  return r.right - r.left >= extent || r.bottom - r.top >= extent;
}

/// Union-find over footprints that keeps each group's extent on the page.
class Groups {
 public:
  explicit Groups(std::vector<PixelRect> rects)
      : extent_(std::move(rects)), parent_(extent_.size()) {
    for (std::size_t i = 0; i < parent_.size(); ++i) parent_[i] = i;
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];  // path halving
    return i;
  }
  /// Joins the groups of a and b; returns the joined group's extent.
  const PixelRect& unite(std::size_t a, std::size_t b) {
    const std::size_t ra = find(a), rb = find(b);
    if (ra != rb) {
      parent_[ra] = rb;
      extent_[rb] = merged(extent_[ra], extent_[rb]);
    }
    return extent_[rb];
  }
  const PixelRect& extent(std::size_t root) const { return extent_[root]; }

 private:
  std::vector<PixelRect> extent_;  // valid at roots
  std::vector<std::size_t> parent_;
};

/// The pixels [x0, x1) x [y0, y1) a footprint widened by kGap covers, clipped to the page.
struct PixelSpan {
  int x0, x1, y0, y1;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

PixelSpan span(const PixelRect& r, int width, int height) {
  const auto clip = [](double v, int hi) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi)));
  };
  return {clip(std::floor(r.left - kGap), width), clip(std::ceil(r.right + kGap), width),
          clip(std::floor(r.top - kGap), height), clip(std::ceil(r.bottom + kGap), height)};
}

/// The page's pixels that footprints of one type cover, each with the footprint painted there
/// first; cleared between types. Held sparsely: a few boxes on a page of 20000 x 20000 points
/// need no grid of 1.6 GB, and a curve's type stops at its first long group.
class PixelOwners {
 public:
  PixelOwners(int width, int height) : width_(width), height_(height) {}

  PixelSpan span_of(const PixelRect& r) const { return span(r, width_, height_); }

  /// Paints footprint m over `s`, joining it with every footprint painted there before.
  /// Stops and returns false as soon as a group grows to a curve's extent.
  bool paint(const PixelSpan& s, std::size_t m, Groups& groups) {
    for (int y = s.y0; y < s.y1; ++y)
      for (int x = s.x0; x < s.x1; ++x) {
        const auto [it, first] = owner_.try_emplace(key(x, y), m);
        if (!first && large(groups.unite(it->second, m), kCurveExtent)) return false;
      }
    return true;
  }
  void clear() { owner_.clear(); }

 private:
  static std::uint64_t key(int x, int y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 32) |
           static_cast<std::uint32_t>(x);
  }
  int width_, height_;
  std::unordered_map<std::uint64_t, std::size_t> owner_;
};

/// The markers of one type's footprints (`members` index `footprints`).
std::vector<Marker> markers_of_type(const std::vector<Footprint>& footprints,
                                    const std::vector<std::size_t>& members, PixelOwners& page) {
  std::vector<PixelRect> rects;
  rects.reserve(members.size());
  for (const std::size_t i : members) {
    if (large(footprints[i].rect, kCurveExtent)) return {};  // a curve's box: no need to group
    rects.push_back(footprints[i].rect);
  }
  Groups groups(rects);
  std::vector<PixelSpan> spans;
  spans.reserve(members.size());
  bool curve = false;
  for (std::size_t m = 0; m < members.size() && !curve; ++m) {
    spans.push_back(page.span_of(rects[m]));
    curve = !page.paint(spans.back(), m, groups);
  }
  page.clear();
  if (curve) return {};
  std::vector<Marker> markers;
  for (std::size_t m = 0; m < members.size(); ++m) {
    if (spans[m].empty() || groups.find(m) != m) continue;  // off the page, or not a root
    const PixelRect& e = groups.extent(m);
    if (!large(e, kMarkerDiameter))
      markers.push_back({(e.left + e.right) / 2, (e.top + e.bottom) / 2,
                         std::string(footprints[members.front()].type)});
  }
  return markers;
}

}  // namespace

std::vector<Marker> point_markers(const std::vector<Footprint>& footprints, int width, int height) {
  if (width <= 0 || height <= 0) return {};
  std::map<std::string_view, std::vector<std::size_t>> by_type;
  for (std::size_t i = 0; i < footprints.size(); ++i) by_type[footprints[i].type].push_back(i);
  PixelOwners page(width, height);
  std::vector<Marker> markers;
  for (const auto& entry : by_type) {
    const auto found = markers_of_type(footprints, entry.second, page);
    markers.insert(markers.end(), found.begin(), found.end());
  }
  std::stable_sort(markers.begin(), markers.end(), [](const Marker& a, const Marker& b) {
    return type_rank(a.type) < type_rank(b.type);
  });
  return markers;
}

void draw_markers(cairo_t* cr, const std::vector<Marker>& markers, const Palette& palette) {
  cairo_save(cr);
  cairo_set_line_width(cr, kOutline);
  for (const Marker& m : markers) {
    const Rgb c = palette.color(m.type);
    cairo_new_path(cr);
    cairo_arc(cr, m.x, m.y, (kMarkerDiameter - kOutline) / 2, 0, 2 * std::numbers::pi);
    set_rgb(cr, c);
    cairo_fill_preserve(cr);
    if (c.r + c.g + c.b < 0.3)
      cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    else
      set_rgb(cr, c, 0.35);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

}  // namespace singplot
