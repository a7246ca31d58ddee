// Building a generated solver: cmake configure and build in a subdirectory of the sources,
// run as argument vectors (never through a shell), with everything they print captured.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <singc/codegen.hpp>

#include "build_config.hpp"

extern char** environ;

namespace singc {
namespace {

namespace fs = std::filesystem;

/// Runs a program with its output appended to `log_path`; returns its exit status.
int run(const std::vector<std::string>& argv, const fs::path& log_path) {
  {
    std::ofstream log(log_path, std::ios::app);
    log << "$";
    for (const auto& a : argv) log << " " << a;
    log << "\n";
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, STDIN_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    std::ofstream(log_path, std::ios::app)
        << "cannot start " << argv[0] << ": " << std::strerror(error) << "\n";
    return 127;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path this_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

}  // namespace

TemporaryDirectory::TemporaryDirectory() {
  std::string pattern = (fs::temp_directory_path() / "singc-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory");
  path_ = pattern;
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

BuildTools default_build_tools() {
  BuildTools tools{build_config::cmake_command, build_config::cxx_compiler,
                   build_config::build_tree_package_dir, this_executable()};
  if (const char* override_dir = std::getenv("SINGC_PACKAGE_DIR")) {
    tools.package_dir = override_dir;
    return tools;
  }
  // An installed singc lives in PREFIX/bin with its package in PREFIX/<libdir>/cmake/singc.
  const fs::path& exe = tools.singc_executable;
  if (!exe.empty()) {
    const fs::path installed =
        exe.parent_path().parent_path() / build_config::install_package_reldir;
    if (fs::exists(installed / "singcConfig.cmake")) tools.package_dir = installed;
  }
  return tools;
}

std::error_code copy_atomically(const fs::path& from, const fs::path& to) {
  fs::path temporary = to;
  temporary += ".singc-tmp";
  std::error_code ec;
  fs::copy_file(from, temporary, fs::copy_options::overwrite_existing, ec);
  if (!ec) fs::rename(temporary, to, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
  }
  return ec;
}

namespace {

/// Configures and builds `source_dir` in its build/ folder, then copies the file `built` there
/// to `output`.
BuildResult build_and_copy(const fs::path& source_dir, const std::string& built,
                           const fs::path& output, const BuildTools& tools) {
  BuildResult result;
  const fs::path build_dir = source_dir / "build";
  fs::create_directories(build_dir);
  const fs::path log = build_dir / "singc-build.log";
  fs::remove(log);
  const std::vector<std::string> configure = {tools.cmake.string(),
                                              "-S",
                                              source_dir.string(),
                                              "-B",
                                              build_dir.string(),
                                              "-DCMAKE_BUILD_TYPE=Release",
                                              "-DCMAKE_CXX_COMPILER=" + tools.cxx_compiler.string(),
                                              "-Dsingc_DIR=" + tools.package_dir.string()};
  const std::vector<std::string> build = {tools.cmake.string(), "--build", build_dir.string(),
                                          "--parallel", "2"};
  if (run(configure, log) != 0 || run(build, log) != 0) {
    result.log = read_all(log);
    return result;
  }
  if (const std::error_code ec = copy_atomically(build_dir / built, output)) {
    result.log = read_all(log) + "cannot write " + output.string() + ": " + ec.message() + "\n";
    return result;
  }
  result.ok = true;
  result.log = read_all(log);
  return result;
}

}  // namespace

BuildResult build_solver(const fs::path& source_dir, const std::string& mechanism,
                         const fs::path& output, const BuildTools& tools) {
  return build_and_copy(source_dir, mechanism + "_solver", output, tools);
}

BuildResult build_library(const fs::path& source_dir, const std::string& mechanism,
                          const fs::path& output, const BuildTools& tools) {
  return build_and_copy(source_dir, mechanism + "_model.so", output, tools);
}

}  // namespace singc
