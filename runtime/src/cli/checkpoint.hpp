// Checkpoint files: what a run of one set needs to continue after it stopped or was killed,
// the boxes still open and the count of solution boxes found, with the options that made them.
// The solution boxes themselves go to a log beside the checkpoint as they are found, so that
// neither the run nor the checkpoint holds them in memory.
#pragma once

#include <singc/solver.hpp>

#include <cstddef>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace singc::detail {

struct Checkpoint {
  // What must match for a resumed run to continue the same search.
  std::string mechanism, set;
  double sigma = 0, rho = 0, epsilon = 0;
  std::vector<double> parameters;
  std::vector<std::pair<int, double>> fixes;  // quantity index, value
  // The state of the search: the open boxes' depths also say how much of it is done.
  std::size_t sides = 0;      ///< of every box, open or solution
  std::size_t solutions = 0;  ///< the first boxes of the solution log that belong to it
  std::vector<OpenBox> open;
};

/// The solution log of the checkpoint at `checkpoint_path`: the same name with ".solutions".
std::string solution_log_path(const std::string& checkpoint_path);

/// Writes the checkpoint to `path` atomically (a temporary file, then a rename). Its log must
/// already hold the `solutions` boxes it names (SolutionLog::flush()).
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);

/// Reads a checkpoint; throws std::invalid_argument with the reason for a bad file.
Checkpoint read_checkpoint(const std::string& path);

/// Empty when `saved` was made by the same search as `now`, else what differs.
std::string checkpoint_mismatch(const Checkpoint& saved, const Checkpoint& now);

/// Passes the checkpoint's solution boxes, read one at a time from the log beside
/// `checkpoint_path`, to on_box. Throws std::invalid_argument when the log is missing, of
/// other boxes, or shorter than the checkpoint says.
void replay_solutions(const std::string& checkpoint_path, const Checkpoint& checkpoint,
                      const SolutionCallback& on_box);

/// The solution log a run with checkpoints appends its solution boxes to: a short header
/// (a tag and the sides per box), then each box's lo and hi of every side as raw doubles.
/// A log may hold boxes found after its checkpoint was written (the run was killed before the
/// next); the checkpoint's count says where its boxes end.
class SolutionLog {
 public:
  /// Opens the log of the checkpoint at `checkpoint_path` for boxes of `sides` sides, keeping
  /// its first `kept` boxes (those of the checkpoint it continues, when that is this file) and
  /// dropping the rest; with `kept` 0 the log starts empty.
  SolutionLog(const std::string& checkpoint_path, std::size_t sides, std::size_t kept);
  SolutionLog(const SolutionLog&) = delete;
  SolutionLog& operator=(const SolutionLog&) = delete;
  SolutionLog(SolutionLog&&) = default;
  SolutionLog& operator=(SolutionLog&&) = default;

  void append(const Box& box);
  /// Hands what is buffered to the file system: before a checkpoint names the count.
  void flush();
  std::size_t count() const { return count_; }
  /// Closes and deletes the log (the run is whole: nothing is left to resume).
  void remove();

 private:
  std::string path_;
  std::size_t sides_;
  std::size_t count_;
  std::ofstream out_;
};

}  // namespace singc::detail
