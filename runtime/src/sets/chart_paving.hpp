// Private to the runtime: the adaptive paving of a QuantityChart's axes for `aspects`. A box
// whose test proves it free is kept whole at any size; only the boxes the test cannot decide
// are split, down to sigma, so the work follows the boundary's measure, not the C-space's
// volume. Free boxes are joined where they share a face (on a chart, the C-space passes
// through a shared face), never where they only touch at an edge or a corner.
#pragma once

#include <singc/aspects.hpp>
#include <singc/singular_set.hpp>
#include <singc/solver.hpp>

#include "sets/quantity_chart.hpp"

#include <atomic>
#include <functional>
#include <utility>
#include <vector>

namespace singc::detail {

/// What a test says of a box of the chart's axes.
enum class ChartVerdict {
  outside,    ///< the C-space has no point over it
  free,       ///< the boundary set is proven absent over the whole box
  free_edge,  ///< absent, but the C-space covers only part of the box (its edge passes): split
              ///< it, or at sigma report it free and in no region
  undecided,  ///< neither: split it, or at sigma report it as a box the boundary may cross
};

struct ChartLeaf {
  std::vector<Interval> sides;  ///< one per axis
  AspectStatus status = AspectStatus::untested;
  int region = -1;  ///< a free leaf's region, numbered in leaf order; -1 for the others
};

struct ChartPaving {
  std::vector<ChartLeaf> leaves;  ///< in a fixed order: cell by cell, depth first
  std::size_t regions = 0;
  /// The pairs of free leaves (indices into leaves) that share a face of positive measure.
  std::vector<std::pair<std::size_t, std::size_t>> faces;
  std::size_t tests = 0;  ///< boxes tested
  ExploredShare explored;
  bool complete = true;
};

/// The cells of the grid that the axes' cuts make (one side per axis), in row-major order of
/// the axes: where a paving or a search over the chart starts.
std::vector<std::vector<Interval>> chart_cells(const QuantityChart& chart);

/// The test of a box: `finest` when it is narrower than sigma and will not be split again.
using ChartTest = std::function<ChartVerdict(const std::vector<Interval>& sides, bool finest)>;

/// Paves the chart's axes from the grid of its cuts: each cell is tested, and an undecided box
/// whose widest side (radians for angles) is at least options.sigma is bisected on that side.
/// `test` is called from options.threads workers at once. The options' stop flag, time limit
/// and box limit (boxes tested) end it early: untested leaves are left, the paving incomplete.
/// Progress as "paving K of N" per cell.
ChartPaving pave_chart(const QuantityChart& chart, const ChartTest& test,
                       const SolverOptions& options, const PhaseProgressCallback& on_progress);

}  // namespace singc::detail
