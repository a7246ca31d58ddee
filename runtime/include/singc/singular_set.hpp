// The SET `all`: every singular configuration of a mechanism as a box, labelled with every
// singularity type (method.md section 2) that has a solution in it.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace singc {

/// The singularity types of `all` in output order; a model's systems carry these names.
inline constexpr std::array<std::string_view, 8> singularity_types = {
    "forward", "inverse", "RI", "RO", "II", "IO", "RPM", "IIM"};

/// The bound system of each singularity type, in singularity_types order. Their configuration
/// variables must agree (same count, kinds and quantities, in the same order).
using SingularitySystems = std::array<const QuadraticSystem*, singularity_types.size()>;

/// A box of the singular set and the types found in it.
struct LabelledBox {
  /// One side per configuration variable (QuadraticSystem::configuration_variables()), the
  /// layout of configuration_system().
  Box configuration;
  /// Every type with a solution box inside `configuration`, in singularity_types order, then
  /// `workspace` when it was asked and has one.
  std::vector<std::string> types;
};

struct SingularityStats {
  SolverStats forward;     ///< solving the forward system
  SolverStats inverse;     ///< solving the inverse system
  SolverStats membership;  ///< all membership tests; solution_boxes counts the yes answers
  std::size_t membership_tests = 0;
  std::size_t contained = 0;  ///< solution boxes dropped as contained in a kept one
  std::size_t merged = 0;     ///< kept boxes merged into the group of an earlier one
  std::size_t labelled = 0;   ///< boxes reported
  double seconds = 0.0;
  /// False when SolverOptions::stop ended the run early: boxes are missing, or labels of
  /// the last boxes may be.
  bool complete = true;
  /// Everything summed; solution_boxes is the number of labelled boxes.
  SolverStats total() const;
};

/// Progress of an `all` run: its phase ("forward", "inverse", "labelling K of N"), the
/// statistics of that phase so far and the boxes still waiting in its current search.
using PhaseProgressCallback =
    std::function<void(const std::string& phase, const SolverStats& stats, std::size_t open)>;

/// The stage of a phase, without its task: "labelling" for "labelling 3 of 120", the phase
/// itself otherwise. A stage's reports share one estimate of the time left.
std::string progress_stage(const std::string& phase);

/// The boxes to keep when a box contained in another (side by side) is dropped: indices of
/// the boxes contained in no other box, of two equal boxes only the first, in input order.
/// Every box is contained in some kept one.
std::vector<std::size_t> maximal_boxes(const std::vector<Box>& boxes);

/// Boxes joined into one: their hull, and which input boxes it covers (in input order).
struct BoxGroup {
  Box hull;
  std::vector<std::size_t> members;
};

/// Groups the boxes so that each group's hull has every side narrower than `sigma`, greedily
/// in input order: a box joins the earliest group whose hull stays narrower than sigma with
/// it (found among the groups near it in side 0), or starts a new one. Every box is inside
/// its group's hull; groups come in the order of their first box.
std::vector<BoxGroup> group_boxes(const std::vector<Box>& boxes, double sigma);

/// `system` with only its configuration variables (names, kinds, quantities) and no rows: the
/// layout of LabelledBox::configuration, for result writers.
QuadraticSystem configuration_system(const QuadraticSystem& system);

/// The options of membership tests run inside a larger computation (`all`'s labels, the
/// aspects' tests): one thread each (the tests are shared among the threads instead), no
/// limits, checkpoints, start boxes or progress clock meant for the searches, and every primary
/// side measured, so that an answer rests on a box narrow in the kernel vector too (pinned to a
/// hull already narrower than sigma, a configuration-only test would accept the first box no LP
/// refutes).
SolverOptions membership_test_options(const SolverOptions& search);

/// Solves forward and inverse, keeps the maximal configuration projections of their solution
/// boxes (maximal_boxes; forward ones first, each in solve order), groups those whose hull
/// stays below options.sigma (group_boxes: the boxes around one configuration, found by both
/// sets or split beside each other, become one), and labels each group's hull with the types
/// whose membership test (has_solution_within) says yes, calling on_box in group order. A hull
/// is labelled with the sets its boxes came from without a test. With a `workspace` system (a
/// mechanism with joint limits), a hull that holds one of its solutions is labelled
/// `workspace` last. Throws std::invalid_argument when a system is missing or the
/// configuration variables disagree.
SingularityStats singular_configurations(const SingularitySystems& systems,
                                         const SolverOptions& options,
                                         const std::function<void(const LabelledBox&)>& on_box,
                                         const PhaseProgressCallback& on_progress = {},
                                         const QuadraticSystem* workspace = nullptr);

}  // namespace singc
