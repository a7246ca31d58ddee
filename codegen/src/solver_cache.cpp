// The cache of built solvers: a solver is a pure function of its generated sources and of the
// toolchain that builds it, so a rebuild of an unchanged mechanism copies the binary built last
// time instead of running cmake and the compiler again.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <singc/codegen.hpp>

#include "build_config.hpp"

namespace singc {
namespace {

namespace fs = std::filesystem;

/// 64-bit FNV-1a, enough to tell builds apart (a collision needs an adversary).
class Fingerprint {
 public:
  void add(std::string_view text) {
    for (const unsigned char c : text) {
      hash_ ^= c;
      hash_ *= 1099511628211ull;
    }
    // A separator, so that ("ab", "c") and ("a", "bc") differ.
    hash_ ^= 0xff;
    hash_ *= 1099511628211ull;
  }
  /// A file by its size and modification time (content hashing a compiler would be slow).
  void add_file(const fs::path& path) {
    std::error_code ec;
    add(path.string());
    const auto size = fs::file_size(path, ec);
    add(ec ? "missing" : std::to_string(size));
    const auto time = fs::last_write_time(path, ec);
    add(ec ? "missing" : std::to_string(time.time_since_epoch().count()));
  }
  std::string hex() const {
    std::ostringstream s;
    s << std::hex << hash_;
    return s.str();
  }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace

std::optional<fs::path> solver_cache_dir() {
  if (const char* dir = std::getenv("SINGC_CACHE_DIR"); dir && *dir) return fs::path(dir);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "singc";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "singc";
  return std::nullopt;
}

std::string solver_cache_key(const std::vector<EmittedFile>& files, const BuildTools& tools) {
  Fingerprint f;
  f.add(build_config::version);
  for (const auto& file : files) {
    f.add(file.name);
    f.add(file.contents);
  }
  f.add_file(tools.cmake);
  f.add_file(tools.cxx_compiler);
  // The runtime the solver links: its package files, and the singc executable, relinked
  // whenever the runtime library changes.
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(tools.package_dir, ec))
    if (entry.is_regular_file()) f.add_file(entry.path());
  f.add_file(tools.singc_executable);
  return f.hex();
}

std::optional<fs::path> cache_entry(const std::vector<EmittedFile>& files, const BuildTools& tools,
                                    const std::string& file_name) {
  const auto dir = solver_cache_dir();
  if (!dir) return std::nullopt;
  return *dir / solver_cache_key(files, tools) / file_name;
}

bool copy_from_cache(const fs::path& entry, const fs::path& output) {
  std::error_code ec;
  return fs::is_regular_file(entry, ec) && !copy_atomically(entry, output);
}

void store_in_cache(const fs::path& built, const fs::path& entry) {
  std::error_code ec;
  fs::create_directories(entry.parent_path(), ec);
  if (!ec) copy_atomically(built, entry);
}

}  // namespace singc
