// The runtime without MPI (SINGC_MPI off): there is no job to join. A solver that an MPI
// launcher started anyway refuses to run, since each rank would compute the whole set alone
// and all of them would write the same file.
#include "cli/cli_options.hpp"
#include "mpi/mpi_job.hpp"

namespace singc::detail {

std::unique_ptr<MpiJob> join_mpi_job(int& /*argc*/, char**& /*argv*/) {
  if (!launched_by_mpi_launcher()) return nullptr;
  throw UsageError(
      "this solver's runtime was built without MPI (SINGC_MPI=OFF), so under mpirun every "
      "rank would run the whole search; run it without mpirun, or rebuild singc with Open MPI");
}

}  // namespace singc::detail
