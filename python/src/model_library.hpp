// The Python module's way to a mechanism in the running process: the frontend and codegen as
// for a solver, the generated model built as a loadable library (cached like the solvers),
// then loaded with dlopen. No Python here: module.cpp binds this.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <singc/frontend.hpp>
#include <singc/model.hpp>

namespace singc::python {

/// Where a model library is built: the runtime package to build against, and the file whose
/// change (a relinked Python module, hence a changed runtime) must invalidate cached builds.
struct LibraryTools {
  std::filesystem::path package_dir;
  std::filesystem::path module_file;
};

/// A compiled mechanism: its model, loaded into this process, and what the frontend said.
struct CompiledMechanism {
  const Model* model = nullptr;  ///< lives as long as the process: libraries stay loaded
  std::string equations;         ///< the --emit-equations text
  std::string file;
};

/// Compiles the .sym file (or, with a chain, the URDF file) with these fixes into a model
/// library and loads it; with `cache`, an unchanged mechanism loads the library built last
/// time. Throws CompileError and FixError as the frontend does, std::runtime_error when the
/// build fails (with cmake's and the compiler's output).
CompiledMechanism compile_and_load(const std::string& path, const std::vector<Fix>& fixes,
                                   const std::optional<UrdfChain>& chain, LinkFrames frames,
                                   bool cache, const LibraryTools& tools);

}  // namespace singc::python
