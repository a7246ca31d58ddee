// The paving of a chart (chart_paving.hpp): a bisection tree per cell of the cuts' grid, kept
// as split planes only, so that the free leaves' face neighbours are found by descending the
// trees of their own cell and of the next one along each axis.
#include "sets/chart_paving.hpp"

#include "search/parallel_each.hpp"
#include "sets/union_find.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>
#include <tuple>
#include <utility>

namespace singc::detail {
namespace {

/// A node of a cell's bisection tree: split at `at` on axis `axis`, or a leaf (axis -1) that
/// holds a paving leaf (leaf >= 0) or nothing (outside the C-space, or untested).
struct Node {
  int axis = -1;
  double at = 0.0;
  int low = -1, high = -1;
  int leaf = -1;
};

struct Cell {
  std::vector<Node> nodes;  // nodes[0] is the cell
  std::vector<ChartLeaf> leaves;
  ExploredShare explored;
  std::size_t tests = 0;
  bool complete = true;
};

/// The grid of cells that the axes' cuts make: cell indices in row-major order of the axes.
class Grid {
 public:
  explicit Grid(const QuantityChart& chart) : axes_(chart.axes()) {
    for (const QuantityChart::Axis& a : axes_) pieces_.push_back(a.cuts.size() - 1);
  }
  std::size_t size() const {
    std::size_t n = 1;
    for (std::size_t p : pieces_) n *= p;
    return n;
  }
  /// The piece of each axis that cell `c` is.
  std::vector<std::size_t> pieces_of(std::size_t c) const {
    std::vector<std::size_t> at(pieces_.size());
    for (std::size_t a = pieces_.size(); a-- > 0;) {
      at[a] = c % pieces_[a];
      c /= pieces_[a];
    }
    return at;
  }
  std::size_t cell_of(const std::vector<std::size_t>& at) const {
    std::size_t c = 0;
    for (std::size_t a = 0; a < pieces_.size(); ++a) c = c * pieces_[a] + at[a];
    return c;
  }
  std::vector<Interval> sides(std::size_t c) const {
    const std::vector<std::size_t> at = pieces_of(c);
    std::vector<Interval> out;
    for (std::size_t a = 0; a < axes_.size(); ++a)
      out.push_back({axes_[a].cuts[at[a]], axes_[a].cuts[at[a] + 1]});
    return out;
  }
  /// The cell across the upper face of cell `c` on `axis` and the face's value there, or
  /// nothing at the end of a range that is not a whole turn.
  std::optional<std::pair<std::size_t, double>> next(std::size_t c, std::size_t axis) const {
    std::vector<std::size_t> at = pieces_of(c);
    if (at[axis] + 1 < pieces_[axis]) {
      ++at[axis];
      return std::pair{cell_of(at), axes_[axis].cuts[at[axis]]};
    }
    if (!axes_[axis].circle) return std::nullopt;
    at[axis] = 0;
    return std::pair{cell_of(at), axes_[axis].cuts.front()};
  }

 private:
  const std::vector<QuantityChart::Axis>& axes_;
  std::vector<std::size_t> pieces_;
};

/// The options' limits, shared by the workers: the stop flag, the time, the boxes tested.
class Limits {
 public:
  explicit Limits(const SolverOptions& options)
      : options_(options), started_(std::chrono::steady_clock::now()) {}
  /// Counts one box tested; true once a limit is reached.
  bool reached() {
    if (options_.stop != nullptr && options_.stop->load()) return true;
    const std::size_t boxes = ++boxes_;
    if (options_.max_boxes > 0 && boxes > options_.max_boxes) return true;
    if (options_.time_limit <= 0.0 || boxes % 256 != 0) return ended_.load();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    if (seconds >= options_.time_limit) ended_ = true;
    return ended_.load();
  }

 private:
  const SolverOptions& options_;
  std::chrono::steady_clock::time_point started_;
  std::atomic<std::size_t> boxes_{0};
  std::atomic<bool> ended_{false};
};

std::size_t widest_side(const std::vector<Interval>& sides) {
  std::size_t k = 0;
  for (std::size_t a = 1; a < sides.size(); ++a)
    if (sides[a].width() > sides[k].width()) k = a;
  return k;
}

void pave_cell(Cell& cell, std::vector<Interval> sides, const ChartTest& test, double sigma,
               Limits& limits, const ProgressCallback& progress) {
  struct Pending {
    int node, depth;
    std::vector<Interval> sides;
  };
  cell.nodes.emplace_back();
  std::vector<Pending> stack{{0, 0, std::move(sides)}};
  while (!stack.empty()) {
    Pending p = std::move(stack.back());
    stack.pop_back();
    const auto leaf = [&](AspectStatus status) {
      cell.nodes[std::size_t(p.node)].leaf = int(cell.leaves.size());
      cell.leaves.push_back({p.sides, status, -1});
    };
    if (limits.reached()) {
      leaf(AspectStatus::untested);
      cell.complete = false;
      continue;
    }
    const std::size_t k = widest_side(p.sides);
    const bool finest = p.sides[k].width() < sigma;
    const ChartVerdict verdict = test(p.sides, finest);
    if (++cell.tests % 1024 == 0 && progress) {
      SolverStats so_far;
      so_far.boxes_processed = cell.tests;
      so_far.explored = cell.explored;
      progress(so_far, stack.size());
    }
    if (verdict == ChartVerdict::outside || verdict == ChartVerdict::free || finest) {
      if (verdict == ChartVerdict::free)
        leaf(AspectStatus::free);
      else if (verdict == ChartVerdict::free_edge)
        leaf(AspectStatus::unjoined);
      else if (verdict == ChartVerdict::undecided)
        leaf(AspectStatus::boundary);
      cell.explored.close(p.depth);
      continue;
    }
    const double at = p.sides[k].mid();
    const int low = int(cell.nodes.size());
    cell.nodes[std::size_t(p.node)] = {int(k), at, low, low + 1, -1};
    cell.nodes.resize(cell.nodes.size() + 2);
    std::vector<Interval> high_sides = p.sides;
    high_sides[k].lo = at;
    p.sides[k].hi = at;
    stack.push_back({low + 1, p.depth + 1, std::move(high_sides)});
    stack.push_back({low, p.depth + 1, std::move(p.sides)});
  }
}

/// Whether two sides overlap in more than a point.
bool overlap_inside(Interval a, Interval b) {
  return a.lo < b.hi && b.lo < a.hi;
}

/// Calls found(leaf) for each leaf of `cell` whose lower face on `axis` is at `face` and that
/// shares a piece of that face, of positive measure, with `sides`.
template <class Found>
void across_face(const Cell& cell, int n, const std::vector<Interval>& sides, std::size_t axis,
                 double face, const Found& found) {
  if (cell.nodes.empty()) return;  // a cell a stopped run never reached
  const Node& node = cell.nodes[std::size_t(n)];
  if (node.axis < 0) {
    if (node.leaf < 0) return;
    const std::vector<Interval>& other = cell.leaves[std::size_t(node.leaf)].sides;
    if (other[axis].lo != face) return;
    for (std::size_t a = 0; a < sides.size(); ++a)
      if (a != axis && !overlap_inside(sides[a], other[a])) return;
    found(node.leaf);
    return;
  }
  const auto split = std::size_t(node.axis);
  if (split == axis) {
    across_face(cell, face < node.at ? node.low : node.high, sides, axis, face, found);
    return;
  }
  if (sides[split].lo < node.at) across_face(cell, node.low, sides, axis, face, found);
  if (sides[split].hi > node.at) across_face(cell, node.high, sides, axis, face, found);
}

/// Joins the free leaves that share a face (listed in `faces`, leaf indices in cell order)
/// and numbers the regions in leaf order.
std::size_t number_regions(const Grid& grid, std::vector<Cell>& cells,
                           std::vector<std::pair<std::size_t, std::size_t>>& faces) {
  std::vector<std::size_t> offset(cells.size() + 1, 0);
  for (std::size_t c = 0; c < cells.size(); ++c) offset[c + 1] = offset[c] + cells[c].leaves.size();
  UnionFind regions(offset.back());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::vector<Interval> cell_sides = grid.sides(c);
    for (std::size_t l = 0; l < cells[c].leaves.size(); ++l) {
      const ChartLeaf& leaf = cells[c].leaves[l];
      if (leaf.status != AspectStatus::free) continue;
      for (std::size_t axis = 0; axis < leaf.sides.size(); ++axis) {
        std::size_t target = c;
        double face = leaf.sides[axis].hi;
        if (face == cell_sides[axis].hi) {
          const auto next = grid.next(c, axis);
          if (!next) continue;
          std::tie(target, face) = *next;
        }
        across_face(cells[target], 0, leaf.sides, axis, face, [&](int other) {
          if (cells[target].leaves[std::size_t(other)].status != AspectStatus::free) return;
          regions.join(offset[c] + l, offset[target] + std::size_t(other));
          faces.emplace_back(offset[c] + l, offset[target] + std::size_t(other));
        });
      }
    }
  }
  std::vector<int> id(offset.back(), -1);
  int count = 0;
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::size_t l = 0; l < cells[c].leaves.size(); ++l) {
      ChartLeaf& leaf = cells[c].leaves[l];
      if (leaf.status != AspectStatus::free) continue;
      int& root = id[regions.find(offset[c] + l)];
      if (root < 0) root = count++;
      leaf.region = root;
    }
  return std::size_t(count);
}

}  // namespace

std::vector<std::vector<Interval>> chart_cells(const QuantityChart& chart) {
  const Grid grid(chart);
  std::vector<std::vector<Interval>> cells;
  for (std::size_t c = 0; c < grid.size(); ++c) cells.push_back(grid.sides(c));
  return cells;
}

ChartPaving pave_chart(const QuantityChart& chart, const ChartTest& test,
                       const SolverOptions& options, const PhaseProgressCallback& on_progress) {
  const Grid grid(chart);
  std::vector<Cell> cells(grid.size());
  SharedProgress shared(on_progress, options.progress_interval, "paving", cells.size());
  Limits limits(options);
  const std::vector<char> done =
      for_each_task(cells.size(), options.threads, options.stop, [&](std::size_t c, std::size_t) {
        pave_cell(cells[c], grid.sides(c), test, options.sigma, limits, shared.for_task(c));
        return cells[c].complete;
      });
  ChartPaving out;
  std::vector<ExploredShare> shares;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    out.tests += cells[c].tests;
    out.complete = out.complete && done[c] && cells[c].complete;
    shares.push_back(cells[c].explored);
  }
  out.explored = ExploredShare::mean_of(shares);
  // A stopped paving misses boxes, and so perhaps joins: its regions may be split, never merged.
  out.regions = number_regions(grid, cells, out.faces);
  for (Cell& cell : cells)
    for (ChartLeaf& leaf : cell.leaves) out.leaves.push_back(std::move(leaf));
  return out;
}

}  // namespace singc::detail
