// The checkpoints of one set's run (--checkpoint, --resume), for a plain process and for rank
// 0 of an MPI job alike: the checkpoint it continues, the log of its solution boxes, and the
// checkpoints it writes.
#pragma once

#include "cli/checkpoint.hpp"
#include "cli/cli_options.hpp"

#include <optional>
#include <string>
#include <vector>

namespace singc::detail {

class CheckpointedRun {
 public:
  /// Reads --resume's checkpoint, if any (a UsageError when it is bad or of another run), and
  /// opens --checkpoint's solution log, if any, for the solutions of `system`.
  CheckpointedRun(const std::string& mechanism, const CliOptions& options,
                  const QuadraticSystem& system);

  bool checkpointing() const { return log_.has_value(); }
  /// Whether the run resumed a checkpoint with no box left open: nothing is left to search.
  bool finished_before() const { return finished_before_; }
  /// The resumed checkpoint's open boxes (none for a fresh run), moved out.
  std::vector<OpenBox> take_open();
  /// Passes the resumed checkpoint's solution boxes to on_box (and to this run's log); returns
  /// their count.
  std::size_t replay(const SolutionCallback& on_box);
  /// Logs a solution box found (with --checkpoint).
  void found(const Box& box);
  /// Writes a checkpoint: `open` and the solution boxes found so far.
  void save(const std::vector<OpenBox>& open);
  /// The end of the run: the checkpoint and log of a complete one are removed, a partial one's
  /// are kept and a line on stderr says how to continue it.
  void finish(bool complete);

 private:
  Checkpoint state_;  // this run's header; the resumed open boxes until take_open()
  std::string resume_path_, path_;
  bool resumed_ = false;
  bool same_file_ = false;  // --resume and --checkpoint name one file: its log goes on
  bool finished_before_ = false;
  std::optional<SolutionLog> log_;
};

}  // namespace singc::detail
