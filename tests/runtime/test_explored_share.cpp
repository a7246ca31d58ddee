// The share of a search explored: exact sums of 2^-depth that do not underflow, that threads
// and ranks add up, and that a search reports growing to exactly 1 when it completes.
#include <catch2/catch.hpp>

#include <cmath>
#include <mutex>

#include <singc/explored_share.hpp>
#include <singc/solver.hpp>

#include "test_models.hpp"

using singc::ExploredShare;

TEST_CASE("an explored share adds up closed boxes exactly", "[share]") {
  SECTION("nothing is explored at first") {
    const ExploredShare share;
    CHECK(share.value() == 0.0);
    CHECK_FALSE(share.whole());
  }
  SECTION("the two halves of every split make the whole") {
    ExploredShare share;
    // A path 100 splits deep: at each depth one half closed, the deepest both.
    for (int depth = 1; depth <= 100; ++depth) share.close(depth);
    share.close(100);
    CHECK(share.whole());
    CHECK(share.value() == 1.0);
  }
  SECTION("one box left open however deep keeps the share below 1") {
    ExploredShare share;
    for (int depth = 1; depth <= 200; ++depth) share.close(depth);
    // 1 - 2^-200 is no double below 1: the share says so anyway.
    CHECK_FALSE(share.whole());
    CHECK(share.value() < 1.0);
    CHECK(share.value() > 0.999);
  }
  SECTION("a box at depth 1100 counts, far below the smallest double") {
    ExploredShare share;
    share.close(1100);
    CHECK_FALSE(share.whole());
    CHECK(share.value() == 0.0);  // shown as 0, but kept: 2^1100 of them are the whole
    ExploredShare many;
    many.close(1);
    many.close(1);
    CHECK(many.whole());
  }
  SECTION("parts of one search add up, in any order") {
    ExploredShare a, b;
    a.close(2);
    a.close(1);
    b.close(3);
    b.close(3);
    CHECK(a.value() == 0.75);
    ExploredShare sum = b;
    sum.add(a);
    CHECK(sum.whole());
  }
}

TEST_CASE("the share of a resumed search, of fractions, tasks and stages", "[share]") {
  SECTION("leaving open boxes explores the rest") {
    ExploredShare share = ExploredShare::leaving({2, 3, 3});
    CHECK(share.value() == 0.5);
    share.close(2);
    share.close(3);
    CHECK_FALSE(share.whole());
    share.close(3);
    CHECK(share.whole());
    CHECK(ExploredShare::leaving({}).whole());
    CHECK(ExploredShare::leaving({0}).value() == 0.0);
  }
  SECTION("any fraction is a sum of powers of two") {
    for (const double f : {0.0, 0.3, 0.5, 0.999, std::nextafter(1.0, 0.0), 1e-300}) {
      INFO(f);
      CHECK(ExploredShare::of_fraction(f).value() == f);
      CHECK_FALSE(ExploredShare::of_fraction(f).whole());
    }
    CHECK(ExploredShare::of_fraction(1.0).whole());
    CHECK_THROWS_AS(ExploredShare::of_fraction(1.5), std::invalid_argument);
  }
  SECTION("tasks are whole only when all are done") {
    CHECK(ExploredShare::of_tasks(3, 3).whole());
    CHECK(ExploredShare::of_tasks(0, 0).whole());
    CHECK(ExploredShare::of_tasks(1, 4).value() == 0.25);
    const ExploredShare almost = ExploredShare::of_tasks(999999999, 1000000000);
    CHECK_FALSE(almost.whole());
    CHECK(almost.value() < 1.0);
  }
  SECTION("stages are whole only when each is") {
    const ExploredShare whole = ExploredShare::leaving({});
    CHECK(ExploredShare::mean_of({whole, whole, whole}).whole());
    const ExploredShare nearly = ExploredShare::of_fraction(std::nextafter(1.0, 0.0));
    const ExploredShare mean = ExploredShare::mean_of({whole, whole, nearly});
    CHECK_FALSE(mean.whole());
    CHECK(mean.value() < 1.0);
    CHECK(ExploredShare::mean_of({whole, ExploredShare{}}).value() == 0.5);
  }
}

TEST_CASE("a search reports its share explored", "[share][solver]") {
  const auto system = singc::test::three_slider_cspace(1.0, 0.8);
  for (int threads : {1, 2}) {
    SECTION("on " + std::to_string(threads) + " threads it grows to exactly 1") {
      singc::SolverOptions options;
      options.sigma = 0.005;
      options.threads = threads;
      options.progress_interval = 0.0;  // a report at every chance
      std::mutex mutex;
      std::vector<double> reported;
      const auto stats = singc::solve(
          system, options, [](const singc::Box&) {},
          [&](const singc::SolverStats& so_far, std::size_t) {
            const std::lock_guard lock(mutex);
            reported.push_back(so_far.explored.value());
          });
      CHECK(stats.complete);
      CHECK(stats.explored.whole());
      CHECK(stats.explored.value() == 1.0);
      REQUIRE(reported.size() > 10);
      CHECK(std::is_sorted(reported.begin(), reported.end()));
      CHECK(reported.front() < 0.5);
    }
    SECTION("on " + std::to_string(threads) + " threads a stopped search stays below 1") {
      singc::SolverOptions options;
      options.sigma = 0.005;
      options.threads = threads;
      options.max_boxes = 100;
      const auto stats = singc::solve(system, options, [](const singc::Box&) {});
      CHECK_FALSE(stats.complete);
      CHECK_FALSE(stats.explored.whole());
      CHECK(stats.explored.value() < 1.0);
    }
  }
}
