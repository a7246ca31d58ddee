// Checkpoint files and their solution logs: what a resumed run reads back is what was saved,
// boxes logged after the last checkpoint are dropped on resume, and damaged files are refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli/checkpoint.hpp"

using singc::Box;
using singc::Interval;
using singc::OpenBox;
using singc::detail::Checkpoint;
using singc::detail::read_checkpoint;
using singc::detail::replay_solutions;
using singc::detail::solution_log_path;
using singc::detail::SolutionLog;
using singc::detail::write_checkpoint;

namespace {

/// A fresh directory under the system's temporary one, for one test's files.
std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("singc_checkpoint_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

Box box_at(double x) {
  return Box{Interval{x, x + 0.125}, Interval{-x, 0.5},
             Interval{-std::numeric_limits<double>::infinity(), x}};
}

Checkpoint header() {
  Checkpoint c;
  c.mechanism = "three_slider";
  c.set = "cspace";
  c.sigma = 0.05;
  c.rho = 0.5;
  c.epsilon = 1e-6;
  c.parameters = {1.0, 0.8};
  c.fixes = {{2, 0.25}};
  c.sides = 3;
  return c;
}

std::vector<Box> replayed(const std::string& path, const Checkpoint& c) {
  std::vector<Box> boxes;
  replay_solutions(path, c, [&boxes](const Box& box) { boxes.push_back(box); });
  return boxes;
}

bool same_boxes(const std::vector<Box>& a, const std::vector<Box>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < a[k].size(); ++i) {
      if (a[k][i].lo != b[k][i].lo || a[k][i].hi != b[k][i].hi) return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("a checkpoint reads back as it was written, its solutions from the log") {
  const std::string path = scratch("round_trip") + "/run.ckpt";
  Checkpoint saved = header();
  saved.open = {{box_at(0.1), 3}, {box_at(0.2), 7}};
  SolutionLog log(path, saved.sides, 0);
  const std::vector<Box> found{box_at(1.0), box_at(2.0), box_at(3.0)};
  for (const Box& box : found) log.append(box);
  log.flush();
  saved.solutions = log.count();
  write_checkpoint(path, saved);

  const Checkpoint read = read_checkpoint(path);
  CHECK(read.mechanism == saved.mechanism);
  CHECK(read.fixes == saved.fixes);
  CHECK(read.solutions == 3);
  REQUIRE(read.open.size() == 2);
  CHECK(read.open[1].depth == 7);
  CHECK(read.open[0].box[2].lo == -std::numeric_limits<double>::infinity());
  CHECK(same_boxes(replayed(path, read), found));
  CHECK(singc::detail::checkpoint_mismatch(read, header()).empty());
}

TEST_CASE("a solution log continued from its checkpoint drops the boxes logged after it") {
  const std::string path = scratch("continued") + "/run.ckpt";
  Checkpoint saved = header();
  {
    SolutionLog log(path, saved.sides, 0);
    log.append(box_at(1.0));
    log.append(box_at(2.0));
    log.flush();
    saved.solutions = log.count();
    write_checkpoint(path, saved);
    log.append(box_at(9.0));  // found after the checkpoint, before the run was killed
    log.flush();
  }
  const Checkpoint read = read_checkpoint(path);
  SolutionLog continued(path, read.sides, read.solutions);
  CHECK(continued.count() == 2);
  CHECK(same_boxes(replayed(path, read), {box_at(1.0), box_at(2.0)}));
  continued.append(box_at(3.0));
  continued.flush();
  Checkpoint next = read;
  next.solutions = continued.count();
  write_checkpoint(path, next);
  CHECK(same_boxes(replayed(path, read_checkpoint(path)), {box_at(1.0), box_at(2.0), box_at(3.0)}));

  SECTION("and its removal takes the log too") {
    continued.remove();
    CHECK_FALSE(std::filesystem::exists(solution_log_path(path)));
  }
}

TEST_CASE("damaged checkpoints and logs are refused with a reason") {
  const std::string dir = scratch("damaged");
  const std::string path = dir + "/run.ckpt";
  Checkpoint saved = header();
  SolutionLog log(path, saved.sides, 0);
  log.append(box_at(1.0));
  log.flush();
  saved.solutions = 2;  // more than the log holds
  write_checkpoint(path, saved);

  SECTION("a log shorter than its checkpoint") {
    CHECK_THROWS_WITH(replayed(path, read_checkpoint(path)),
                      Catch::Contains("holds 1 solution boxes, its checkpoint names 2"));
    CHECK_THROWS_WITH(SolutionLog(path, saved.sides, 2), Catch::Contains("shorter"));
  }
  SECTION("a log of boxes of other sides") {
    Checkpoint other = read_checkpoint(path);
    other.sides = 4;
    CHECK_THROWS_WITH(replayed(path, other), Catch::Contains("holds boxes of 3 sides"));
  }
  SECTION("a log that is not one") {
    std::ofstream(solution_log_path(path), std::ios::trunc) << "not a log";
    CHECK_THROWS_WITH(replayed(path, read_checkpoint(path)),
                      Catch::Contains("is not a singc solution log"));
  }
  SECTION("a checkpoint renamed without its log") {
    std::filesystem::rename(path, dir + "/moved.ckpt");
    CHECK_THROWS_WITH(read_checkpoint(dir + "/moved.ckpt"),
                      Catch::Contains("rename both files together"));
  }
  SECTION("a checkpoint of an earlier format") {
    std::ofstream(path, std::ios::trunc) << R"({"singc_checkpoint": 2})";
    CHECK_THROWS_WITH(read_checkpoint(path), Catch::Contains("checkpoint format 2"));
  }
}
