// Builds the --html page: the boxes grouped by colour, placed in the unit cube, thinned when
// too many, encoded as base64 typed arrays, and poured with three.js into html/viewer.html.
#include "html_view.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "decorations.hpp"
#include "shading.hpp"

namespace singplot {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the page reads its typed arrays as little-endian");

/// Boxes thinner than this (in the unit cube, 2 wide) are widened around their centre, so a
/// small sigma's boxes stay visible, as the pictures' --min-box does.
constexpr double kMinSide = 0.008;

std::string base64(const void* data, std::size_t size) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t a = bytes[i];
    const std::uint32_t b = i + 1 < size ? bytes[i + 1] : 0;
    const std::uint32_t c = i + 2 < size ? bytes[i + 2] : 0;
    const std::uint32_t n = (a << 16) | (b << 8) | c;
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < size ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < size ? kDigits[n & 63] : '=';
  }
  return out;
}

template <class T>
std::string encode(const std::vector<T>& values) {
  return base64(values.data(), values.size() * sizeof(T));
}

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || text.str().empty())
    throw std::runtime_error("cannot read " + what + " at " + path +
                             " (the page inlines Debian's libjs-three: apt-get install "
                             "libjs-three, or run tools/install-dependencies.sh)");
  return text.str();
}

/// JSON inside a <script> element must not hold "</script" or "<!--": every '<' (which JSON
/// has only inside strings) is written as the escape \u003c, which JSON reads back as '<'.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

/// Fills the template's markers in the order they appear, each searched after the text
/// put in before it, so no inlined text (a title, three.js) can be taken for a marker.
std::string fill(const std::string& page,
                 const std::vector<std::pair<std::string, std::string>>& markers) {
  std::string out;
  std::size_t from = 0;
  for (const auto& [marker, text] : markers) {
    const std::size_t at = page.find(marker, from);
    if (at == std::string::npos) throw std::logic_error("viewer template lacks " + marker);
    out.append(page, from, at - from);
    out += text;
    from = at + marker.size();
  }
  out.append(page, from, std::string::npos);
  return out;
}

/// One colour of the page: the boxes of one deciding type (or component), as drawn.
struct Group {
  std::string name;
  std::vector<const ProjectedBox*> boxes;  // all of them (an angle box wrapped at pi: its pieces)
  std::size_t stride = 1;                  // every stride-th is shown
  std::size_t first = 0;                   // its first shown box among all groups' shown ones
  std::size_t rows = 0, shown_rows = 0;    // the files' boxes among them: all, and shown
  std::size_t shown() const { return (boxes.size() + stride - 1) / stride; }
};

/// The groups in drawing order (least specific first, as the pictures' legend).
std::vector<Group> group_boxes(const Plot& plot) {
  std::vector<Group> groups;
  std::map<std::string, std::size_t> index;
  for (const ProjectedBox* b : drawing_order(plot.boxes)) {
    auto [it, added] = index.emplace(b->deciding, groups.size());
    if (added) groups.push_back({b->deciding, {}});
    groups[it->second].boxes.push_back(b);
  }
  return groups;
}

/// The result rows among every stride-th of `boxes`: a box wrapped at pi is drawn as pieces,
/// and the reader counts boxes as the file does.
std::size_t distinct_rows(const std::vector<const ProjectedBox*>& boxes, std::size_t stride) {
  std::vector<std::pair<std::size_t, std::size_t>> keys;
  for (std::size_t i = 0; i < boxes.size(); i += stride)
    keys.emplace_back(boxes[i]->result, boxes[i]->row);
  std::sort(keys.begin(), keys.end());
  return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

/// One stride per group so that about `budget` of the `sizes` are taken in all: groups of at
/// most `whole` (the rarer types, often the ones looked for) whole, while they take at most
/// half the budget; the others, or all when the small ones are too many, one in k.
std::vector<std::size_t> strides_within(const std::vector<std::size_t>& sizes, std::size_t budget,
                                        std::size_t whole) {
  std::size_t small = 0, total = 0;
  for (const std::size_t n : sizes) {
    total += n;
    if (n <= whole) small += n;
  }
  std::vector<std::size_t> strides(sizes.size(), 1);
  if (total <= budget) return strides;
  const bool keep_small = small <= budget / 2;
  const std::size_t thinned = keep_small ? total - small : total;
  const std::size_t room = std::max<std::size_t>(keep_small ? budget - small : budget, 1);
  const std::size_t stride = (thinned + room - 1) / room;
  for (std::size_t g = 0; g < sizes.size(); ++g)
    if (!keep_small || sizes[g] > whole) strides[g] = stride;
  return strides;
}

/// Thins the groups to about `max_shown` boxes, counts their rows, and says so: "" when none
/// is thinned.
std::string thin(std::vector<Group>& groups, std::size_t max_shown) {
  std::vector<std::size_t> sizes;
  for (const Group& g : groups) sizes.push_back(g.boxes.size());
  const std::vector<std::size_t> strides = strides_within(sizes, max_shown, 1000);
  std::vector<std::string> thinned;
  std::size_t stride = 1, shown = 0, total = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    Group& group = groups[g];
    group.stride = strides[g];
    if (group.stride > 1) {
      stride = group.stride;
      thinned.push_back(group.name);
    }
    group.rows = distinct_rows(group.boxes, 1);
    group.shown_rows = group.stride > 1 ? distinct_rows(group.boxes, group.stride) : group.rows;
    shown += group.shown_rows;
    total += group.rows;
  }
  if (thinned.empty()) return "";
  std::string names;
  const std::size_t listed = std::min<std::size_t>(thinned.size(), 4);
  for (std::size_t i = 0; i < listed; ++i)
    names += (i == 0 ? "" : i + 1 == thinned.size() ? " and " : ", ") + thinned[i];
  if (thinned.size() > listed) names += " and " + std::to_string(thinned.size() - listed) + " more";
  return "Showing " + std::to_string(shown) + " of " + std::to_string(total) + " boxes: one in " +
         std::to_string(stride) + " of " + names +
         ", the small ones drawn larger to close the gaps, for display only (the result files "
         "have them all).";
}

/// Side k of a box in the unit cube: centre and width (at least `min_side`), infinite ends
/// clamped to the frame.
std::pair<double, double> cube_side(const Interval& side, const Range& range, double min_side) {
  auto to_cube = [&](double v, double fallback) {
    const double n = 2 * (v - range.lo) / (range.hi - range.lo) - 1;
    return std::isnan(n) ? fallback : std::clamp(n, -1.05, 1.05);
  };
  const double lo = to_cube(side.lo, -1), hi = to_cube(side.hi, 1);
  return {(lo + hi) / 2, std::max(hi - lo, min_side)};
}

/// Whether a group's shown boxes (six floats each: centre, widths) are points on the page: they
/// gather into clusters (boxes within kMarkerGap of each other) each at most kMarkerSide across,
/// as the pictures' markers do in pixels. One wider cluster makes the group a curve or surface
/// at the page's scale, whose small clusters are pieces of it cut off by other types.
bool point_set(const float* shown, std::size_t count) {
  constexpr std::size_t kMostPoints = 2000;  // the clusters are found pair by pair
  constexpr float kMarkerGap = 0.004f, kMarkerSide = 0.03f;
  if (count == 0 || count > kMostPoints) return false;
  std::vector<std::size_t> parent(count);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto root = [&parent](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const auto touch = [shown](std::size_t a, std::size_t b) {
    for (int k = 0; k < 3; ++k) {
      const float* p = shown + 6 * a;
      const float* q = shown + 6 * b;
      if (std::abs(p[k] - q[k]) > (p[k + 3] + q[k + 3]) / 2 + kMarkerGap) return false;
    }
    return true;
  };
  for (std::size_t a = 0; a < count; ++a)
    for (std::size_t b = a + 1; b < count; ++b)
      if (touch(a, b)) parent[root(a)] = root(b);
  std::map<std::size_t, std::array<float, 6>> extent;  // per cluster: lo (3), hi (3)
  for (std::size_t i = 0; i < count; ++i) {
    const float* b = shown + 6 * i;
    auto [it, added] = extent.try_emplace(root(i));
    for (int k = 0; k < 3; ++k) {
      const float lo = b[k] - b[k + 3] / 2, hi = b[k] + b[k + 3] / 2;
      it->second[k] = added ? lo : std::min(it->second[k], lo);
      it->second[k + 3] = added ? hi : std::max(it->second[k + 3], hi);
    }
  }
  float widest = 0;
  for (const auto& entry : extent)
    for (int k = 0; k < 3; ++k) widest = std::max(widest, entry.second[k + 3] - entry.second[k]);
  return widest <= kMarkerSide;
}

struct RowTable {
  std::vector<float> values;
  std::vector<std::uint32_t> start, line;
  std::vector<std::uint16_t> result, types;
  std::vector<std::int32_t> component;
  std::vector<std::string> type_lists;
  std::map<std::string, std::uint16_t> type_index;
  std::unordered_map<std::uint64_t, std::uint32_t> index;  // (result, row) -> entry

  /// The entry of a box's row, added on first use: every column of its result.
  std::uint32_t entry(const ProjectedBox& b, const std::vector<Result>& results) {
    const std::uint64_t key = (static_cast<std::uint64_t>(b.result) << 40) | b.row;
    auto [it, added] = index.emplace(key, static_cast<std::uint32_t>(start.size()));
    if (!added) return it->second;
    const ResultBox& box = results[b.result].boxes[b.row];
    start.push_back(static_cast<std::uint32_t>(values.size()));
    for (const Interval& s : box.sides) {
      values.push_back(static_cast<float>(s.lo));
      values.push_back(static_cast<float>(s.hi));
    }
    line.push_back(static_cast<std::uint32_t>(b.row + 1));
    result.push_back(static_cast<std::uint16_t>(b.result));
    component.push_back(b.component);
    std::string joined;
    for (const std::string& t : box.types) joined += (joined.empty() ? "" : ", ") + t;
    auto [t, new_list] = type_index.emplace(joined, static_cast<std::uint16_t>(type_lists.size()));
    if (new_list) {
      // The page holds a box's types as a 16-bit index into these lists.
      if (type_lists.size() == 65535)
        throw InputError("--html shows at most 65535 distinct lists of types");
      type_lists.push_back(joined);
    }
    types.push_back(t->second);
    return it->second;
  }
};

/// The surface normals of one group's shown boxes (centres then widths, six floats a box),
/// times 127 as the page reads them; 0 where the group makes no surface there.
void add_normals(const float* shown, std::size_t count, std::vector<std::int8_t>& normals) {
  std::vector<Vec3> centres(count);
  std::vector<double> sides(count);
  for (std::size_t i = 0; i < count; ++i) {
    const float* b = shown + 6 * i;
    centres[i] = {b[0], b[1], b[2]};
    sides[i] = std::max({b[3], b[4], b[5]});
  }
  // The page's cube is about 500 pixels across: 250 a unit.
  const double pixels_per_unit = 250;
  for (const LocalFrame& f :
       box_frames(centres, std::move(sides), pixels_per_unit, kMinSide * pixels_per_unit))
    for (std::size_t k = 0; k < 3; ++k)
      normals.push_back(f.shape == LocalShape::surface
                            ? static_cast<std::int8_t>(std::lround(127 * f.direction[k]))
                            : std::int8_t{0});
}

/// The linkage at up to max_drawn of the shown boxes: every box of the small groups (a point
/// set, a rare type), one in k of the others; the pictures and the rows they are of.
nlohmann::json mechanism_pictures(const std::vector<Group>& groups,
                                  const std::vector<std::uint32_t>& box_row, const RowTable& rows,
                                  const HtmlOptions& options) {
  std::vector<std::size_t> sizes;
  for (const Group& g : groups) sizes.push_back(g.shown());
  const std::vector<std::size_t> strides = strides_within(sizes, options.max_drawn, 50);
  std::vector<std::uint32_t> entries;
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t i = 0; i < groups[g].shown(); i += strides[g])
      entries.push_back(box_row[groups[g].first + i]);
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  std::vector<BoxRef> boxes;
  for (const std::uint32_t e : entries)
    boxes.push_back({rows.result[e], rows.line[e] - std::size_t{1}});
  return {{"pictures", options.draw_boxes(boxes)},
          {"rows", entries},
          {"drawn", entries.size()},
          {"width", options.mechanism_width},
          {"height", options.mechanism_height}};
}

nlohmann::json ticks_of(const Plot& plot) {
  nlohmann::json ticks = nlohmann::json::array();
  for (std::size_t k = 0; k < plot.axes.size(); ++k) {
    const Range& r = plot.ranges[k];
    nlohmann::json axis = nlohmann::json::array();
    for (double v : nice_ticks(r, 5))
      axis.push_back({2 * (v - r.lo) / (r.hi - r.lo) - 1, tick_label(v, r)});
    ticks.push_back(axis);
  }
  return ticks;
}

nlohmann::json page_data(const Plot& plot, const std::vector<Result>& results,
                         const HtmlOptions& options) {
  if (results.size() > 65535) throw InputError("--html reads at most 65535 result files");
  std::vector<Group> groups = group_boxes(plot);
  const std::string thinned = thin(groups, options.max_shown);
  const std::string note = plot.boxes.empty() ? "The result files hold no boxes." : thinned;
  const std::size_t dims = plot.axes.size();
  std::vector<float> boxes;
  std::vector<std::uint32_t> box_row;
  std::vector<std::int8_t> normals;
  RowTable rows;
  nlohmann::json group_list = nlohmann::json::array();
  for (Group& g : groups) {
    g.first = box_row.size();
    // A shown box of a thinned surface stands for `stride` boxes: sqrt(stride) times the
    // least side covers their area.
    const double min_side = kMinSide * std::sqrt(static_cast<double>(g.stride));
    for (std::size_t i = 0; i < g.boxes.size(); i += g.stride) {
      const ProjectedBox& b = *g.boxes[i];
      std::array<double, 3> centre{}, width{kMinSide, kMinSide, kMinSide};
      for (std::size_t k = 0; k < dims; ++k)
        std::tie(centre[k], width[k]) = cube_side(b.sides[k], plot.ranges[k], min_side);
      boxes.insert(boxes.end(), centre.begin(), centre.end());
      boxes.insert(boxes.end(), width.begin(), width.end());
      box_row.push_back(rows.entry(b, results));
    }
    const float* shown = boxes.data() + 6 * g.first;
    add_normals(shown, g.shown(), normals);
    group_list.push_back({{"name", g.name},
                          {"color", hex_rgb(plot.palette.color(g.name))},
                          {"count", g.rows},
                          {"shown", g.shown()},
                          {"shown_boxes", g.shown_rows},
                          {"markers", point_set(shown, g.shown())}});
  }
  std::size_t total_rows = 0;
  for (const Group& g : groups) total_rows += g.rows;  // a row has one deciding type
  nlohmann::json mechanism = nullptr;
  if (options.draw_boxes) mechanism = mechanism_pictures(groups, box_row, rows, options);
  nlohmann::json sources = nlohmann::json::array();
  for (const Result& r : results) sources.push_back({{"file", r.file}, {"columns", r.columns}});
  nlohmann::json axes = nlohmann::json::array(), axis_columns = nlohmann::json::array();
  for (const Axis& a : plot.axes) {
    axes.push_back(axis_label(a, plot.degrees));
    axis_columns.push_back(a.name);
  }
  return {{"title", plot.title},
          {"note", note},
          {"dims", dims},
          {"view", {plot.azimuth, plot.elevation}},
          {"axes", axes},
          {"axis_columns", axis_columns},
          {"ticks", ticks_of(plot)},
          {"groups", group_list},
          {"total", total_rows},
          {"boxes", encode(boxes)},
          {"box_row", encode(box_row)},
          {"normals", encode(normals)},
          {"rows",
           {{"values", encode(rows.values)},
            {"start", encode(rows.start)},
            {"line", encode(rows.line)},
            {"result", encode(rows.result)},
            {"types", encode(rows.types)},
            {"component", encode(rows.component)}}},
          {"type_lists", rows.type_lists},
          {"mechanism", mechanism},
          {"sources", sources}};
}

}  // namespace

std::string html_page(const Plot& plot, const std::vector<Result>& results,
                      const HtmlOptions& options) {
  return fill(
      viewer_template(),
      {{"@TITLE@", escape_markup(plot.title)},
       {"@THREE_JS@", read_text(SINGPLOT_THREE_JS, "three.js")},
       {"@ORBIT_CONTROLS_JS@", read_text(SINGPLOT_ORBIT_CONTROLS_JS, "three.js's OrbitControls")},
       // Names and titles are the user's bytes: invalid UTF-8 becomes U+FFFD, not an error.
       {"@DATA@",
        script_safe(page_data(plot, results, options)
                        .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))}});
}

void write_page(const std::string& path, const std::string& page) {
  std::ofstream out(path, std::ios::binary);
  out << page;
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

}  // namespace singplot
