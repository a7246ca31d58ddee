// The regions of free boxes on a C-space with loops (charted_regions.hpp): each box charted by
// certify(), its chart's region proven free, pairs joined by a Krawczyk proof of a common point.
#include "sets/charted_regions.hpp"

#include <singc/certify.hpp>
#include <singc/singular_set.hpp>

#include "certify/krawczyk.hpp"
#include "search/parallel_each.hpp"
#include "sets/kernel_matrix.hpp"
#include "sets/union_find.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

namespace singc::detail {
namespace {

bool overlaps(const Box& a, const Box& b, double tolerance) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].hi + tolerance < b[i].lo || b[i].hi + tolerance < a[i].lo) return false;
  return true;
}

Box intersection(const Box& a, const Box& b) {
  Box out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = intersect(a[i], b[i]);
  return out;
}

/// Where two boxes meet: their intersection, and on a side where a gap within the tolerance
/// parts them, the gap.
Box meeting(const Box& a, const Box& b) {
  Box out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Interval common = intersect(a[i], b[i]);
    out[i] = common.is_empty() ? Interval(common.hi, common.lo) : common;
  }
  return out;
}

/// A point of the C-space inside both `a` and `b` (charts' regions), proven: from the middle of
/// `near` (where the two boxes meet), the parameters of the linearisation there held and the
/// other variables found by Newton's method; a Krawczyk test on a small box around that point
/// (its parameters a single point) then proves a solution in it. Its squares follow from the
/// others, so a small box inside both regions' kept sides is inside both regions.
bool common_point(const QuadraticSystem& cspace, const Box& near, const Box& a, const Box& b,
                  const std::vector<int>& parameters = {}) {
  Box point;
  for (const Interval& side : near) {
    if (!std::isfinite(side.lo) || !std::isfinite(side.hi)) return false;
    point.emplace_back(side.mid());
  }
  std::vector<double> start;
  for (const Interval& side : point) start.push_back(side.lo);
  const std::optional<Linearisation> lin = linearise(cspace, start, parameters);
  if (!lin) return false;
  const SubstitutedSystem& form = *lin->form;
  const std::size_t m = lin->unknowns.size();
  // Simplified Newton on the unknowns: the parameters stay at the middle's values.
  for (int step = 0; step < 30; ++step) {
    const std::vector<Interval> residuals = form.residuals(form.values(point));
    double change = 0.0;
    std::vector<double> z(m);
    for (std::size_t i = 0; i < m; ++i) {
      double delta = 0.0;
      for (std::size_t r = 0; r < m; ++r) delta += lin->inverse(i, r) * residuals[r].mid();
      z[i] = point[std::size_t(lin->unknowns[i])].lo - delta;
      change = std::max(change, std::abs(delta));
    }
    for (std::size_t i = 0; i < m; ++i) point[std::size_t(lin->unknowns[i])] = Interval(z[i]);
    if (!(change > 1e-15)) break;
  }
  Box small = point;
  for (const int u : lin->unknowns) {
    Interval& side = small[std::size_t(u)];
    const double r = 1e-9 * (1.0 + std::abs(side.lo));
    side = {side.lo - r, side.hi + r};
  }
  for (const int v : form.kept()) {
    const Interval side = small[std::size_t(v)];
    for (const Box* region : {&a, &b})
      if (!((*region)[std::size_t(v)].lo <= side.lo && side.hi <= (*region)[std::size_t(v)].hi))
        return false;
  }
  small = form.values(std::move(small));
  const std::vector<Interval> image = krawczyk_image(*lin, small, true);
  if (image.size() != m) return false;
  for (std::size_t i = 0; i < m; ++i) {
    const Interval& side = small[std::size_t(lin->unknowns[i])];
    if (!(side.lo < image[i].lo && image[i].hi < side.hi)) return false;
  }
  return true;
}

/// The d kept variables (d the C-space's dimension) whose sides in `overlap` are narrowest for
/// their scale: where two regions meet at one's parameter end, that side is a point, which only
/// a parameter held at it can keep.
std::vector<int> narrowest_sides(const QuadraticSystem& cspace, const Box& overlap) {
  const SubstitutedSystem form(cspace);
  // A product is always an unknown (it pivots on its own row).
  std::vector<int> kept;
  for (const int v : form.kept())
    if (cspace.variables[std::size_t(v)].kind != VariableKind::product) kept.push_back(v);
  const auto share = [&](int v) {
    const double initial = cspace.initial_box[std::size_t(v)].width();
    return overlap[std::size_t(v)].width() / (std::isfinite(initial) && initial > 0 ? initial : 1);
  };
  std::stable_sort(kept.begin(), kept.end(), [&](int x, int y) { return share(x) < share(y); });
  const std::size_t d = form.kept().size() - std::min(form.kept().size(), form.rows());
  kept.resize(std::min(d, kept.size()));
  return kept;
}

/// The box widened by a share of its width on every side, within the initial box: a box's
/// chart then reaches past it on its parameters too, so two boxes that the set crosses from
/// one to the other at a corner have regions that overlap where it passes (the charts of
/// unwidened boxes met only at that corner, where no common point can be proven).
Box widened(const QuadraticSystem& cspace, Box box) {
  constexpr double kShare = 0.25;
  for (std::size_t v = 0; v < box.size(); ++v) {
    const double pad = kShare * box[v].width();
    box[v] = intersect({box[v].lo - pad, box[v].hi + pad}, cspace.initial_box[v]);
  }
  return box;
}

/// Whether the boundary set has no point in the configurations of `region`.
bool region_free(const QuadraticSystem& cspace, const QuadraticSystem& boundary, const Box& region,
                 const Walls& walls, const KernelMatrix* kernel, const SolverOptions& test,
                 SolverStats& stats) {
  const Box configuration = project_configuration(cspace, region);
  if (!walls.meet(configuration)) return true;
  if (kernel != nullptr) {
    Box box = over_configuration(boundary, configuration);
    if (!propagate_definitions(boundary, box) || kernel->full_rank_over(box)) return true;
  }
  SolverStats work;
  const bool meets = has_solution_within(boundary, configuration, test, work);
  stats.add_counts(work);
  stats.seconds += work.seconds;
  stats.complete = stats.complete && work.complete;
  // A test cut short (a stop) found nothing, which proves nothing.
  return !meets && work.complete;
}

/// The pairs of boxes whose extents on side `side` overlap (a sweep over their lower ends).
template <class Visit>
void sweep_pairs(const std::vector<Interval>& extent, const Visit& visit) {
  std::vector<std::size_t> order(extent.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return extent[a].lo < extent[b].lo; });
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && extent[order[j]].lo <= extent[order[i]].hi; ++j)
      visit(std::min(order[i], order[j]), std::max(order[i], order[j]));
}

}  // namespace

Walls::Walls(const std::vector<Box>& sorted) : boxes(sorted) {
  for (const Box& w : boxes)
    if (!w.empty()) widest = std::max(widest, w[0].width());
}

bool Walls::meet(const Box& box) const {
  if (box.empty()) return !boxes.empty();
  // Only walls whose side 0 starts within `widest` below the box's can reach it (the window
  // widened against the rounding of hi - lo).
  const double low = box[0].lo - widest -
                     4.0 * std::numeric_limits<double>::epsilon() * (std::abs(box[0].lo) + widest);
  const auto first = std::lower_bound(boxes.begin(), boxes.end(), low,
                                      [](const Box& w, double v) { return w[0].lo < v; });
  for (auto it = first; it != boxes.end() && (*it)[0].lo <= box[0].hi; ++it)
    if (overlaps(*it, box, 0.0)) return true;
  return false;
}

FreeRegions join_free_boxes(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                            const std::vector<Box>& free_boxes, const Walls& walls,
                            const KernelMatrix* kernel, const SolverOptions& options,
                            double tolerance) {
  FreeRegions out;
  const std::size_t n = free_boxes.size();
  std::vector<std::optional<Box>> chart(n);
  const SolverOptions test = membership_test_options(options);
  std::vector<SolverStats> work(worker_count(n, options.threads));
  const std::vector<char> done =
      for_each_task(n, options.threads, options.stop, [&](std::size_t k, std::size_t w) {
        const Certificate c = certify(cspace, widened(cspace, free_boxes[k]));
        if (c.certified && region_free(cspace, boundary, c.region, walls, kernel, test, work[w]))
          chart[k] = c.region;
        return work[w].complete;
      });
  for (const SolverStats& w : work) out.tests.add_counts(w);
  out.complete = std::all_of(done.begin(), done.end(), [](char d) { return d != 0; });

  // Pairs to look at: boxes near each other on the first configuration variable, by their
  // charts' regions or by the boxes themselves, widened by the tolerance.
  const std::vector<int> configuration = cspace.configuration_variables();
  const auto side = std::size_t(configuration.empty() ? 0 : configuration.front());
  std::vector<Interval> extent;
  for (std::size_t k = 0; k < n; ++k) {
    Interval e{free_boxes[k][side].lo - tolerance, free_boxes[k][side].hi + tolerance};
    if (chart[k]) e = hull(e, (*chart[k])[side]);
    extent.push_back(e);
  }
  UnionFind joined(n);
  std::vector<std::pair<std::size_t, std::size_t>> touching;
  sweep_pairs(extent, [&](std::size_t a, std::size_t b) {
    if (!overlaps(project_configuration(cspace, free_boxes[a]),
                  project_configuration(cspace, free_boxes[b]), tolerance))
      return;
    if (!chart[a] || !chart[b]) {
      touching.emplace_back(a, b);  // through a free box without a chart, regions may be one
      return;
    }
    // From the middle of where the boxes meet, or of where their regions overlap: a region is
    // widened past its box on the unknowns only, so where one box's parameter ends at the
    // face, the overlap leaves the point room on the other's side of it.
    const Box overlap = intersection(*chart[a], *chart[b]);
    if (!is_empty(overlap) &&
        (common_point(cspace, meeting(free_boxes[a], free_boxes[b]), *chart[a], *chart[b]) ||
         common_point(cspace, overlap, *chart[a], *chart[b], narrowest_sides(cspace, overlap))))
      joined.join(a, b);
    else
      touching.emplace_back(a, b);
  });

  out.region.assign(n, -1);
  std::vector<int> id(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    if (!chart[k]) continue;
    ++out.charted;
    int& root = id[joined.find(k)];
    if (root < 0) root = int(out.regions++);
    out.region[k] = root;
  }
  // Regions that touching boxes (charted or not, the touch not proven a passage) tie together,
  // each listed with the least of its group.
  UnionFind maybe(n);
  for (const auto& [a, b] : touching) maybe.join(a, b);
  std::vector<std::size_t> first_of(out.regions, n);
  for (std::size_t k = 0; k < n; ++k) {
    const int r = out.region[k];
    if (r < 0) continue;
    if (first_of[std::size_t(r)] == n) first_of[std::size_t(r)] = k;
    maybe.join(k, first_of[std::size_t(r)]);
  }
  std::vector<int> least(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    const int r = out.region[k];
    if (r < 0) continue;
    int& l = least[maybe.find(k)];
    if (l < 0 || r < l) l = r;
  }
  std::set<std::pair<int, int>> may_join;
  for (std::size_t k = 0; k < n; ++k) {
    const int r = out.region[k], l = least[maybe.find(k)];
    if (r >= 0 && l >= 0 && r != l) may_join.emplace(l, r);
  }
  out.may_join.assign(may_join.begin(), may_join.end());
  return out;
}

}  // namespace singc::detail
