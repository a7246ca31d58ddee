# Tests of the singc runtime: one Catch2 executable, each test case registered with CTest.
add_executable(runtime_tests
  test_main.cpp
  test_models.cpp
  singular_models.cpp
  test_interval.cpp
  test_angle.cpp
  test_relaxation.cpp
  test_bind.cpp
  test_definitions.cpp
  test_kernels.cpp
  test_shrink.cpp
  test_constraint_propagation.cpp
  random_lp.cpp
  test_active_set_simplex.cpp
  test_reduced_lp.cpp
  test_dual_bound.cpp
  test_solve.cpp
  test_parallel.cpp test_random_systems.cpp
  test_membership.cpp
  test_singular_set.cpp
  test_writers.cpp
  test_components.cpp
  test_certify.cpp
  test_solver_main.cpp
  test_explored_share.cpp
  test_progress_report.cpp
  test_refine.cpp
  test_substituted_system.cpp
  test_checkpoint.cpp
  test_kernel_matrix.cpp
  test_chart_paving.cpp
  test_quantity_chart.cpp
  test_pose_solutions.cpp
  test_union.cpp
  test_boundary_over_chart.cpp
)
target_link_libraries(runtime_tests PRIVATE singc::runtime Catch2::Catch2
  nlohmann_json::nlohmann_json PkgConfig::CLP)
# The LP internals (the active-set simplex) are tested directly, against CLP.
target_include_directories(runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
singc_warnings(runtime_tests)
include(Catch)
catch_discover_tests(runtime_tests)
