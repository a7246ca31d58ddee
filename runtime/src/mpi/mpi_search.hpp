// Private to the MPI build of the runtime (mpi_job.cpp, mpi_search.cpp): the distributed
// search and what both files need to move boxes and to end a job.
#pragma once

#include <mpi.h>

#include "mpi/mpi_job.hpp"

#include <string>
#include <vector>

namespace singc::detail {

/// The search of MpiJob::search over the ranks of `comm` (see mpi_search.cpp for how).
SolverStats distributed_search(MPI_Comm comm, const QuadraticSystem& system,
                               const SolverOptions& options, const DistributedStart& start,
                               const SolutionCallback& on_solution,
                               const ProgressCallback& on_progress);

/// Collective: every rank's numbers, concatenated in rank order on rank 0 (empty elsewhere).
/// Throws std::runtime_error when they are too many for one MPI message.
std::vector<double> gather_numbers(MPI_Comm comm, const std::vector<double>& mine);

/// Open boxes as one array of numbers for a message: each box's sides (lo, hi) and its depth.
std::vector<double> open_box_numbers(const std::vector<OpenBox>& boxes);

/// The open boxes of open_box_numbers(), each of `box_size` sides; throws std::runtime_error
/// as boxes_of_numbers() does.
std::vector<OpenBox> open_boxes_of_numbers(const std::vector<double>& numbers,
                                           std::size_t box_size);

/// Boxes as one array of numbers, lo and hi of every side in turn, for a message.
std::vector<double> box_numbers(const std::vector<Box>& boxes);

/// The boxes of box_numbers(), each of `box_size` sides. Throws std::runtime_error when the
/// numbers do not make whole boxes (the ranks would not be running the same search).
std::vector<Box> boxes_of_numbers(const std::vector<double>& numbers, std::size_t box_size);

/// The `error:` line naming this rank, then MPI_Abort: every rank of `comm` ends, and
/// mpirun exits with code 1.
[[noreturn]] void abort_job(MPI_Comm comm, const std::string& message);

}  // namespace singc::detail
