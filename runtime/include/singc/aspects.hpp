// The SET `aspects`: the regions of a mechanism's configuration space that it moves through
// without meeting a chosen singularity set (its aspects, or working modes), as C-space boxes
// proven free of that set and numbered by connected region.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/singular_set.hpp>
#include <singc/solver.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace singc {

/// What is known of the boundary set in a C-space box.
enum class AspectStatus {
  /// The boundary set has no point in the box: proven by the boundary's own search (no
  /// solution box of it meets this one) or by a membership test that found none.
  free,
  /// The membership test found a solution box of the boundary's system inside (the test of
  /// `all`'s labels): the boundary may pass through.
  boundary,
  /// Free of the boundary, but not proven to hold one connected piece of the C-space (no
  /// chart of it, or its chart's region may meet the boundary): in no region.
  unjoined,
  /// Not tested: the run was stopped first.
  untested,
};

/// A C-space box and what is known of the boundary set in it.
struct AspectBox {
  /// One side per configuration variable, the layout of configuration_system(cspace).
  Box configuration;
  AspectStatus status = AspectStatus::untested;
  /// A free box's aspect, 0, 1, ... in order of each aspect's first box; -1 for the others.
  int aspect = -1;
};

/// The type an aspects result gives a box: `aspect` where free and in a region, `free` where
/// free in none, the boundary's set where it may pass, `cspace` where a stopped run left it
/// untested.
std::string aspect_type(AspectStatus status, const std::string& boundary);

struct AspectStats {
  SolverStats cspace;    ///< the C-space search
  SolverStats boundary;  ///< the boundary set's search
  SolverStats tests;     ///< the membership tests of the C-space boxes that meet a boundary box
  std::size_t tests_run = 0;
  /// Boxes of the free quantities tested by the adaptive paving (a C-space that is a graph
  /// over its free quantities, as a serial arm's); 0 when the C-space was searched instead.
  std::size_t paved_boxes = 0;
  std::size_t free_boxes = 0;
  /// Free boxes in a region (the others are `unjoined`).
  std::size_t charted = 0;
  std::size_t aspects = 0;
  /// Pairs of regions (a < b) with boxes that touch where no common point of the C-space was
  /// proven: they may be one region, and are not merged.
  std::vector<std::pair<int, int>> may_join;
  double seconds = 0.0;
  /// False when SolverOptions::stop ended the run early: boxes, and so aspects, are missing.
  bool complete = true;
  /// Everything summed; solution_boxes is the number of C-space boxes reported.
  SolverStats total() const;
};

/// The regions of the C-space of `cspace` free of the set of `boundary` (forward or inverse
/// singularities, as a rule). What every region claims: its boxes hold no boundary point, and
/// their configurations are one connected piece of the C-space (method.md section 8).
/// - A C-space that is a graph over its free quantities (a serial arm's, a planar R-P-R
///   platform's: quantity_chart.hpp) is paved adaptively over them: a box is free when the
///   boundary's kernel matrix is proven of full rank on it (kept whole at any size), undecided
///   boxes are split down to sigma, and free boxes that the C-space covers whole and that
///   share a face are one region. A free box it covers in part (a joint limit's edge) is
///   `unjoined` at sigma.
/// - Any other C-space and the boundary are solved at sigma; a C-space box that meets no
///   boundary box is free, one that meets one is free when has_solution_within finds nothing.
///   Each free box is charted (certify(), its region proven free) and two charted boxes are
///   joined when a Krawczyk test proves a configuration in both regions. A free box without a
///   chart is `unjoined`; touching regions not proven joined are AspectStats::may_join.
/// on_box is called for every box, in an order threads do not change. Throws
/// std::invalid_argument when the two systems' configuration variables disagree.
AspectStats aspects(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                    const SolverOptions& options,
                    const std::function<void(const AspectBox&)>& on_box,
                    const PhaseProgressCallback& on_progress = {});

}  // namespace singc
