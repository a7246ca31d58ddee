// Branch-and-prune with LP box shrinking (method.md section 4): the solver proper.
#pragma once

#include <atomic>

#include <singc/box.hpp>
#include <singc/explored_share.hpp>
#include <singc/quadratic_system.hpp>

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace singc {

/// Which sides of a box sigma measures (and splitting halves).
enum class MeasuredSides {
  /// The configuration variables only: the set's boxes are counted over the original
  /// variables, as in the paper; a kernel vector follows from the configuration by shrinking.
  configuration,
  /// Every primary variable, unit vectors too: the membership test of `all`, whose answer must
  /// rest on a box narrow in the kernel vector as well.
  primary,
};

/// A box still to be searched, with its depth in the bisection tree: a search's initial box has
/// depth 0 and each half of a split is one deeper, so 2^-depth is its share of the search space.
struct OpenBox {
  Box box;
  int depth = 0;
};

/// Receives every box of the search still open (not yet processed), at a moment when these
/// boxes and the solution boxes reported so far together hold every solution of the system.
using CheckpointCallback = std::function<void(const std::vector<OpenBox>& open)>;

struct SolverOptions {
  /// A box whose measured sides are all below sigma is a solution box.
  double sigma = 0.1;
  MeasuredSides measured = MeasuredSides::configuration;
  /// Shrinking repeats while the largest primary side falls to at most rho times its
  /// previous value. The paper's 0.9 repeats nearly every pass on the thin boxes along a
  /// curve, where the repeat rarely narrows anything: with 0.5 planar_2dof RI at sigma 0.01
  /// took 14.0 s against 21.4 s for about as many boxes (13402 against 13667).
  double rho = 0.5;
  /// At most this many LP shrink passes per box.
  int max_shrink_passes = 50;
  /// Seconds between calls of the progress callback.
  double progress_interval = 2.0;
  /// Worker threads of solve(); the membership test (first_solution_box) is sequential.
  int threads = 1;
  /// The search stops early, leaving its result incomplete, after this many seconds (0: no
  /// limit), after processing this many boxes (0: no limit), or once *stop becomes true (set
  /// by a signal handler, for example).
  double time_limit = 0.0;
  std::size_t max_boxes = 0;
  const std::atomic<bool>* stop = nullptr;
  /// solve() calls on_checkpoint about every checkpoint_interval seconds, and once more when a
  /// limit or the stop flag ends the search early, so that a later run can continue it.
  CheckpointCallback on_checkpoint;
  double checkpoint_interval = 60.0;
  /// A box that shrinking leaves wider than sigma but within refine_from * sigma, and that
  /// certify() proves, is refined without LPs (refine.hpp): its parameters are bisected and its
  /// other variables contracted by the certificate's Krawczyk operator. On by default: it finds
  /// the plain search's set with fewer LPs (the 2-DOF RI at sigma 0.01 2.3 times faster,
  /// docs/performance.md). Boxes up to 32 sigma rather than 16, since the certificates by
  /// slopes (measured, one thread, sigma 0.01: the 2-DOF RI 1.81 s -> 1.66 s, II 2.87 -> 2.77,
  /// IO 2.73 -> 2.59; the 3-slider's C-space at 1e-4, 0.49 -> 0.41 s; the Stewart-Gough
  /// slice's J at 0.5 the same time; 64 had more boxes on RI for no less time).
  bool refine_certified = true;
  /// Constraint propagation (propagate_constraints) before every LP pass. On by default: it
  /// prunes wide boxes that the LPs' loose relaxations keep (the 2-DOF RI at sigma 0.01: 6751
  /// boxes processed instead of 11057; docs/performance.md).
  bool propagation = true;
  /// Every LP pass shrinks every primary side. By default (false) a box not yet
  /// solution-sized keeps its sides already narrower than sigma (scaled to each variable's
  /// initial width for the unmeasured ones): they decide neither its split nor its size, and
  /// their LPs cost as much as any (the 2-DOF RI at sigma 0.01, 1 thread: 2.13 s -> 1.96 s). A
  /// solution-sized box is shrunk whole, so a point's box stays tight; the aspects, whose
  /// Krawczyk joins need every box tight, shrink every side.
  bool shrink_every_side = false;
  double refine_from = 32.0;
  /// A box whose measured sides are all below certified_sigma (above sigma: 0 turns it off)
  /// and that certify() proves is a solution box as it is: a smooth sheet of the set needs no
  /// finer boxes, so a surface is paved coarsely where it is smooth and down to sigma only
  /// where it is not (--certified-sigma; docs/singularities.md says what that guarantees).
  double certified_sigma = 0.0;
  /// solve() starts from these boxes (the open boxes of a checkpoint) instead of the system's
  /// initial box, when there are any; the rest of the search space counts as explored.
  std::vector<OpenBox> start;
};

struct SolverStats {
  std::size_t solution_boxes = 0;
  std::size_t boxes_processed = 0;
  std::size_t empty_boxes = 0;
  std::size_t splits = 0;
  std::size_t lps_solved = 0;
  std::size_t refined_boxes = 0;   ///< boxes certified and refined without LPs
  std::size_t refined_pieces = 0;  ///< pieces of them contracted
  /// Solution boxes kept wider than sigma, certified (SolverOptions::certified_sigma).
  std::size_t certified_coarse = 0;
  double seconds = 0.0;  ///< wall time
  // Filled in by solver_main for the reports, from the process's resource usage:
  double cpu_seconds = 0.0;     ///< user + system time of the whole process
  double peak_memory_mb = 0.0;  ///< peak resident set size of the whole process
  int threads = 1;              ///< worker threads (of each rank, under MPI)
  // Filled in by an MPI run (solver_main under mpirun), whose counts above are summed over
  // the ranks; cpu_seconds is summed too, peak_memory_mb is the largest rank's.
  int ranks = 1;
  std::size_t messages = 0;                 ///< point-to-point MPI messages sent by all ranks
  std::vector<std::size_t> boxes_per_rank;  ///< boxes processed by each rank; empty without MPI
  /// False when the search stopped early (SolverOptions' limits): boxes were left unexplored,
  /// so the solution boxes cover only part of the set.
  bool complete = true;
  /// How many solution boxes certify() proved (with --certify), else nothing.
  std::optional<std::size_t> certified_boxes;
  /// The share of the search space closed (boxes proved empty or output): exactly whole at
  /// the end of a complete search. For a run of several searches (`all`, `aspects`), their
  /// mean (a stage not reached counts 0).
  ExploredShare explored;

  /// Adds the search counts of `other` (solution boxes, boxes processed, empty boxes, splits,
  /// LPs, and the share explored): the sum of two searches, or of the workers of one (only
  /// then is the sum of the shares a share).
  void add_counts(const SolverStats& other) {
    solution_boxes += other.solution_boxes;
    boxes_processed += other.boxes_processed;
    empty_boxes += other.empty_boxes;
    splits += other.splits;
    lps_solved += other.lps_solved;
    refined_boxes += other.refined_boxes;
    refined_pieces += other.refined_pieces;
    certified_coarse += other.certified_coarse;
    explored.add(other.explored);
  }
};

/// Cheap interval contraction: narrows square/product bounds to their definitions and checks
/// every residual and inequality encloses an admissible value. False means proven empty.
bool interval_prune(const QuadraticSystem& system, Box& box);

/// Constraint propagation (HC4's forward and backward steps): narrows each variable of a
/// linear equation to what its other terms leave it, the operand of a square to the square
/// roots of its side, each factor of a product to the product over the other factor, and the
/// definitions forward, in rounds until no side narrows by a twentieth of its width. Outward
/// rounded, so no solution of the box is removed. False means proven empty.
bool propagate_constraints(const QuadraticSystem& system, Box& box);

/// One LP shrink pass: minimises and maximises every variable over the linear part, the box
/// and the relaxation cuts of the box, narrowing the box as it goes. New bounds come from a
/// rigorous dual bound on each LP optimum, widened by about 1e-9 (1 + |bound|). Returns false
/// only when the box is proven empty: CLP reports infeasibility and its Farkas ray confirms it,
/// or rigorous bounds cross. A variable whose `kept` entry is true keeps its side (no LP for
/// it); an empty `kept` keeps none.
bool lp_shrink_pass(const QuadraticSystem& system, Box& box, SolverStats& stats,
                    const std::vector<bool>& kept = {});

/// Whether the LP relaxation over `box` (the rows and the cuts of that box) may have a point:
/// false only with a Farkas certificate whose rigorous bound proves it has none.
bool lp_relaxation_feasible(const QuadraticSystem& system, const Box& box, SolverStats& stats);

/// Interval pruning and repeated LP shrink passes (while the largest primary side falls to at
/// most rho times its previous value); a box that ends up narrower than sigma gets a last
/// lp_relaxation_feasible() over its final sides. nullopt means the box holds no solution.
std::optional<Box> shrink(const QuadraticSystem& system, Box box, const SolverOptions& options,
                          SolverStats& stats);

using SolutionCallback = std::function<void(const Box&)>;
/// Called about every options.progress_interval seconds with the statistics so far and the
/// number of boxes still waiting.
using ProgressCallback = std::function<void(const SolverStats&, std::size_t open_boxes)>;

/// Depth-first branch-and-prune from system.initial_box (or options.start). Deterministic: the
/// same input gives the same solution boxes in the same order (with one thread).
SolverStats solve(const QuadraticSystem& system, const SolverOptions& options,
                  const SolutionCallback& on_solution, const ProgressCallback& on_progress = {});

/// Depth-first branch-and-prune from `box` (a box of `system`) that stops at the first solution
/// box and returns it; nullopt once the whole box is searched without one. It prunes and splits
/// exactly like solve(), so only proofs discard (certified-infeasible LPs, interval
/// arithmetic): when a solution of the system lies in `box`, a solution box is found. The work
/// is added to `stats` (seconds included); on_progress is called as in solve().
std::optional<Box> first_solution_box(const QuadraticSystem& system, Box box,
                                      const SolverOptions& options, SolverStats& stats,
                                      const ProgressCallback& on_progress = {});

/// The membership test: whether `system` has a solution box (its options.measured sides below
/// options.sigma; `all` measures every primary side here) whose configuration lies in
/// `configuration`, one side per variable of system.configuration_variables(), in that order (as
/// project_configuration gives them for any system of the same model). The search starts from
/// system.initial_box with those sides intersected with `configuration`. Complete: true whenever a
/// solution of the system has its configuration in `configuration`. Throws std::invalid_argument
/// when the sizes differ.
bool has_solution_within(const QuadraticSystem& system, const Box& configuration,
                         const SolverOptions& options, SolverStats& stats,
                         const ProgressCallback& on_progress = {});

/// The configuration sides of a box of `system`, in system.configuration_variables() order.
Box project_configuration(const QuadraticSystem& system, const Box& box);

/// system.initial_box with its configuration sides intersected with `configuration` (one side
/// per configuration variable, as project_configuration gives them for any system of the same
/// model): where the search of `system` over those configurations starts. Throws
/// std::invalid_argument when the sizes differ.
Box over_configuration(const QuadraticSystem& system, const Box& configuration);

}  // namespace singc
