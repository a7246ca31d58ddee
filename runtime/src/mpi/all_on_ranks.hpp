// The set `all` over the ranks of an MPI job: singular_configurations' steps, each shared.
#pragma once

#include "mpi/mpi_job.hpp"

#include <singc/singular_set.hpp>

namespace singc::detail {

/// singular_configurations() on every rank of `job` (collective): the forward and inverse
/// searches distributed (MpiJob::search), the hulls planned on rank 0 and sent to every rank,
/// each rank labelling every size-th of them (rank r those k = r mod size: neighbours in the
/// plan spread over the ranks), and the labels gathered on rank 0, which calls on_box for
/// every box in plan order: the boxes and the order of one process. On rank 0 the statistics
/// are the job's (forward, inverse and membership each summed by MpiJob::collect); elsewhere
/// this rank's. on_progress is called on rank 0 only.
SingularityStats all_on_ranks(MpiJob& job, const SingularitySystems& systems,
                              const SolverOptions& options,
                              const std::function<void(const LabelledBox&)>& on_box,
                              const PhaseProgressCallback& on_progress,
                              const QuadraticSystem* workspace);

}  // namespace singc::detail
