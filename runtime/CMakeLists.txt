# The singc runtime: the solver, result writers and CLI that every generated solver links.
add_library(singc_runtime SHARED
  # system/: the numeric system of a generated model, boxes, angles, numbers as written
  src/system/angle.cpp
  src/system/written_value.cpp
  src/system/box.cpp
  src/system/quadratic_system.cpp
  src/system/bind.cpp
  # search/: branch-and-prune, with threads
  src/search/explored_share.cpp
  src/search/interval_prune.cpp
  src/search/constraint_propagation.cpp
  src/search/solve.cpp
  src/search/union_search.cpp
  src/search/time_left.cpp
  src/search/parallel_solve.cpp
  # lp/: the LP shrink step and its solvers
  src/lp/relaxation.cpp
  src/lp/lp_shrink.cpp
  src/lp/dual_bound.cpp
  src/lp/active_set_simplex.cpp
  src/lp/reduced_lp.cpp
  # certify/: certificates of solution boxes
  src/certify/certify.cpp
  src/certify/substituted_system.cpp
  src/certify/krawczyk.cpp
  src/certify/refine.cpp
  # sets/: what is built on searches
  src/sets/singular_set.cpp
  src/sets/labelling.cpp
  src/sets/aspects.cpp
  src/sets/boundary_over_chart.cpp
  src/sets/chart_paving.cpp
  src/sets/clearance.cpp
  src/sets/chart_routes.cpp
  src/sets/path.cpp
  src/sets/pose_solutions.cpp
  src/sets/cuspidal.cpp
  src/sets/path_ends.cpp
  src/sets/free_segment.cpp
  src/sets/charted_regions.cpp
  src/sets/kernel_matrix.cpp
  src/sets/quantity_chart.cpp
  src/sets/components.cpp
  src/sets/model_sets.cpp
  # output/: result files
  src/output/result_columns.cpp
  src/output/csv_writer.cpp
  src/output/json_writer.cpp
  src/output/result_file.cpp
  src/output/components_writer.cpp
  # cli/: a generated solver's program
  src/cli/cli_options.cpp
  src/cli/solver_main.cpp
  src/cli/allocator.cpp
  src/cli/clearance_run.cpp
  src/cli/path_run.cpp
  src/cli/cuspidal_run.cpp
  src/cli/run_support.cpp
  src/cli/checkpoint.cpp
  src/cli/checkpointed_run.cpp
  src/cli/progress_report.cpp
  # mpi/: a rank's program; its job and the distributed search below, with SINGC_MPI
  src/mpi/rank_main.cpp
  src/mpi/all_on_ranks.cpp
)
add_library(singc::runtime ALIAS singc_runtime)
set_target_properties(singc_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(singc_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The sources include their private headers by part: "lp/dual_bound.hpp", "search/branch.hpp".
target_include_directories(singc_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(singc_runtime PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(singc_runtime PRIVATE PkgConfig::CLP CLI11::CLI11 nlohmann_json::nlohmann_json
  Eigen3::Eigen
  Threads::Threads)
# What a generated solver's executable links: the runtime, and mimalloc in front of the C
# library's malloc (SINGC_MIMALLOC). Model libraries and the Python module link the runtime alone.
add_library(singc_solver INTERFACE)
add_library(singc::solver ALIAS singc_solver)
set_target_properties(singc_solver PROPERTIES EXPORT_NAME solver)
if(SINGC_MIMALLOC)
  # The solver calls no mimalloc function: without --no-as-needed the linker would drop it.
  target_link_options(singc_solver INTERFACE "LINKER:--no-as-needed")
  target_link_libraries(singc_solver INTERFACE mimalloc)
  # mimalloc's header only, for its option names: the runtime finds mimalloc in the process.
  target_compile_definitions(singc_runtime PRIVATE SINGC_MIMALLOC_HEADER)
  target_include_directories(singc_runtime PRIVATE
    $<TARGET_PROPERTY:mimalloc,INTERFACE_INCLUDE_DIRECTORIES>)
endif()
# After mimalloc, so that the loader finds mimalloc's malloc before any other library's.
target_link_libraries(singc_solver INTERFACE singc_runtime)

# The runtime's code generation: for this machine (SINGC_NATIVE), as one rounding per operation.
function(singc_runtime_code target)
  singc_warnings(${target})
  if(SINGC_NATIVE)
    target_compile_options(${target} PRIVATE -march=native -ffp-contract=off)
    # Clang 14 with libstdc++ 12's std::experimental::simd gets masked operations wrong on
    # AVX-512 (a test program of where() and max() had 16 of 16 lanes wrong; GCC 12 none), and
    # the sanitized build's simplex then left its LP. Clang builds stop at AVX2.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      target_compile_options(${target} PRIVATE -mno-avx512f)
    endif()
  endif()
endfunction()
singc_runtime_code(singc_runtime)

# The MPI job and the distributed search, built only with SINGC_MPI, are libsingc_mpi.so, a
# plugin next to the runtime library that mpi_plugin.cpp loads when an MPI launcher started the
# process: a solver run on its own maps no MPI library (about 1 MB of memory), and no MPI
# target or header reaches a solver. Without SINGC_MPI no_mpi.cpp refuses to run under mpirun.
if(SINGC_MPI)
  target_sources(singc_runtime PRIVATE src/mpi/mpi_plugin.cpp)
  target_link_libraries(singc_runtime PRIVATE ${CMAKE_DL_LIBS})
  add_library(singc_mpi MODULE src/mpi/mpi_job.cpp src/mpi/mpi_search.cpp)
  target_include_directories(singc_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(singc_mpi PRIVATE singc_runtime MPI::MPI_CXX)
  # libsingc_mpi.so beside libsingc_runtime.so, where the runtime looks; RUNPATH to libmpi.
  set_target_properties(singc_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY
    "${CMAKE_CURRENT_BINARY_DIR}" INSTALL_RPATH_USE_LINK_PATH ON)
  singc_runtime_code(singc_mpi)
  # Whatever builds a solver builds the plugin its mpirun runs need.
  add_dependencies(singc_solver singc_mpi)
else()
  target_sources(singc_runtime PRIVATE src/mpi/no_mpi.cpp)
endif()
