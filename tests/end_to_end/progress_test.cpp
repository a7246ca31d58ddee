// Progress a person can follow: on a terminal (a pseudo-terminal here) the solver redraws one
// line in place with a bar and ends it before its summary; elsewhere --progress gives plain or
// JSON lines, and every summary says how much of the search space the run explored.
#include <catch2/catch.hpp>

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_solver.hpp"

namespace {

struct TerminalRun {
  int exit_code = -1;
  std::string text;  // everything the program wrote to its terminal
};

/// Runs `command` (through /bin/sh) with a pseudo-terminal as its stdin, stdout and stderr.
TerminalRun run_in_terminal(const std::string& command) {
  int terminal = -1;
  const pid_t child = forkpty(&terminal, nullptr, nullptr, nullptr);
  REQUIRE(child >= 0);
  if (child == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  TerminalRun run;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(terminal, buffer, sizeof buffer);
    if (n > 0) {
      run.text.append(buffer, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO once the child has closed its side
    }
  }
  close(terminal);
  int status = 0;
  waitpid(child, &status, 0);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("on a terminal the solver redraws one progress line in place", "[progress]") {
  const std::string out = std::string(SINGC_TEST_OUTPUT_DIR) + "/progress_terminal.csv";
  const TerminalRun run =
      run_in_terminal(std::string(SINGC_THREE_SLIDER_SOLVER) +
                      " cspace --sigma 0.0002 --progress-interval 0.05 --out " + out);
  INFO(run.text);
  REQUIRE(run.exit_code == 0);
  // Redrawn: each drawing returns to the line's start and erases what the last one left.
  CHECK(count(run.text, "\r[") >= 3);
  CHECK(count(run.text, "\x1b[K") == count(run.text, "\r["));
  // Only the final drawing, at 100 %, ends its line; then comes the summary ("\r\n": the
  // terminal's end of line).
  const std::regex last(
      "\r\\[=+\\] 100\\.0 %  [0-9]+ solution boxes  [0-9]+ boxes/s  0:[0-9]{2}  0:00 left\x1b"
      "\\[K\r\ncspace: [0-9]+ solution boxes, .*; explored 1\r\n$");
  CHECK(std::regex_search(run.text, last));
  CHECK(count(run.text, "\n") == 2);
}

TEST_CASE("away from a terminal --progress gives lines, and JSON lines that parse", "[progress]") {
  const std::string solver = SINGC_THREE_SLIDER_SOLVER;
  SECTION("without --progress nothing is reported but the summary") {
    const auto run = singc::testing::run_solver(solver, "cspace --sigma 0.01", "progress_none");
    REQUIRE(run.exit_code == 0);
    CHECK(run.stderr_text.find("progress") == std::string::npos);
    CHECK(run.stderr_text.find("; explored 1\n") != std::string::npos);
  }
  SECTION("--progress alone gives plain lines") {
    const auto run = singc::testing::run_solver(
        solver, "cspace --sigma 0.001 --progress --progress-interval 0.02", "progress_lines");
    REQUIRE(run.exit_code == 0);
    CHECK(run.stderr_text.find("\r") == std::string::npos);
    CHECK(run.stderr_text.find("% explored, ") != std::string::npos);
    CHECK(run.stderr_text.find("progress: 100.0 % explored") != std::string::npos);
  }
  SECTION("--progress=json gives one object per line, the share growing to 1") {
    const auto run = singc::testing::run_solver(
        solver, "cspace --sigma 0.001 --progress=json --progress-interval 0.02", "progress_json");
    REQUIRE(run.exit_code == 0);
    std::istringstream lines(run.stderr_text);
    std::string line;
    std::vector<double> shares;
    while (std::getline(lines, line)) {
      if (line.rfind("{", 0) != 0) continue;
      const nlohmann::json p = nlohmann::json::parse(line);
      shares.push_back(p.at("explored").get<double>());
      CHECK(p.at("solution_boxes").is_number());
      CHECK(p.at("seconds").is_number());
    }
    REQUIRE(shares.size() >= 2);
    CHECK(std::is_sorted(shares.begin(), shares.end()));
    CHECK(shares.back() == 1.0);
  }
  SECTION("a stopped run says how much it explored, below 1") {
    const auto run = singc::testing::run_solver(solver, "cspace --sigma 0.001 --max-boxes 50",
                                                "progress_stopped");
    CHECK(run.exit_code == 3);
    const std::regex partial("; explored 0\\.[0-9]{6}\n");
    CHECK(std::regex_search(run.stderr_text, partial));
  }
  SECTION("an unknown mode is a usage error") {
    const auto run = singc::testing::run_solver(solver, "cspace --progress=dots", "progress_bad");
    CHECK(run.exit_code == 2);
    CHECK(run.stderr_text.find("--progress=dots: not one of bar, lines, json, none") !=
          std::string::npos);
  }
}
