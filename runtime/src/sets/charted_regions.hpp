// Private to the runtime: the regions of `aspects` on a C-space with loops (method.md section
// 8), joined on the C-space, not in space. Each free box is charted: certify() proves that the
// C-space in a region around it is one sheet, a graph over some of its variables, and the
// region is proven free of the boundary too. Two charted boxes are joined when a Krawczyk test
// proves a point of the C-space in both their regions: their sheets meet there, so their free
// pieces are one connected piece. Boxes that merely touch, at a corner across a thin singular
// curve, are never joined on that alone.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace singc::detail {

class KernelMatrix;

struct FreeRegions {
  /// Per free box: its region (numbered in box order), or -1 for a box not charted (its C-space
  /// piece may not be connected, or its chart's region may meet the boundary).
  std::vector<int> region;
  std::size_t regions = 0;
  std::size_t charted = 0;
  /// Pairs of regions (a < b, sorted) that boxes touching in space tie together (directly, or
  /// through free boxes without a chart) where no common point of the C-space was proven: they
  /// may be one region. Each region is listed with the least region of its group.
  std::vector<std::pair<int, int>> may_join;
  SolverStats tests;  ///< the membership tests of charts' regions
  bool complete = true;
};

/// The boundary's solution boxes (configuration sides) sorted side by side, so by side 0's
/// lower end, and the widest side 0 among them: which of them can reach a box.
struct Walls {
  explicit Walls(const std::vector<Box>& sorted);
  const std::vector<Box>& boxes;
  double widest = 0.0;
  /// Whether `box` (configuration sides) shares a point with one of the walls.
  bool meet(const Box& box) const;
};

/// Charts and joins `free_boxes` (boxes of `cspace` as solve() reports them, proven free of
/// `boundary`). `walls` are the boundary's solution boxes (a region that meets none is free),
/// `kernel` the boundary's matrix when it has one.
/// `tolerance`: how far apart boxes may be and still count as touching (component_tolerance).
FreeRegions join_free_boxes(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                            const std::vector<Box>& free_boxes, const Walls& walls,
                            const KernelMatrix* kernel, const SolverOptions& options,
                            double tolerance);

}  // namespace singc::detail
