// Test helpers: run singplot or a solver as a user would (exit code, stderr), and read files.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace singplot::testing {

struct Run {
  int exit_code = -1;
  std::string stderr_text;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string output_path(const std::string& name) {
  return std::string(SINGPLOT_TEST_OUTPUT_DIR) + "/" + name;
}

inline std::string data_path(const std::string& name) {
  return std::string(SINGPLOT_TEST_DATA) + "/" + name;
}

/// Runs `program ARGS` with stderr captured (paths are build-tree paths without spaces);
/// the capture file's name holds the pid, as CTest runs test cases in parallel processes.
inline Run run(const std::string& program, const std::string& args, const std::string& tag) {
  const std::string err = output_path(tag + "_" + std::to_string(getpid()) + ".stderr");
  const int status = std::system((program + " " + args + " 2> " + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(err)};
}

inline Run singplot(const std::string& args, const std::string& tag) {
  return run(SINGPLOT, args, tag);
}

/// The 3-slider's `all` set (L1 = L2 = 1) at sigma 0.005, computed once per test process
/// (CTest runs each test case in its own process, in parallel: the name holds the pid).
inline std::string three_slider_all() {
  static const std::string path = [] {
    const std::string out = output_path("three_slider_all_" + std::to_string(getpid()) + ".csv");
    std::remove(out.c_str());
    const Run r = run(SINGC_THREE_SLIDER_SOLVER, "all --sigma 0.005 --out " + out, "solver_all");
    if (r.exit_code != 0) throw std::runtime_error("the 3-slider solver failed: " + r.stderr_text);
    return out;
  }();
  return path;
}

}  // namespace singplot::testing
