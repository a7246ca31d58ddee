// The ranks of an MPI job as solver_main sees them, without MPI's headers: the job is
// mpi_job.cpp and mpi_search.cpp when built with SINGC_MPI, no_mpi.cpp's refusal without.
#pragma once

#include <singc/solver.hpp>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace singc::detail {

/// Whether an MPI launcher started this process: Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE,
/// PMIx launchers (prterun, srun --mpi=pmix) PMIX_RANK, Hydra and Slurm's PMI-2 PMI_RANK. A
/// plain process does not initialise MPI at all rather than as a singleton: singleton MPI_Init
/// in Open MPI 4 forks an orted daemon and creates a directory of its own under /tmp (seen here,
/// as root), side effects and a third of a second that a solver run on its own must not pay.
inline bool launched_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

/// Where rank 0 starts a distributed search: from the system's initial box, or from the open
/// boxes of a checkpoint (none: the checkpointed search was finished).
struct DistributedStart {
  bool resumed = false;
  std::vector<OpenBox> open;
};

/// The outcome of every rank's setup (MpiJob::agree): the worst, and the lowest rank with it.
struct JobOutcome {
  int severity;
  int rank;
};

/// Membership of an MPI job, from MPI_Init to MPI_Finalize (the destructor). Only the thread
/// that created it may call it. Every call but rank(), size(), default_threads() and abort()
/// is collective: each rank must make it, in the same order.
class MpiJob {
 public:
  virtual ~MpiJob() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Worker threads per rank when --threads is not given: the cores of this node shared
  /// among the job's ranks on it, at least one.
  virtual int default_threads() const = 0;
  /// Whether `fingerprint` equals rank 0's; true as well when rank 0's is empty (its setup
  /// failed, which it reports itself).
  virtual bool same_as_rank_0(const std::string& fingerprint) = 0;
  /// Every rank's setup severity (0: ready to search): the largest, and the lowest rank that
  /// has it, the one to report it.
  virtual JobOutcome agree(int severity) = 0;
  /// Branch-and-prune of `system` over every rank, options.threads workers each, from `start`
  /// on rank 0 (options.start is not used); boxes move between ranks as they run out of work.
  /// Every rank's solution boxes stream to rank 0, whose on_solution gets each as it arrives,
  /// one at a time (from its workers and its exchange thread). With options.on_checkpoint
  /// (on every rank) rank 0's is called about every options.checkpoint_interval seconds with
  /// every open box of the job, and once more when a rank is stopped (a signal, the deadline,
  /// its options.max_boxes); the solution boxes passed to on_solution before it and these open
  /// boxes hold every solution. Returns once no box is left anywhere: this rank's counts
  /// (messages: the point-to-point messages it sent). On rank 0 on_progress reports the job's
  /// counts. A failure here ends the whole job (abort()).
  virtual SolverStats search(const QuadraticSystem& system, const SolverOptions& options,
                             const DistributedStart& start, const SolutionCallback& on_solution,
                             const ProgressCallback& on_progress) = 0;
  /// The counts of every rank summed on rank 0 (boxes_per_rank filled in); elsewhere this
  /// rank's own. `complete` is the job's on every rank.
  virtual SolverStats collect(const SolverStats& mine) = 0;
  /// Returns once every rank has called it.
  virtual void barrier() = 0;
  /// Rank 0's `numbers`, on every rank.
  virtual std::vector<double> broadcast(std::vector<double> numbers) = 0;
  /// Every rank's numbers, concatenated in rank order on rank 0 (empty elsewhere).
  virtual std::vector<double> gather(const std::vector<double>& mine) = 0;
  /// Ends every rank of the job: `message` on stderr as an `error:` line naming this rank,
  /// then MPI_Abort with exit code 1.
  [[noreturn]] void abort(const std::string& message) {
    end_job(message);
    std::abort();  // not reached: end_job() must not return, and this keeps the promise if it did
  }

 private:
  /// abort() without the promise: MPI_Abort, which does not return.
  virtual void end_job(const std::string& message) = 0;
};

/// The job this process belongs to, with MPI initialised, when an MPI launcher started it;
/// null for a plain process. Throws UsageError when the runtime was built without MPI but
/// a launcher started it, std::runtime_error when MPI cannot start.
std::unique_ptr<MpiJob> join_mpi_job(int& argc, char**& argv);

}  // namespace singc::detail
