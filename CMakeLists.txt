# singc: a compiler from .sym mechanism descriptions to native singularity-analysis solvers.
cmake_minimum_required(VERSION 3.20)
project(singc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A build for finding memory errors and undefined behaviour (tools/sanitized-check.sh):
# everything, tests and generated solvers included, under AddressSanitizer and UBSan.
option(SINGC_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(SINGC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# The runtime's simplex for the machine that builds it: singc builds solvers where they run.
# AVX2 made planar_2dof IO at sigma 0.05 11 % faster for the same boxes (docs/performance.md).
# -ffp-contract=off keeps every product and sum rounded on its own, as the outward rounding
# of the interval code assumes. Off for a runtime to be copied to other machines.
option(SINGC_NATIVE "build the runtime with -march=native" ON)
if(SINGC_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native singc_has_march_native)
  if(NOT singc_has_march_native)
    set(SINGC_NATIVE OFF)
  endif()
endif()
# libFuzzer targets for the .sym frontend and singplot's result readers (needs clang).
option(SINGC_FUZZ "build the libFuzzer targets (clang only)" OFF)

# Distributed solvers (mpirun -np N SOLVER ...): on by default when Open MPI is found, the MPI
# that CI installs and the tests drive (its mpirun flags); another MPI may be tried with
# -DSINGC_MPI=ON. Off, the runtime has no MPI code at all.
if(NOT DEFINED SINGC_MPI OR SINGC_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # MPI's C API only: the deprecated C++ bindings stay out
  set(MPI_DETERMINE_LIBRARY_VERSION ON)  # to tell Open MPI from other MPIs
  find_package(MPI COMPONENTS CXX QUIET)
endif()
set(singc_open_mpi OFF)
if(MPI_CXX_FOUND AND MPI_CXX_LIBRARY_VERSION_STRING MATCHES "Open MPI")
  set(singc_open_mpi ON)
endif()
option(SINGC_MPI "generated solvers run distributed under mpirun (needs MPI)" ${singc_open_mpi})
if(SINGC_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SINGC_MPI is on but no MPI for C++ was found (install libopenmpi-dev)")
endif()
message(STATUS "singc: distributed solvers with MPI (SINGC_MPI): ${SINGC_MPI}")

include(GNUInstallDirs)
# Installed binaries find the shared runtime next to them; build-tree binaries use the build rpath.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
find_package(tinyxml2 REQUIRED)
# Generated solvers allocate through mimalloc (libmimalloc-dev): the search builds and frees LP
# rows, cuts and boxes for every box, and mimalloc took the 2-DOF manipulator's II from 1.445 to
# 1.38 s (docs/performance.md). Executables only: a library loaded later (the Python module)
# cannot replace the process's malloc. Never in the sanitized build, whose ASan owns malloc.
find_package(mimalloc 2 CONFIG QUIET)
option(SINGC_MIMALLOC "generated solvers allocate with mimalloc (needs libmimalloc-dev)"
  ${mimalloc_FOUND})
if(SINGC_SANITIZE)
  set(SINGC_MIMALLOC OFF)
endif()
if(SINGC_MIMALLOC AND NOT mimalloc_FOUND)
  message(FATAL_ERROR "SINGC_MIMALLOC is on but mimalloc was not found (install libmimalloc-dev)")
endif()
message(STATUS "singc: generated solvers allocate with mimalloc (SINGC_MIMALLOC): ${SINGC_MIMALLOC}")
# The Python module (python/, docs/python.md) for Debian's interpreter, whose numpy and
# matplotlib it uses (no PyPI); another one with -DPython_EXECUTABLE=PATH. Off without pybind11.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
option(SINGC_PYTHON "build the Python module singc (needs pybind11-dev, python3-dev)"
  ${pybind11_FOUND})
if(SINGC_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "SINGC_PYTHON is on but pybind11 was not found (install pybind11-dev)")
endif()
message(STATUS "singc: the Python module (SINGC_PYTHON): ${SINGC_PYTHON}")

# Warnings for our own targets only; generated solvers get the same through singc_warnings().
# GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
function(singc_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
endfunction()

# Where the CMake package of singc is written in the build tree, and where it is installed.
set(SINGC_BUILD_PACKAGE_DIR "${PROJECT_BINARY_DIR}/package")
set(SINGC_INSTALL_PACKAGE_RELDIR "${CMAKE_INSTALL_LIBDIR}/cmake/singc")

add_subdirectory(runtime)
add_subdirectory(frontend)
add_subdirectory(codegen)
add_subdirectory(tools)
if(SINGC_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/singcPackage.cmake)
set(SINGC_COMPILER_TARGET singc)
include(cmake/singcSolver.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(SINGC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
