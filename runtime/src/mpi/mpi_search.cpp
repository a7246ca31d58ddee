// The distributed search: every rank runs the threaded LocalSearch on its boxes while its
// main thread, the only one that calls MPI, trades boxes with the other ranks (an idle rank
// steals from a random victim), streams its solution boxes to rank 0, passes Safra's token,
// which tells when no box is left, and joins the coordinated checkpoints rank 0 orders.
#include "mpi/mpi_search.hpp"

#include "search/branch.hpp"
#include "search/local_search.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <deque>
#include <list>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>

namespace singc::detail {
namespace {

using Clock = std::chrono::steady_clock;
using Microseconds = std::chrono::microseconds;

/// How long the exchange sleeps when nothing happened: briefly while this rank waits for
/// something (it is idle, or thieves wait for its spare boxes), longer while it just works.
/// Polling every 0.25 ms throughout made a rank's search 4 % slower than a plain process
/// (RI of the 2-DOF arm at sigma 0.2, one rank), every 2 ms 0.5 %; a steal request waits
/// that long at a busy victim, less than one box of the 2-DOF arm takes (3 ms).
constexpr Microseconds poll_interval{250};
constexpr Microseconds busy_poll_interval{2000};
/// A thief refused by its victim waits this long before it asks another, doubling up to the
/// cap while refusals go on: at the start and at the end of a search, when most ranks are
/// idle, they would otherwise flood each other with requests.
constexpr Microseconds first_backoff{250};
constexpr Microseconds last_backoff{16000};

/// The messages of the search. Box messages carry work: they are Safra's basic messages,
/// the only ones that can make an idle rank busy. The others are control.
enum Tag : int {
  steal_tag = 1,     ///< thief to victim: boxes, please (no numbers)
  boxes_tag,         ///< victim to thief: open_box_numbers() of the boxes it gives
  no_boxes_tag,      ///< victim to thief: none to give, it is idle (no numbers)
  token_tag,         ///< Safra's token, rank r to r + 1: [sum of balances, 1 if black]
  stop_request_tag,  ///< rank to rank 0: a limit or a signal stopped it
  stop_tag,          ///< rank 0 to every rank: stop, the result is incomplete
  done_tag,          ///< rank 0 to every rank: no box is left anywhere
  progress_tag,      ///< rank to rank 0, for its progress reports: progress_numbers()
  solutions_tag,     ///< rank to rank 0: box_numbers() of solution boxes it found
  checkpoint_tag,    ///< rank 0 to every rank: a checkpoint now, [1 if the run stops after it]
};

/// A rank sends its solution boxes to rank 0 when this many have gathered, or this long
/// after the first of them: rank 0 writes them as they come, so no rank holds them all.
constexpr std::size_t solutions_per_message = 1024;
constexpr std::chrono::milliseconds solutions_delay{250};

/// How often a rank tells rank 0 how far it has come, when that has changed.
constexpr std::chrono::seconds progress_message_interval{1};

/// A rank's progress for a message: its solution boxes, boxes processed and the counts of its
/// share explored (exact as doubles: all below 2^53).
std::vector<double> progress_numbers(const SolverStats& stats) {
  std::vector<double> numbers{double(stats.solution_boxes), double(stats.boxes_processed)};
  for (const std::int64_t count : stats.explored.counts()) numbers.push_back(double(count));
  return numbers;
}

SolverStats progress_of_numbers(const std::vector<double>& numbers) {
  if (numbers.size() < 2) throw std::runtime_error("a progress message without its counts");
  SolverStats stats;
  stats.solution_boxes = static_cast<std::size_t>(numbers[0]);
  stats.boxes_processed = static_cast<std::size_t>(numbers[1]);
  std::vector<std::int64_t> counts;
  for (std::size_t k = 2; k < numbers.size(); ++k)
    counts.push_back(static_cast<std::int64_t>(numbers[k]));
  stats.explored = ExploredShare::of_counts(std::move(counts));
  return stats;
}

/// The latest progress of each rank but rank 0, for rank 0's reports of the whole job: the
/// exchange writes it, the search's workers read it.
class RankProgress {
 public:
  explicit RankProgress(int ranks) : ranks_(static_cast<std::size_t>(ranks)) {}

  void set(int rank, SolverStats stats) {
    std::lock_guard lock(mutex_);
    ranks_.at(static_cast<std::size_t>(rank)) = std::move(stats);
  }

  /// Rank 0's own progress with the others' latest added.
  SolverStats with_others(SolverStats mine) const {
    std::lock_guard lock(mutex_);
    for (const SolverStats& other : ranks_) {
      mine.solution_boxes += other.solution_boxes;
      mine.boxes_processed += other.boxes_processed;
      mine.explored.add(other.explored);
    }
    return mine;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<SolverStats> ranks_;
};

/// The solution boxes of a rank's workers on their way to rank 0: the workers add, the
/// exchange takes them for a message.
class SolutionOutbox {
 public:
  void add(const Box& box) {
    std::lock_guard lock(mutex_);
    if (boxes_.empty()) first_ = Clock::now();
    boxes_.push_back(box);
  }

  /// The boxes gathered, when they are many or waited long enough (or with `all`, any).
  std::vector<Box> take(bool all) {
    std::lock_guard lock(mutex_);
    if (boxes_.empty()) return {};
    if (!all && boxes_.size() < solutions_per_message && Clock::now() - first_ < solutions_delay)
      return {};
    return std::exchange(boxes_, {});
  }

 private:
  std::mutex mutex_;
  std::vector<Box> boxes_;
  Clock::time_point first_;
};

/// Rank 0's solution boxes, its workers' and those the other ranks send, passed to the
/// caller's callback one at a time.
class SolutionSink {
 public:
  explicit SolutionSink(SolutionCallback on_box) : on_box_(std::move(on_box)) {}

  void operator()(const Box& box) {
    std::lock_guard lock(mutex_);
    on_box_(box);
  }

 private:
  std::mutex mutex_;
  SolutionCallback on_box_;
};

struct Message {
  int source;
  int tag;
  std::vector<double> numbers;
};

int checked_count(std::size_t n) {
  if (n > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("a message of " + std::to_string(n) + " numbers is too long for MPI");
  return static_cast<int>(n);
}

/// Point-to-point messages, counted per peer so that drain() can take in every message
/// before the job moves on; sends do not block, and their buffers live until MPI is done
/// with them. Call drain() before destroying it.
class Messenger {
 public:
  explicit Messenger(MPI_Comm comm) : comm_(comm) {
    MPI_Comm_size(comm, &size_);
    sent_to_.assign(static_cast<std::size_t>(size_), 0);
    received_from_.assign(static_cast<std::size_t>(size_), 0);
  }

  void send(int to, Tag tag, std::vector<double> numbers = {}) {
    pending_.push_back({MPI_REQUEST_NULL, std::move(numbers)});
    Pending& p = pending_.back();
    MPI_Isend(p.numbers.data(), checked_count(p.numbers.size()), MPI_DOUBLE, to, tag, comm_,
              &p.request);
    ++sent_to_[static_cast<std::size_t>(to)];
    release_completed();
  }

  /// The next message that has arrived, if any.
  std::optional<Message> receive() {
    int arrived = 0;
    MPI_Message handle;
    MPI_Status status;
    MPI_Improbe(MPI_ANY_SOURCE, MPI_ANY_TAG, comm_, &arrived, &handle, &status);
    if (arrived == 0) return std::nullopt;
    return take(handle, status);
  }

  /// Collective, once the search is over: every rank learns how many messages each peer
  /// sent it, receives those still on their way (returned), and completes its own sends.
  std::vector<Message> drain() {
    std::vector<long long> sent_to_me(static_cast<std::size_t>(size_));
    MPI_Alltoall(sent_to_.data(), 1, MPI_LONG_LONG, sent_to_me.data(), 1, MPI_LONG_LONG, comm_);
    std::vector<Message> late;
    for (int peer = 0; peer < size_; ++peer) {
      const auto p = static_cast<std::size_t>(peer);
      while (received_from_[p] < sent_to_me[p]) {
        MPI_Message handle;
        MPI_Status status;
        MPI_Mprobe(peer, MPI_ANY_TAG, comm_, &handle, &status);
        late.push_back(take(handle, status));
      }
    }
    for (Pending& p : pending_) MPI_Wait(&p.request, MPI_STATUS_IGNORE);
    pending_.clear();
    return late;
  }

  /// Collective: every rank's numbers, concatenated in rank order on rank 0 (empty elsewhere).
  std::vector<double> gather(const std::vector<double>& mine) {
    return gather_numbers(comm_, mine);
  }

  std::size_t messages_sent() const {
    long long sum = 0;
    for (long long n : sent_to_) sum += n;
    return static_cast<std::size_t>(sum);
  }

 private:
  struct Pending {
    MPI_Request request;
    std::vector<double> numbers;
  };

  Message take(MPI_Message& handle, const MPI_Status& status) {
    int count = 0;
    MPI_Get_count(&status, MPI_DOUBLE, &count);
    Message m{status.MPI_SOURCE, status.MPI_TAG,
              std::vector<double>(static_cast<std::size_t>(count))};
    MPI_Mrecv(m.numbers.data(), count, MPI_DOUBLE, &handle, MPI_STATUS_IGNORE);
    ++received_from_[static_cast<std::size_t>(m.source)];
    return m;
  }

  void release_completed() {
    pending_.remove_if([](Pending& p) {
      int done = 0;
      MPI_Test(&p.request, &done, MPI_STATUS_IGNORE);
      return done != 0;
    });
  }

  MPI_Comm comm_;
  int size_ = 1;
  std::vector<long long> sent_to_, received_from_;
  std::list<Pending> pending_;  // a list: MPI reads each buffer where it was when sent
};

/// Safra's token: the sum of the balances of the ranks it has visited in this round, and
/// whether one of them received work since the token last passed it.
struct Token {
  long long balance = 0;
  bool black = false;
};

/// What a rank's exchange carries besides boxes and the token: the solution boxes on their
/// way to rank 0, the checkpoints, and the limits of the run.
struct RankDuties {
  SolutionOutbox* outbox = nullptr;  ///< ranks but 0: their workers' solution boxes
  SolutionSink* sink = nullptr;      ///< rank 0: where every rank's solution boxes go
  /// Rank 0: receives every open box of the job at each checkpoint; the other ranks need only
  /// know whether there are checkpoints (a stop then waits for the last one).
  CheckpointCallback on_checkpoint;
  double checkpoint_interval = 60.0;
  std::size_t max_boxes = 0;  ///< of this rank (0: no limit), as a plain process's

  bool checkpointing() const { return static_cast<bool>(on_checkpoint); }
};

/// One rank's side of the search beside its LocalSearch: it answers thieves, steals when
/// idle, passes the token, streams solution boxes to rank 0, takes part in checkpoints,
/// spreads a stop, and returns from run() when rank 0 says done.
///
/// Termination (Dijkstra, Feijen and van Gasteren's token ring with Safra's message counts):
/// a rank is passive when its search is idle; only a box message can make it busy again.
/// Each rank counts box messages sent minus received (its balance) and turns black when it
/// receives one. Rank 0, passive, sends a white token with sum 0 round the ring; a rank
/// passes it on only when passive, adding its balance, blackening it if the rank is black,
/// and turning white. Back at rank 0, passive, a white token with rank 0 white and sum plus
/// rank 0's balance zero proves that every rank is passive and no box is in flight: no rank
/// received work during the round, so each stayed passive since the token left it, and the
/// counts say no box message is still on its way. Otherwise rank 0 starts another round.
///
/// Checkpoints (rank 0 orders one every checkpoint_interval, and a last one when a rank is
/// stopped): each rank parks its workers, sends rank 0 its solution boxes, and takes in every
/// message still on its way to it (Messenger::drain, collective): then every open box of the
/// job is in exactly one rank's pool, and every solution box found from the boxes no longer
/// open is at rank 0. The pools are gathered on rank 0, which writes them with the solution
/// boxes so far; the workers go on. Nothing is sent while a checkpoint lasts, and the token and
/// the balances carry over it unchanged.
class Exchange {
 public:
  Exchange(Messenger& messenger, LocalSearch& search, int rank, int size, std::size_t box_size,
           const std::atomic<bool>* user_stop, std::atomic<bool>& stop, RankProgress& progress,
           RankDuties duties)
      : messenger_(messenger),
        search_(search),
        rank_(rank),
        size_(size),
        box_size_(box_size),
        user_stop_(user_stop),
        stop_(stop),
        progress_(progress),
        duties_(std::move(duties)),
        random_(static_cast<std::mt19937::result_type>(rank) + 1u) {}

  void run() {
    while (!done_) {
      bool busy = false;
      while (std::optional<Message> message = messenger_.receive()) {
        handle(*message);
        busy = true;
      }
      search_.rethrow_failure();
      watch_stop();
      watch_checkpoints();
      serve_thieves();
      steal();
      pass_token();
      send_progress();
      send_solutions(false);
      if (!busy && !done_)
        std::this_thread::sleep_for(waiting() ? poll_interval : busy_poll_interval);
    }
  }

  /// Once the search is over: the last solution boxes to rank 0, then every message still on
  /// its way taken in (collective). A box among them would be work lost, which the token
  /// ring rules out.
  void finish() {
    send_solutions(true);
    for (const Message& message : messenger_.drain()) {
      if (message.tag == boxes_tag)
        throw std::logic_error("boxes from rank " + std::to_string(message.source) +
                               " arrived after the end of the search was detected");
      handle(message);
    }
  }

 private:
  /// A checkpoint rank 0 has ordered and this rank has not yet taken.
  enum class Order { none, next, last };

  bool stopping() const { return stop_.load(); }

  /// Whether this rank waits on others (a reply, work, the token) or others wait on it.
  bool waiting() const { return !thieves_.empty() || search_.idle(); }

  /// Takes in a message. It sends nothing: it also takes in the messages drained during a
  /// checkpoint, when nothing may be sent.
  void handle(const Message& message) {
    switch (message.tag) {
      case steal_tag:
        thieves_.push_back(message.source);
        break;
      case boxes_tag:
        receive_boxes(message);
        break;
      case no_boxes_tag:
        refused();
        break;
      case token_tag:
        token_ = Token{static_cast<long long>(message.numbers.at(0)), message.numbers.at(1) != 0.0};
        break;
      case stop_request_tag:
        stop_requested_ = true;
        break;
      case stop_tag:
        stop_.store(true);
        break;
      case done_tag:
        done_ = true;
        break;
      case progress_tag:
        progress_.set(message.source, progress_of_numbers(message.numbers));
        break;
      case solutions_tag:
        for (const Box& box : boxes_of_numbers(message.numbers, box_size_)) (*duties_.sink)(box);
        break;
      case checkpoint_tag:
        checkpoint_ordered_ = message.numbers.at(0) != 0.0 ? Order::last : Order::next;
        break;
      default:
        throw std::logic_error("a message with the unknown tag " + std::to_string(message.tag) +
                               " from rank " + std::to_string(message.source));
    }
  }

  void receive_boxes(const Message& message) {
    --balance_;
    black_ = true;
    asking_ = false;
    backoff_ = first_backoff;
    search_.add(open_boxes_of_numbers(message.numbers, box_size_));
  }

  void refused() {
    asking_ = false;
    next_steal_ = Clock::now() + backoff_;
    backoff_ = std::min(2 * backoff_, last_backoff);
  }

  /// A stop of this rank (a signal, the deadline, its --max-boxes) stops them all: with
  /// checkpoints after a last one, which rank 0 orders; without, at once, the open boxes
  /// dropped, so the result is incomplete whatever the others do.
  void watch_stop() {
    if (rank_ == 0 && stop_requested_) {
      stop_requested_ = false;
      stop_job();
    }
    if (stop_announced_) return;
    const bool limit =
        duties_.max_boxes > 0 && search_.so_far().boxes_processed >= duties_.max_boxes;
    const bool stopped_here =
        (user_stop_ != nullptr && user_stop_->load()) || limit || search_.ended_early();
    if (!stopped_here) return;
    stop_announced_ = true;
    if (!duties_.checkpointing()) stop_.store(true);
    if (rank_ == 0) {
      stop_job();
    } else {
      messenger_.send(0, stop_request_tag);
    }
  }

  /// Rank 0 stops every rank, once: after a last checkpoint, or at once.
  void stop_job() {
    if (stop_ordered_) return;
    stop_ordered_ = true;
    if (duties_.checkpointing()) {
      order_checkpoint(Order::last);
      return;
    }
    stop_.store(true);
    for (int r = 1; r < size_; ++r) messenger_.send(r, stop_tag);
  }

  /// Rank 0 orders the checkpoints when they are due; every rank takes part in one ordered.
  void watch_checkpoints() {
    if (rank_ == 0 && duties_.checkpointing() && !stop_ordered_ && Clock::now() >= next_checkpoint_)
      order_checkpoint(Order::next);
    if (checkpoint_ordered_ == Order::none) return;
    const bool last = checkpoint_ordered_ == Order::last;
    checkpoint_ordered_ = Order::none;
    take_checkpoint(last);
  }

  void order_checkpoint(Order order) {
    for (int r = 1; r < size_; ++r)
      messenger_.send(r, checkpoint_tag, {order == Order::last ? 1.0 : 0.0});
    checkpoint_ordered_ = order;
  }

  /// This rank's part of a checkpoint (see the class comment); a last one stops the search.
  void take_checkpoint(bool last) {
    search_.pause();
    send_solutions(true);
    for (const Message& message : messenger_.drain()) handle(message);
    const std::vector<double> open = messenger_.gather(open_box_numbers(search_.open_boxes()));
    if (rank_ == 0) duties_.on_checkpoint(open_boxes_of_numbers(open, box_size_));
    if (last) {
      stop_announced_ = stop_ordered_ = true;
      stop_.store(true);  // the open boxes are saved: the search may drop them
    }
    search_.resume();
    next_checkpoint_ = Clock::now() + checkpoint_interval();
  }

  Clock::duration checkpoint_interval() const {
    return std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(duties_.checkpoint_interval));
  }

  /// Answers waiting thieves in turn: boxes when the search can spare some, a refusal once
  /// it is idle (it cannot get busy but by a box message). Meanwhile busy workers are asked
  /// to pool their oldest box, which they do after the box at hand.
  void serve_thieves() {
    while (!thieves_.empty()) {
      const int thief = thieves_.front();
      if (stopping() || search_.idle()) {
        messenger_.send(thief, no_boxes_tag);
      } else {
        std::vector<OpenBox> spare = search_.take_spare();
        if (spare.empty()) break;
        ++balance_;
        messenger_.send(thief, boxes_tag, open_box_numbers(spare));
      }
      thieves_.pop_front();
    }
    search_.want_spare(!thieves_.empty());
  }

  void steal() {
    if (size_ == 1 || asking_ || done_ || stopping() || Clock::now() < next_steal_) return;
    if (!search_.idle()) return;
    std::uniform_int_distribution<int> pick(0, size_ - 2);
    int victim = pick(random_);
    if (victim >= rank_) ++victim;  // anyone but this rank
    messenger_.send(victim, steal_tag);
    asking_ = true;
  }

  void send_token(const Token& token) {
    messenger_.send((rank_ + 1) % size_, token_tag,
                    {static_cast<double>(token.balance), token.black ? 1.0 : 0.0});
  }

  void pass_token() {
    if (done_ || !search_.idle()) return;  // only a passive rank moves the token
    if (rank_ == 0 && !probing_) {
      probing_ = true;
      black_ = false;
      send_token(Token{});
      return;
    }
    if (!token_) return;
    const Token token = *token_;
    token_.reset();
    if (rank_ != 0) {
      send_token(Token{token.balance + balance_, token.black || black_});
      black_ = false;
      return;
    }
    probing_ = false;  // the round is over; the next iteration starts another if need be
    if (!token.black && !black_ && token.balance + balance_ == 0) finish_job();
  }

  /// A rank but 0 tells rank 0 how far it has come now and then, when it has moved on.
  void send_progress() {
    if (rank_ == 0 || Clock::now() < next_progress_) return;
    next_progress_ = Clock::now() + progress_message_interval;
    const SolverStats so_far = search_.so_far();
    if (so_far.boxes_processed == sent_boxes_) return;
    messenger_.send(0, progress_tag, progress_numbers(so_far));
    sent_boxes_ = so_far.boxes_processed;
  }

  /// A rank but 0 sends rank 0 its solution boxes when enough have gathered (with `all`,
  /// whatever there is).
  void send_solutions(bool all) {
    if (duties_.outbox == nullptr) return;
    const std::vector<Box> boxes = duties_.outbox->take(all);
    if (!boxes.empty()) messenger_.send(0, solutions_tag, box_numbers(boxes));
  }

  /// Rank 0, on proof that no box is left: every rank may stop.
  void finish_job() {
    for (int r = 1; r < size_; ++r) messenger_.send(r, done_tag);
    done_ = true;
  }

  Messenger& messenger_;
  LocalSearch& search_;
  const int rank_, size_;
  const std::size_t box_size_;
  const std::atomic<bool>* user_stop_;  // the process's stop flag (signals, deadline)
  std::atomic<bool>& stop_;             // the flag the local search stops on
  RankProgress& progress_;              // rank 0: the others' latest progress
  const RankDuties duties_;
  std::mt19937 random_;
  std::deque<int> thieves_;  // ranks waiting for an answer, in arrival order
  bool asking_ = false;      // a steal request of this rank awaits its answer
  Clock::time_point next_steal_ = Clock::now();
  Microseconds backoff_ = first_backoff;
  long long balance_ = 0;  // box messages sent minus received
  bool black_ = false;
  std::optional<Token> token_;  // held until this rank is passive
  bool probing_ = false;        // rank 0: a token is on its round
  bool stop_announced_ = false, stop_ordered_ = false;
  bool stop_requested_ = false;  // rank 0: another rank was stopped
  Order checkpoint_ordered_ = Order::none;
  Clock::time_point next_checkpoint_ = Clock::now() + checkpoint_interval();
  bool done_ = false;
  Clock::time_point next_progress_ = Clock::now() + progress_message_interval;
  std::size_t sent_boxes_ = 0;  // boxes processed at the last progress message
};

}  // namespace

namespace {

/// Appends lo and hi of every side of `box`.
void append_sides(const Box& box, std::vector<double>& numbers) {
  for (const Interval& side : box) {
    numbers.push_back(side.lo);
    numbers.push_back(side.hi);
  }
}

}  // namespace

std::vector<double> gather_numbers(MPI_Comm comm, const std::vector<double>& mine) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int count = checked_count(mine.size());
  std::vector<int> counts(rank == 0 ? std::size_t(size) : 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<int> offsets(counts.size());
  std::size_t total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    offsets[r] = checked_count(total);
    total += static_cast<std::size_t>(counts[r]);
  }
  checked_count(total);
  std::vector<double> all(total);
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
              0, comm);
  return all;
}

std::vector<double> box_numbers(const std::vector<Box>& boxes) {
  std::vector<double> numbers;
  for (const Box& box : boxes) append_sides(box, numbers);
  return numbers;
}

std::vector<double> open_box_numbers(const std::vector<OpenBox>& boxes) {
  std::vector<double> numbers;
  for (const OpenBox& open : boxes) {
    append_sides(open.box, numbers);
    numbers.push_back(double(open.depth));  // exact: depths are far below 2^53
  }
  return numbers;
}

std::vector<OpenBox> open_boxes_of_numbers(const std::vector<double>& numbers,
                                           std::size_t box_size) {
  const std::size_t per_box = 2 * box_size + 1;
  if (numbers.size() % per_box != 0)
    throw std::runtime_error("a message of " + std::to_string(numbers.size()) +
                             " numbers for open boxes of " + std::to_string(box_size) +
                             " sides: the ranks are not running the same search");
  std::vector<OpenBox> boxes(numbers.size() / per_box, OpenBox{Box(box_size), 0});
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const double* n = numbers.data() + b * per_box;
    for (std::size_t i = 0; i < box_size; ++i) boxes[b].box[i] = Interval{n[2 * i], n[2 * i + 1]};
    boxes[b].depth = static_cast<int>(n[2 * box_size]);
  }
  return boxes;
}

std::vector<Box> boxes_of_numbers(const std::vector<double>& numbers, std::size_t box_size) {
  const std::size_t per_box = 2 * box_size;
  if (per_box == 0 || numbers.size() % per_box != 0)
    throw std::runtime_error("a message of " + std::to_string(numbers.size()) +
                             " numbers for boxes of " + std::to_string(box_size) +
                             " sides: the ranks are not running the same search");
  std::vector<Box> boxes(numbers.size() / per_box, Box(box_size));
  for (std::size_t k = 0; k < numbers.size(); k += 2) {
    boxes[k / per_box][(k % per_box) / 2] = Interval{numbers[k], numbers[k + 1]};
  }
  return boxes;
}

SolverStats distributed_search(MPI_Comm comm, const QuadraticSystem& system,
                               const SolverOptions& options, const DistributedStart& start,
                               const SolutionCallback& on_solution,
                               const ProgressCallback& on_progress) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  // Outside the try: an abort must not wait in the destructor for sends no one receives.
  Messenger messenger(comm);
  try {
    std::atomic<bool> stop{false};
    SolverOptions local = options;
    local.stop = &stop;
    local.start.clear();
    // The exchange watches the limit, which with checkpoints must wait for the last one.
    local.max_boxes = 0;
    local.on_checkpoint = {};
    // Rank 0 starts with the whole search (or what a checkpoint left); the others steal.
    std::vector<OpenBox> boxes;
    if (rank == 0) boxes = start.resumed ? start.open : start_boxes(system, options);
    // Rank 0 reports the job's progress: its own and the latest of every other rank.
    RankProgress others(size);
    ProgressCallback progress;
    if (on_progress) {
      progress = [&on_progress, &others](const SolverStats& mine, std::size_t open) {
        on_progress(others.with_others(mine), open);
      };
    }
    SolutionSink sink(on_solution);
    SolutionOutbox outbox;
    RankDuties duties;
    duties.on_checkpoint = options.on_checkpoint;
    duties.checkpoint_interval = options.checkpoint_interval;
    duties.max_boxes = options.max_boxes;
    SolutionCallback found;
    if (rank == 0) {
      duties.sink = &sink;
      found = [&sink](const Box& box) { sink(box); };
    } else {
      duties.outbox = &outbox;
      found = [&outbox](const Box& box) { outbox.add(box); };
    }
    const bool nothing_left = rank == 0 && start.resumed && start.open.empty();
    LocalSearch search(system, local, std::move(boxes), found, progress,
                       LocalSearch::Ending::on_finish);
    Exchange exchange(messenger, search, rank, size, system.variables.size(), options.stop, stop,
                      others, std::move(duties));
    exchange.run();
    // The token ring proved every rank idle; finish() would drop boxes still held.
    if (!search.idle())
      throw std::logic_error("the end of the search was announced while this rank had boxes");
    SolverStats stats = search.finish();
    exchange.finish();
    // A checkpoint with no box open was a finished search: all of it was explored.
    if (nothing_left) stats.explored = ExploredShare::leaving({});
    stats.messages = messenger.messages_sent();
    return stats;
  } catch (const std::exception& e) {
    abort_job(comm, e.what());
  }
}

}  // namespace singc::detail
