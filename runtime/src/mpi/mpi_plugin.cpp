// The runtime's door to MPI (SINGC_MPI): the MPI job lives in libsingc_mpi.so, next to the
// runtime library, loaded only when an MPI launcher started the process. A solver run on its
// own maps no MPI library: Open MPI and its dependencies were about 1 MB of every run's memory.
#include "mpi/mpi_job.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace singc::detail {
namespace {

using StartJob = void (*)(int&, char**&, std::unique_ptr<MpiJob>&);

/// libsingc_mpi.so in the folder of the runtime library that holds this code: the build
/// tree's or the installed one, whichever this process loaded.
std::string plugin_path() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&join_mpi_job), &info) == 0 || !info.dli_fname)
    throw std::runtime_error(
        "cannot tell where the singc runtime library is, to load its MPI part");
  const std::string runtime = info.dli_fname;
  const std::size_t slash = runtime.rfind('/');
  return (slash == std::string::npos ? std::string(".") : runtime.substr(0, slash)) +
         "/libsingc_mpi.so";
}

/// The plugin's entry, loaded once; the plugin stays loaded while the process runs, as the
/// job it makes must. RTLD_GLOBAL: Open MPI's own components, loaded by MPI_Init, resolve
/// libmpi's symbols from the global scope.
StartJob load_plugin() {
  const std::string path = plugin_path();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle)
    throw std::runtime_error("an MPI launcher started this solver, but its MPI part " + path +
                             " cannot be loaded (is it built? cmake --build BUILD_DIR --target "
                             "singc_mpi): " +
                             dlerror());
  void* entry = dlsym(handle, "singc_start_mpi_job");
  if (!entry) throw std::runtime_error(path + " has no entry singc_start_mpi_job");
  return reinterpret_cast<StartJob>(entry);
}

}  // namespace

std::unique_ptr<MpiJob> join_mpi_job(int& argc, char**& argv) {
  if (!launched_by_mpi_launcher()) return nullptr;
  std::unique_ptr<MpiJob> job;
  load_plugin()(argc, argv, job);
  return job;
}

}  // namespace singc::detail
