// The MPI job of a solver started by mpirun: MPI's lifetime, the agreements before the
// search, and the collection of every rank's boxes and counts on rank 0 after it. With
// mpi_search.cpp it is libsingc_mpi.so, which the runtime loads only under an MPI launcher.
#include "mpi/mpi_search.hpp"
#include "search/union_search.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <iostream>
#include <stdexcept>
#include <thread>

namespace singc::detail {
namespace {

/// The counts of SolverStats that a rank sends to rank 0, as doubles (exact below 2^53).
enum StatsField {
  solution_boxes_field,
  boxes_processed_field,
  empty_boxes_field,
  splits_field,
  lps_solved_field,
  refined_boxes_field,
  refined_pieces_field,
  certified_coarse_field,
  messages_field,
  seconds_field,
  cpu_seconds_field,
  peak_memory_field,
  stats_fields,
};

std::array<double, stats_fields> stats_numbers(const SolverStats& s) {
  std::array<double, stats_fields> n{};
  n[solution_boxes_field] = double(s.solution_boxes);
  n[boxes_processed_field] = double(s.boxes_processed);
  n[empty_boxes_field] = double(s.empty_boxes);
  n[splits_field] = double(s.splits);
  n[lps_solved_field] = double(s.lps_solved);
  n[refined_boxes_field] = double(s.refined_boxes);
  n[refined_pieces_field] = double(s.refined_pieces);
  n[certified_coarse_field] = double(s.certified_coarse);
  n[messages_field] = double(s.messages);
  n[seconds_field] = s.seconds;
  n[cpu_seconds_field] = s.cpu_seconds;
  n[peak_memory_field] = s.peak_memory_mb;
  return n;
}

/// The job's statistics from every rank's numbers (stats_fields per rank, in rank order):
/// counts and CPU time summed, wall time and peak memory those of the largest rank.
SolverStats summed_stats(const std::vector<double>& all, int ranks, int threads) {
  SolverStats total;
  total.ranks = ranks;
  total.threads = threads;
  for (int r = 0; r < ranks; ++r) {
    const double* n = all.data() + static_cast<std::ptrdiff_t>(r) * stats_fields;
    const auto count = [n](StatsField f) { return static_cast<std::size_t>(n[f]); };
    total.solution_boxes += count(solution_boxes_field);
    total.boxes_processed += count(boxes_processed_field);
    total.empty_boxes += count(empty_boxes_field);
    total.splits += count(splits_field);
    total.lps_solved += count(lps_solved_field);
    total.refined_boxes += count(refined_boxes_field);
    total.refined_pieces += count(refined_pieces_field);
    total.certified_coarse += count(certified_coarse_field);
    total.messages += count(messages_field);
    total.seconds = std::max(total.seconds, n[seconds_field]);
    total.cpu_seconds += n[cpu_seconds_field];
    total.peak_memory_mb = std::max(total.peak_memory_mb, n[peak_memory_field]);
    total.boxes_per_rank.push_back(count(boxes_processed_field));
  }
  return total;
}

class OpenMpiJob final : public MpiJob {
 public:
  OpenMpiJob(int& argc, char**& argv) {
    // Funneled: the worker threads never call MPI, only the thread that runs the exchange.
    int provided = MPI_THREAD_SINGLE;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw std::runtime_error("MPI_Init_thread failed");
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("this MPI gives no thread support (MPI_THREAD_FUNNELED)");
    }
    // A communicator of our own: no tag of ours can meet a message of anyone else.
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    default_threads_ = cores_per_rank_here();
  }

  ~OpenMpiJob() override {
    MPI_Comm_free(&comm_);
    MPI_Finalize();
  }

  OpenMpiJob(const OpenMpiJob&) = delete;
  OpenMpiJob& operator=(const OpenMpiJob&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  int default_threads() const override { return default_threads_; }

  bool same_as_rank_0(const std::string& fingerprint) override {
    std::string reference = fingerprint;
    long long length = static_cast<long long>(reference.size());
    MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, comm_);
    if (length > INT_MAX) throw std::runtime_error("an over-long description of the search");
    reference.resize(static_cast<std::size_t>(length));
    MPI_Bcast(reference.data(), static_cast<int>(length), MPI_CHAR, 0, comm_);
    return reference.empty() || reference == fingerprint;
  }

  JobOutcome agree(int severity) override {
    // MAXLOC: the largest value and, among equal ones, the lowest rank.
    struct {
      int value, rank;
    } mine{severity, rank_}, worst{0, 0};
    MPI_Allreduce(&mine, &worst, 1, MPI_2INT, MPI_MAXLOC, comm_);
    return {worst.value, worst.rank};
  }

  SolverStats search(const QuadraticSystem& system, const SolverOptions& options,
                     const DistributedStart& start, const SolutionCallback& on_solution,
                     const ProgressCallback& on_progress) override {
    if (system.alternatives.empty())
      return distributed_search(comm_, system, options, start, on_solution, on_progress);
    if (start.resumed)
      throw std::invalid_argument("the set '" + system.set +
                                  "' is a union of systems, and a checkpoint holds one search");
    // Every rank takes each system of the union in turn, or none does, so that each search is
    // collective. Rank 0 carries each search's share of the whole job (the others none), so
    // that collect()'s sum of the ranks' shares is the mean over the systems, whole when each is.
    const auto part_search = [this, &start](const QuadraticSystem& part, const SolverOptions& left,
                                            const SolutionCallback& on_box,
                                            const ProgressCallback& progress) {
      SolverStats found = distributed_search(comm_, part, left, start, on_box, progress);
      const ExploredShare job = summed_share(found.explored);
      found.explored = rank_ == 0 ? job : ExploredShare{};
      int complete = found.complete ? 1 : 0;
      MPI_Allreduce(MPI_IN_PLACE, &complete, 1, MPI_INT, MPI_MIN, comm_);
      found.complete = complete != 0;
      return found;
    };
    const auto go_on = [this](bool stop_here) {
      int stop = stop_here ? 1 : 0;
      MPI_Allreduce(MPI_IN_PLACE, &stop, 1, MPI_INT, MPI_MAX, comm_);
      return stop == 0;
    };
    return search_union(system, options, on_solution, on_progress, part_search, go_on);
  }

  SolverStats collect(const SolverStats& mine) override {
    const std::array<double, stats_fields> numbers = stats_numbers(mine);
    std::vector<double> all(rank_ == 0 ? std::size_t(stats_fields) * std::size_t(size_) : 0);
    MPI_Gather(numbers.data(), stats_fields, MPI_DOUBLE, all.data(), stats_fields, MPI_DOUBLE, 0,
               comm_);
    int complete = mine.complete ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &complete, 1, MPI_INT, MPI_MIN, comm_);
    const ExploredShare explored = summed_share(mine.explored);
    SolverStats result = mine;
    if (rank_ == 0) {
      result = summed_stats(all, size_, mine.threads);
      result.explored = explored;
    }
    result.complete = complete != 0;
    return result;
  }

  void barrier() override { MPI_Barrier(comm_); }

  std::vector<double> broadcast(std::vector<double> numbers) override {
    long long count = static_cast<long long>(numbers.size());
    MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, comm_);
    if (count > INT_MAX) throw std::runtime_error("too many numbers to broadcast in one message");
    numbers.resize(static_cast<std::size_t>(count));
    MPI_Bcast(numbers.data(), static_cast<int>(count), MPI_DOUBLE, 0, comm_);
    return numbers;
  }

  std::vector<double> gather(const std::vector<double>& mine) override {
    return gather_numbers(comm_, mine);
  }

 private:
  void end_job(const std::string& message) override { abort_job(comm_, message); }

  /// The cores of this node shared among the job's ranks on it. Collective, hence asked at
  /// the start, when every rank is sure to ask too.
  int cores_per_rank_here() const {
    MPI_Comm node;
    MPI_Comm_split_type(comm_, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
    int ranks_here = 1;
    MPI_Comm_size(node, &ranks_here);
    MPI_Comm_free(&node);
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, cores / ranks_here);
  }

  /// The ranks' shares added up, on rank 0 (collective).
  ExploredShare summed_share(const ExploredShare& mine) {
    std::vector<long long> counts(mine.counts().begin(), mine.counts().end());
    long long depths = static_cast<long long>(counts.size());
    MPI_Allreduce(MPI_IN_PLACE, &depths, 1, MPI_LONG_LONG, MPI_MAX, comm_);
    if (depths > INT_MAX) throw std::runtime_error("a search too deep to add up its share");
    counts.resize(static_cast<std::size_t>(depths), 0);
    std::vector<long long> sum(counts.size(), 0);
    MPI_Reduce(counts.data(), sum.data(), static_cast<int>(depths), MPI_LONG_LONG, MPI_SUM, 0,
               comm_);
    return ExploredShare::of_counts(std::vector<std::int64_t>(sum.begin(), sum.end()));
  }

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0;
  int size_ = 1;
  int default_threads_ = 1;
};

}  // namespace

void abort_job(MPI_Comm comm, const std::string& message) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::string line = message;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::cerr << "error: rank " << rank << " of " << size << ": " << line << std::endl;
  MPI_Abort(comm, 1);
  std::abort();  // MPI_Abort does not return; this says so to the compiler
}

}  // namespace singc::detail

// The entry of libsingc_mpi.so, which mpi_plugin.cpp's join_mpi_job() loads and calls.
extern "C" void singc_start_mpi_job(int& argc, char**& argv,
                                    std::unique_ptr<singc::detail::MpiJob>& job) {
  job = std::make_unique<singc::detail::OpenMpiJob>(argc, argv);
}
