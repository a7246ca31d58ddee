// A mechanism compiled into a model library and loaded with dlopen (see model_library.hpp).
#include "model_library.hpp"

#include <dlfcn.h>

#include <optional>
#include <stdexcept>

#include <singc/codegen.hpp>

namespace singc::python {
namespace {

namespace fs = std::filesystem;

/// Loads the library and asks it for its model. The library stays loaded for the process:
/// results and systems bound from its tables point into it, and a mechanism compiled again
/// loads the same cached file, which dlopen hands out once.
const Model* load(const fs::path& library) {
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
    throw std::runtime_error("cannot load the model library " + library.string() + ": " +
                             dlerror());
  using Entry = const Model* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "singc_model"));
  if (entry == nullptr)
    throw std::runtime_error(library.string() + " is no singc model library (no singc_model)");
  return entry();
}

ir::Mechanism read(const std::string& path, const std::vector<Fix>& fixes,
                   const std::optional<UrdfChain>& chain, LinkFrames frames) {
  return chain ? compile_urdf(path, *chain, fixes, frames) : compile_file(path, fixes, frames);
}

}  // namespace

CompiledMechanism compile_and_load(const std::string& path, const std::vector<Fix>& fixes,
                                   const std::optional<UrdfChain>& chain, LinkFrames frames,
                                   bool cache, const LibraryTools& library_tools) {
  const ir::Mechanism mechanism = read(path, fixes, chain, frames);
  const auto sources = emit_library_sources(mechanism);
  BuildTools tools = default_build_tools();
  tools.package_dir = library_tools.package_dir;
  tools.singc_executable = library_tools.module_file;
  CompiledMechanism out{nullptr, print_equations(mechanism), path};

  const std::string file_name = mechanism.name + "_model.so";
  const std::optional<fs::path> cached =
      cache ? cache_entry(sources, tools, file_name) : std::nullopt;
  std::error_code ec;
  if (cached && fs::is_regular_file(*cached, ec)) {
    out.model = load(*cached);
    return out;
  }
  const TemporaryDirectory scratch;
  write_sources(sources, scratch.path());
  const fs::path built = scratch.path() / file_name;
  const BuildResult result = build_library(scratch.path(), mechanism.name, built, tools);
  if (!result.ok)
    throw std::runtime_error("building the model of '" + mechanism.name + "' failed:\n" +
                             result.log);
  if (cached) {
    store_in_cache(built, *cached);
    if (fs::is_regular_file(*cached, ec)) {
      out.model = load(*cached);
      return out;
    }
  }
  out.model = load(built);  // loaded before the scratch directory goes
  return out;
}

}  // namespace singc::python
