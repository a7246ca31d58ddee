// The parallel search: any number of threads gives the same set of solution boxes as one
// thread (only their order differs), the same counts, and a worker's failure reaches the
// caller as an exception. Checkpoints: a stopped search continues from its open boxes. Two
// LocalSearch objects that hand boxes to each other, as the ranks of an MPI run do, give the
// boxes of one search.
#include <catch2/catch.hpp>

#include <algorithm>
#include <mutex>
#include <thread>

#include <singc/solver.hpp>

#include "search/local_search.hpp"
#include "test_models.hpp"

namespace {

/// Lexicographic order on the sides, so that sets of boxes compare whatever the threads did.
void sort_boxes(std::vector<singc::Box>& boxes) {
  std::sort(boxes.begin(), boxes.end(), [](const singc::Box& a, const singc::Box& b) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].lo != b[i].lo) return a[i].lo < b[i].lo;
      if (a[i].hi != b[i].hi) return a[i].hi < b[i].hi;
    }
    return false;
  });
}

std::vector<singc::Box> solve_with(const singc::QuadraticSystem& system, double sigma, int threads,
                                   singc::SolverStats* stats = nullptr) {
  singc::SolverOptions options;
  options.sigma = sigma;
  options.threads = threads;
  std::vector<singc::Box> boxes;
  const auto s = singc::solve(system, options, [&](const singc::Box& b) { boxes.push_back(b); });
  if (stats) *stats = s;
  sort_boxes(boxes);
  return boxes;
}

bool same(const std::vector<singc::Box>& a, const std::vector<singc::Box>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < a[k].size(); ++i)
      if (a[k][i].lo != b[k][i].lo || a[k][i].hi != b[k][i].hi) return false;
  return true;
}

}  // namespace

TEST_CASE("threads share the search without changing its result", "[solver][threads]") {
  singc::Binding binding;
  binding.parameters = {1.0, 0.8};
  const singc::Model& model = singc::test::three_slider();
  const auto system = singc::bind(model, model.systems[0], binding);
  singc::SolverStats one_stats, many_stats;
  const auto one = solve_with(system, 0.02, 1, &one_stats);
  REQUIRE(one.size() > 50);
  for (int threads : {2, 3, 8}) {
    SECTION(std::to_string(threads) + " threads give the boxes of one") {
      const auto many = solve_with(system, 0.02, threads, &many_stats);
      CHECK(same(one, many));
      CHECK(many_stats.boxes_processed == one_stats.boxes_processed);
      CHECK(many_stats.lps_solved == one_stats.lps_solved);
    }
  }
  SECTION("a system without solutions ends with no box on every thread") {
    CHECK(solve_with(singc::test::circle_line(2.0), 1e-3, 2).empty());
  }
}

TEST_CASE("a worker's failure reaches the caller", "[solver][threads]") {
  // A primary side that is unbounded cannot be split: the search must fail, not hang.
  singc::QuadraticSystem system = singc::test::circle_line(0.0);
  system.equations.clear();
  system.squares.clear();
  system.initial_box[0] = singc::Interval::entire();
  singc::SolverOptions options;
  options.threads = 2;
  CHECK_THROWS(singc::solve(system, options, [](const singc::Box&) {}));
}

TEST_CASE("a search stops early when asked, and says it is incomplete", "[solver][limits]") {
  singc::Binding binding;
  binding.parameters = {1.0, 1.0};
  const singc::Model& model = singc::test::three_slider();
  const auto system = singc::bind(model, model.systems[0], binding);
  singc::SolverOptions options;
  options.sigma = 0.01;
  std::size_t boxes = 0;
  const auto count = [&](const singc::Box&) { ++boxes; };
  SECTION("a finished search is complete") {
    CHECK(singc::solve(system, options, count).complete);
  }
  SECTION("max_boxes ends a sequential search after exactly that many boxes") {
    options.max_boxes = 25;
    const auto stats = singc::solve(system, options, count);
    CHECK_FALSE(stats.complete);
    CHECK(stats.boxes_processed == 25);
  }
  SECTION("a stop flag already set stops every thread before any box") {
    const std::atomic<bool> stop{true};
    options.stop = &stop;
    for (int threads : {1, 2}) {
      options.threads = threads;
      const auto stats = singc::solve(system, options, count);
      CHECK_FALSE(stats.complete);
      CHECK(stats.boxes_processed == 0);
    }
    CHECK(boxes == 0);
  }
}

TEST_CASE("a search stopped with a checkpoint continues to the same boxes",
          "[solver][checkpoint]") {
  singc::Binding binding;
  binding.parameters = {1.0, 0.8};
  const singc::Model& model = singc::test::three_slider();
  const auto system = singc::bind(model, model.systems[0], binding);
  // Workers add up their boxes, and check max_boxes, every 16 boxes, so the search must be many
  // times that: at sigma 0.02 (47 boxes) three workers sometimes finished it before the limit
  // was seen, and two before a second checkpoint. At 0.002 it is about 380.
  constexpr double sigma = 0.002;
  const auto whole = solve_with(system, sigma, 1);
  for (int threads : {1, 3}) {
    SECTION("on " + std::to_string(threads) +
            " threads, the last checkpoint holds the open boxes") {
      singc::SolverOptions options;
      options.sigma = sigma;
      options.threads = threads;
      options.max_boxes = 10;
      int checkpoints = 0;
      std::vector<singc::Box> found;
      std::vector<singc::OpenBox> open;
      options.on_checkpoint = [&](const std::vector<singc::OpenBox>& boxes) {
        ++checkpoints;
        open = boxes;
      };
      const auto first =
          singc::solve(system, options, [&](const singc::Box& b) { found.push_back(b); });
      CHECK(!first.complete);
      CHECK(checkpoints >= 1);
      REQUIRE(!open.empty());
      CHECK(first.explored.value() > 0.0);
      CHECK(first.explored.value() < 1.0);
      // Continue from the open boxes, without limit, as --resume does.
      singc::SolverOptions rest;
      rest.sigma = sigma;
      rest.threads = threads;
      rest.start = open;
      const auto second =
          singc::solve(system, rest, [&](const singc::Box& b) { found.push_back(b); });
      CHECK(second.complete);
      // The resumed search starts where the first stopped: the open boxes' depths say how
      // much was done, and it ends whole.
      CHECK(second.explored.whole());
      sort_boxes(found);
      CHECK(same(found, whole));
    }
  }
  SECTION("periodic checkpoints of a search that completes see every box still open") {
    singc::SolverOptions options;
    options.sigma = sigma;
    options.threads = 2;
    options.checkpoint_interval = 1e-9;  // at every chance
    std::size_t largest = 0;
    int checkpoints = 0;
    options.on_checkpoint = [&](const std::vector<singc::OpenBox>& boxes) {
      ++checkpoints;
      largest = std::max(largest, boxes.size());
    };
    const auto stats = singc::solve(system, options, [](const singc::Box&) {});
    CHECK(stats.complete);
    CHECK(checkpoints > 1);
    CHECK(largest >= 1);
  }
}

namespace {

/// Moves spare boxes from a busy search to an idle one until both are idle, as the exchange
/// of an MPI run does between ranks; returns how many boxes moved. Only this thread moves
/// boxes, so an idle search stays idle until it is handed some.
std::size_t hand_boxes_between(singc::detail::LocalSearch& a, singc::detail::LocalSearch& b) {
  std::size_t handed = 0;
  while (!(a.idle() && b.idle())) {
    for (auto [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
      const bool wanted = to->idle();
      from->want_spare(wanted);
      if (!wanted) continue;
      std::vector<singc::OpenBox> spare = from->take_spare();
      handed += spare.size();
      to->add(std::move(spare));
    }
    std::this_thread::yield();
  }
  return handed;
}

}  // namespace

TEST_CASE("two searches handing boxes to each other find the boxes of one", "[solver][ranks]") {
  using singc::detail::LocalSearch;
  const auto system = singc::test::three_slider_cspace(1.0, 0.8);
  // Enough boxes that the first search is still busy when the second asks: at sigma 0.02 the
  // first one sometimes finished alone (0.06 s), and nothing was handed; with the refinement,
  // so did it at 0.002 under a loaded ctest.
  constexpr double sigma = 0.0002;
  singc::SolverStats whole_stats;
  const auto whole = solve_with(system, sigma, 1, &whole_stats);
  for (int threads : {1, 2}) {
    SECTION(std::to_string(threads) + " threads each") {
      singc::SolverOptions options;
      options.sigma = sigma;
      options.threads = threads;
      std::mutex found_mutex;  // the two searches report from their own workers
      std::vector<singc::Box> found;
      const auto collect = [&](const singc::Box& box) {
        const std::lock_guard lock(found_mutex);
        found.push_back(box);
      };
      LocalSearch first(system, options, {{system.initial_box, 0}}, collect, {},
                        LocalSearch::Ending::on_finish);
      LocalSearch second(system, options, {}, collect, {}, LocalSearch::Ending::on_finish);
      const std::size_t handed = hand_boxes_between(first, second);
      const singc::SolverStats a = first.finish(), b = second.finish();
      CHECK(handed > 0);  // the second search started empty: all its work was handed over
      CHECK(b.boxes_processed > 0);
      CHECK(a.boxes_processed + b.boxes_processed == whole_stats.boxes_processed);
      CHECK(a.complete);
      CHECK(b.complete);
      // Each explored part of the one search; together, all of it.
      CHECK_FALSE(a.explored.whole());
      CHECK_FALSE(b.explored.whole());
      singc::ExploredShare both = a.explored;
      both.add(b.explored);
      CHECK(both.whole());
      sort_boxes(found);
      CHECK(same(found, whole));
    }
  }
}

TEST_CASE("a search stopped by a limit says so and drops the boxes it is handed",
          "[solver][ranks]") {
  using singc::detail::LocalSearch;
  const auto system = singc::test::three_slider_cspace(1.0, 0.8);
  singc::SolverOptions options;
  options.sigma = 0.02;
  options.max_boxes = 20;
  LocalSearch search(
      system, options, {{system.initial_box, 0}}, [](const singc::Box&) {}, {},
      LocalSearch::Ending::on_finish);
  while (!search.idle()) std::this_thread::yield();
  CHECK(search.ended_early());
  search.add({{system.initial_box, 0}});
  CHECK(search.idle());
  const singc::SolverStats stats = search.finish();
  CHECK_FALSE(stats.complete);
  CHECK(stats.boxes_processed <= 20 + 16);  // the limit is checked every 16 boxes
}
