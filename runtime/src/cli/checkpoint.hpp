// Checkpoint files: what a run of one set needs to continue after it stopped or was killed,
// the solution boxes found and the boxes still open, with the options that made them.
#pragma once

#include <singc/solver.hpp>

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
  std::vector<Box> solutions;
  std::vector<OpenBox> open;
};

/// Writes the checkpoint to `path` atomically (a temporary file, then a rename).
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);

/// Reads a checkpoint; throws std::invalid_argument with the reason for a bad file.
Checkpoint read_checkpoint(const std::string& path);

/// Empty when `saved` was made by the same search as `now`, else what differs.
std::string checkpoint_mismatch(const Checkpoint& saved, const Checkpoint& now);

}  // namespace singc::detail
