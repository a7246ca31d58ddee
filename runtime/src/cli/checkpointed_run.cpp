// A run's checkpoints: the resumed checkpoint checked against this run's options, its
// solutions replayed and logged again, and each new checkpoint written after its log.
#include "cli/checkpointed_run.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace singc::detail {
namespace {

/// The checkpoint of this run, without its boxes: what a resumed run must match.
Checkpoint checkpoint_header(const std::string& mechanism, const CliOptions& options,
                             const QuadraticSystem& system) {
  Checkpoint c;
  c.mechanism = mechanism;
  c.set = options.info.set;
  c.sigma = options.solver.sigma;
  c.rho = options.solver.rho;
  c.epsilon = options.binding.epsilon;
  c.parameters = options.binding.parameters;
  c.fixes.assign(options.binding.fixes.begin(), options.binding.fixes.end());
  c.sides = system.variables.size();
  return c;
}

/// The checkpoint of an earlier run to continue (--resume), checked against this run's header.
Checkpoint resumed(const Checkpoint& header, const std::string& path) {
  Checkpoint saved;
  try {
    saved = read_checkpoint(path);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--resume: ") + e.what());
  }
  if (const std::string why = checkpoint_mismatch(saved, header); !why.empty())
    throw UsageError("--resume " + path + ": the checkpoint is of another run (" + why +
                     "); resume it with the options that made it");
  return saved;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  const bool equivalent = std::filesystem::equivalent(a, b, error);
  return !error ? equivalent
                : std::filesystem::weakly_canonical(a) == std::filesystem::weakly_canonical(b);
}

}  // namespace

CheckpointedRun::CheckpointedRun(const std::string& mechanism, const CliOptions& options,
                                 const QuadraticSystem& system)
    : state_(checkpoint_header(mechanism, options, system)),
      resume_path_(options.resume),
      path_(options.checkpoint),
      resumed_(!options.resume.empty()) {
  if ((resumed_ || !path_.empty()) && !system.alternatives.empty())
    throw UsageError("--checkpoint and --resume: the set '" + system.set +
                     "' is a union of systems (a reduced leg's gimbal lock is one), and a "
                     "checkpoint holds one search; --legs full has one system per set");
  std::size_t kept = 0;
  if (resumed_) {
    const Checkpoint header = state_;
    state_ = resumed(header, resume_path_);
    finished_before_ = state_.open.empty();
    same_file_ = !path_.empty() && same_file(path_, resume_path_);
    if (same_file_) kept = state_.solutions;
  }
  if (path_.empty()) return;
  try {
    log_.emplace(path_, state_.sides, kept);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--resume: ") + e.what());
  }
}

std::vector<OpenBox> CheckpointedRun::take_open() {
  std::vector<OpenBox> open = std::move(state_.open);
  state_.open.clear();
  return open;
}

std::size_t CheckpointedRun::replay(const SolutionCallback& on_box) {
  if (!resumed_) return 0;
  try {
    replay_solutions(resume_path_, state_, [&](const Box& box) {
      on_box(box);
      if (log_ && !same_file_) log_->append(box);
    });
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--resume: ") + e.what());
  }
  return state_.solutions;
}

void CheckpointedRun::found(const Box& box) {
  if (log_) log_->append(box);
}

void CheckpointedRun::save(const std::vector<OpenBox>& open) {
  log_->flush();
  state_.solutions = log_->count();
  state_.open = open;
  write_checkpoint(path_, state_);
  state_.open.clear();
}

void CheckpointedRun::finish(bool complete) {
  if (!log_) return;
  if (complete) {
    std::remove(path_.c_str());  // the result is whole: nothing left to resume
    log_->remove();
    return;
  }
  std::cerr << "checkpoint: the open boxes are saved in " << path_ << " (the solution boxes in "
            << solution_log_path(path_) << "); continue with --resume " << path_ << std::endl;
}

}  // namespace singc::detail
