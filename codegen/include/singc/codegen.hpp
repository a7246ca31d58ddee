// Codegen's public API: the IR to C++ sources specialised to one mechanism, and the build of
// those sources, against the runtime, into a solver binary. Emit and build are separate so
// that tests can check the sources without compiling them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <singc/ir.hpp>

namespace singc {

/// One generated file: its name (no directories) and contents.
struct EmittedFile {
  std::string name;
  std::string contents;
};

/// The sources of a solver: NAME_model.hpp/.cpp (tables and kernels), NAME_main.cpp and a
/// CMakeLists.txt that builds them with find_package(singc). Stable for the same IR.
std::vector<EmittedFile> emit_solver_sources(const ir::Mechanism& mechanism);

/// The sources of a model library, for loading into a running process (the Python module):
/// NAME_model.hpp/.cpp as for a solver, NAME_library.cpp with `extern "C" const singc::Model*
/// singc_model()`, and a CMakeLists.txt that builds them into the loadable module NAME_model.so
/// against the same runtime.
std::vector<EmittedFile> emit_library_sources(const ir::Mechanism& mechanism);

/// Writes the files into `directory`, creating it.
void write_sources(const std::vector<EmittedFile>& files, const std::filesystem::path& directory);

/// A private directory for a build, removed with everything in it when the build is over.
class TemporaryDirectory {
 public:
  TemporaryDirectory();  ///< throws std::runtime_error when none can be made
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Where the tools for building a generated solver are.
struct BuildTools {
  std::filesystem::path cmake;             ///< the cmake executable
  std::filesystem::path cxx_compiler;      ///< the compiler singc itself was built with
  std::filesystem::path package_dir;       ///< the directory holding singcConfig.cmake
  std::filesystem::path singc_executable;  ///< this singc (its runtime is the solver's)
};

/// The tools singc was built with, and the runtime package of this singc: installed next to
/// the executable, else its build tree. SINGC_PACKAGE_DIR in the environment overrides.
BuildTools default_build_tools();

struct BuildResult {
  bool ok = false;
  std::string log;  ///< everything cmake and the compiler printed
};

/// Copies `from` to `to` through a temporary name beside `to`, so that no reader ever sees half
/// a file; the temporary is removed on failure.
std::error_code copy_atomically(const std::filesystem::path& from, const std::filesystem::path& to);

/// Configures and builds the sources in `source_dir` (as written by write_sources) in
/// `source_dir/build`, then copies the solver to `output`.
BuildResult build_solver(const std::filesystem::path& source_dir, const std::string& mechanism,
                         const std::filesystem::path& output, const BuildTools& tools);

/// The same for the sources of emit_library_sources: copies NAME_model.so to `output`.
BuildResult build_library(const std::filesystem::path& source_dir, const std::string& mechanism,
                          const std::filesystem::path& output, const BuildTools& tools);

/// Where built solvers are kept for reuse: SINGC_CACHE_DIR, else $XDG_CACHE_HOME/singc, else
/// ~/.cache/singc; nothing when none is set.
std::optional<std::filesystem::path> solver_cache_dir();

/// Names the build of these sources with these tools: the same key means the same binary.
std::string solver_cache_key(const std::vector<EmittedFile>& files, const BuildTools& tools);

/// Where the build `file_name` of these sources is kept (solver_cache_dir()/key/file_name), or
/// nothing without a cache directory.
std::optional<std::filesystem::path> cache_entry(const std::vector<EmittedFile>& files,
                                                 const BuildTools& tools,
                                                 const std::string& file_name);

/// Copies a cached build to `output`; false when the cache has none.
bool copy_from_cache(const std::filesystem::path& entry, const std::filesystem::path& output);

/// Keeps `built` as the cache's entry, quietly: a cache that cannot be written only costs the
/// next build its speed.
void store_in_cache(const std::filesystem::path& built, const std::filesystem::path& entry);

}  // namespace singc
