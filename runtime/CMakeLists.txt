# The singc runtime: the solver, result writers and CLI that every generated solver links.
add_library(singc_runtime SHARED
  src/angle.cpp
  src/written_value.cpp
  src/box.cpp
  src/quadratic_system.cpp
  src/bind.cpp
  src/relaxation.cpp
  src/interval_prune.cpp
  src/lp_shrink.cpp
  src/dual_bound.cpp
  src/active_set_simplex.cpp
  src/reduced_lp.cpp
  src/solve.cpp
  src/parallel_solve.cpp
  src/singular_set.cpp
  src/aspects.cpp
  src/result_columns.cpp
  src/csv_writer.cpp
  src/result_file.cpp
  src/json_writer.cpp
  src/cli_options.cpp
  src/model_sets.cpp
  src/components.cpp
  src/components_writer.cpp
  src/solver_main.cpp
  src/run_support.cpp
  src/rank_main.cpp
  src/checkpoint.cpp
)
add_library(singc::runtime ALIAS singc_runtime)
set_target_properties(singc_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(singc_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(singc_runtime PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(singc_runtime PRIVATE PkgConfig::CLP CLI11::CLI11 nlohmann_json::nlohmann_json
  Eigen3::Eigen
  Threads::Threads)
# The MPI job and the distributed search are their own files, built only with SINGC_MPI;
# without it no_mpi.cpp stands in and refuses to run under mpirun. MPI stays private: a
# solver links the runtime only, and the runtime finds libmpi through its own RUNPATH.
if(SINGC_MPI)
  target_sources(singc_runtime PRIVATE src/mpi_job.cpp src/mpi_search.cpp)
  target_link_libraries(singc_runtime PRIVATE MPI::MPI_CXX)
  set_target_properties(singc_runtime PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
else()
  target_sources(singc_runtime PRIVATE src/no_mpi.cpp)
endif()
singc_warnings(singc_runtime)
if(SINGC_NATIVE)
  target_compile_options(singc_runtime PRIVATE -march=native -ffp-contract=off)
  # Clang 14 with libstdc++ 12's std::experimental::simd gets masked operations wrong on
  # AVX-512 (a test program of where() and max() had 16 of 16 lanes wrong; GCC 12 none), and
  # the sanitized build's simplex then left its LP. Clang builds stop at AVX2.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(singc_runtime PRIVATE -mno-avx512f)
  endif()
endif()
