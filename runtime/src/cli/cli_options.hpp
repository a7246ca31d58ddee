// Private to the runtime: the parsed and validated command line of a generated solver.
#pragma once

#include <singc/clearance.hpp>
#include <singc/cuspidal.hpp>
#include <singc/model.hpp>
#include <singc/model_sets.hpp>
#include <singc/path.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/result_writer.hpp>
#include <singc/singular_set.hpp>
#include <singc/solver.hpp>

#include <array>
#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace singc::detail {

/// A mistake in the command line; what() is the message after "error: ".
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a run shows its progress on stderr (--progress[=MODE]).
enum class ProgressMode {
  none,
  bar,    ///< one line redrawn in place (a terminal)
  lines,  ///< a plain line every --progress-interval
  json,   ///< a JSON object per line every --progress-interval
};

struct CliOptions {
  const SystemModel* system = nullptr;  ///< the chosen SET; null for `all` and `aspects`
  /// For `all`: the system of each type, in singularity_types order.
  std::array<const SystemModel*, singularity_types.size()> singularity_systems{};
  /// For `all`: the workspace system, when the model has one (joint limits), or null.
  const SystemModel* workspace_system = nullptr;
  /// For `aspects`: the C-space's system and the one whose singularities bound the aspects
  /// (--aspects-of, by default the model's aspect_boundary).
  const SystemModel* aspects_cspace = nullptr;
  const SystemModel* aspect_boundary = nullptr;
  /// For `clearance` (its C-space and boundary are aspects_cspace and aspect_boundary): the
  /// configuration (--at) and the quantities measured over (--over).
  bool clearance = false;
  ClearanceQuery clearance_query;
  /// For `path` (its C-space and boundary as for clearance): the ends (--from, --to) and the
  /// clearance to keep (--clearance).
  bool path = false;
  PathQuery path_query;
  /// For `ik` (C-space and boundary as for clearance): the pose (--at).
  bool ik = false;
  std::map<int, double> ik_pose;
  /// For `cuspidal`: the poses to try and the seed of their draws (--poses, --seed).
  bool cuspidal = false;
  CuspidalQuery cuspidal_query;
  SolverOptions solver;
  Binding binding;         ///< all parameter values (defaults overridden), epsilon, fixes
  RunInfo info;            ///< what the result file records about the run
  std::string out;         ///< empty: standard output
  std::string checkpoint;  ///< --checkpoint FILE, empty: none
  std::string resume;      ///< --resume FILE, empty: a fresh run
  ResultFormat format = ResultFormat::csv;
  /// By default a bar on a terminal and nothing otherwise; --progress alone: a bar on a
  /// terminal, lines otherwise. Its interval is solver.progress_interval.
  ProgressMode progress = ProgressMode::none;
  bool generic = false;  ///< --generic: no generated kernels, the tables' own evaluation
  /// --threads was given; without it a run under mpirun shares each node's cores among its
  /// ranks instead of taking every core on every rank.
  bool threads_given = false;
};

/// Parses and validates the arguments. Returns nullopt when --help was printed to `help_out`;
/// throws UsageError for anything wrong.
std::optional<CliOptions> parse_cli(int argc, char** argv, const Model& model,
                                    std::ostream& help_out);

}  // namespace singc::detail
