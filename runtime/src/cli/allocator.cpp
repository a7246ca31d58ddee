// The allocator settings of a solver's process (allocator.hpp). mimalloc is found by name
// (dlsym), not linked: the runtime also serves processes that allocate with glibc's malloc
// (the Python module, solvers built without SINGC_MIMALLOC).
#include "cli/allocator.hpp"

#ifdef SINGC_MIMALLOC_HEADER
#include <dlfcn.h>
#include <mimalloc.h>

#include <cstdlib>
#endif

namespace singc::detail {

void configure_allocator() {
#ifdef SINGC_MIMALLOC_HEADER
  if (std::getenv("MIMALLOC_DECOMMIT_DELAY") != nullptr) return;  // the user's choice
  using OptionSet = void (*)(mi_option_t, long);
  void* set = dlsym(RTLD_DEFAULT, "mi_option_set");
  if (set != nullptr) reinterpret_cast<OptionSet>(set)(mi_option_decommit_delay, 0);
#endif
}

}  // namespace singc::detail
