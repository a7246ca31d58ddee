// The SETs `ik` and `cuspidal`: every inverse-kinematic solution of a pose, proven, each with
// the aspect that holds it; and the search for a pose two of whose solutions share an aspect,
// which proves the robot cuspidal (it changes posture without meeting a singularity).
#pragma once

#include <singc/box.hpp>
#include <singc/path.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/singular_set.hpp>
#include <singc/solver.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace singc {

/// The quantities a pose gives values to: the C-space's outputs that follow from its free
/// quantities (the tip's coordinates of `output velocity(LINK.P)`), in index order. Throws
/// std::invalid_argument, saying why, when they do not fix the free quantities to isolated
/// configurations: a C-space that is not a graph over its free quantities (quantity_chart),
/// or outputs that are not as many coordinates as free quantities.
std::vector<int> pose_quantities(const QuadraticSystem& cspace);

struct IkSolution {
  /// A value per quantity: Newton's point, inside `box` (the box's centre, within the box's
  /// width of the solution, where Newton's method does not converge).
  std::vector<double> configuration;
  /// One side per variable of the C-space's system: where a Krawczyk certificate proves this
  /// the pose's one solution; the hull of the search's boxes when it fails.
  Box box;
  bool certified = false;
  /// The region of `aspects` that holds the whole box, -1 when not proven (a box the
  /// singularity may cross, or one on the C-space's edge).
  int aspect = -1;
  /// The proven sign of det M over the whole box, so at the solution (0: not proven, or M not
  /// square).
  int sign = 0;
};

struct IkResult {
  std::vector<IkSolution> solutions;
  /// True when these are proven to be every solution of the pose, each once: every box of the
  /// complete search lies in a certified box, and the certified boxes are pairwise apart.
  bool proven = false;
  /// Why not, when not proven.
  std::string reason;
  std::size_t paved_boxes = 0;  ///< boxes the aspects' paving tested
  SolverStats search;           ///< the search of the pose's configurations
  bool complete = true;         ///< false when a limit of the options stopped the paving
  double seconds = 0.0;
};

/// Every configuration of `cspace` with the pose `pose` (a value per pose_quantities() index),
/// each with its aspect free of the set of `boundary`. The aspects are paved at options.sigma
/// as `aspects` paves them; the pose's configurations are searched on the C-space with the pose
/// held and certified as isolated points. Throws std::invalid_argument for a pose that lacks a
/// pose quantity or gives another quantity, and as pose_quantities().
IkResult inverse_kinematics(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                            const std::map<int, double>& pose, const SolverOptions& options,
                            const PhaseProgressCallback& on_progress = {});

struct CuspidalQuery {
  std::size_t poses = 100;  ///< poses to try at most
  std::uint64_t seed = 1;   ///< of the random joint values the poses come from
};

/// A pose tried without a witness: its configurations (a value per quantity each) and their
/// aspects (-1 where not proven).
struct PoseTried {
  std::map<int, double> pose;
  std::vector<std::vector<double>> configurations;
  std::vector<int> aspects;
  bool proven = false;  ///< IkResult::proven
};

struct CuspidalResult {
  /// A witness was found: two configurations of one pose in one aspect, and a path between
  /// them through free boxes of that aspect. This proves the robot cuspidal.
  bool cuspidal = false;
  std::map<int, double> pose;                         ///< the witness's pose
  std::array<std::vector<double>, 2> configurations;  ///< a value per quantity each
  int aspect = -1;
  PathResult path;  ///< from configurations[0] to configurations[1]
  /// Every pose tried before the witness (all of them without one).
  std::vector<PoseTried> tried;
  std::size_t unproven = 0;  ///< poses whose solutions were not proven all (skipped)
  std::size_t paved_boxes = 0;
  bool complete = true;  ///< false when a limit stopped the paving (nothing tried)
  double seconds = 0.0;
};

/// Draws up to query.poses poses from random values of the free quantities (uniform in their
/// ranges, `query.seed`), finds every solution of each and its aspect (inverse_kinematics), and
/// stops at the first pose two of whose solutions share an aspect: the witness. No witness is
/// not a proof that there is none. Throws as pose_quantities().
CuspidalResult find_cuspidal(const QuadraticSystem& cspace, const QuadraticSystem& boundary,
                             const CuspidalQuery& query, const SolverOptions& options,
                             const PhaseProgressCallback& on_progress = {});

/// The set `cusp` of a 3R positioning arm searched whole (frontend/src/systems/systems.cpp):
/// each box's quantities (ResultColumns' intervals, angles from their cosine and sine), sorted,
/// and whether the search ended. Complete and empty proves the arm has no cusp point, which
/// for a generic 3R arm without joint limits proves it is not cuspidal (Salunkhe et al. 2022);
/// the kernels that are nearly the first joint alone (epsilon) are left out.
struct CuspPoints {
  std::vector<std::vector<Interval>> boxes;
  bool complete = false;
  double seconds = 0.0;
};

CuspPoints find_cusp_points(const QuadraticSystem& cusp, const SolverOptions& options);

}  // namespace singc
