// Private to the runtime: the allocator settings of a solver's process.
#pragma once

namespace singc::detail {

/// With mimalloc in the process (a solver built with SINGC_MIMALLOC), pages it frees go back
/// to the system at once rather than after its 25 ms delay, unless MIMALLOC_DECOMMIT_DELAY
/// says otherwise: the 2-DOF manipulator's IO at sigma 0.01 on 2 threads peaked at 10.4 to
/// 10.9 MB with the delay, 9.7 to 9.8 MB without (glibc's malloc 9.4 to 9.5), in the same
/// time. Nothing without mimalloc.
void configure_allocator();

}  // namespace singc::detail
