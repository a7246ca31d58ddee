// Private to the runtime: Eigen's dense matrices (LU, QR), included once for the files that
// use them. GCC 12 warns that Eigen's AVX-512 kernels (-march=native on such a machine) read
// an uninitialised vector: its _mm256_undefined_pd(), on purpose. The warning is not about our
// code, so it is silenced here and only here.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Dense>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
