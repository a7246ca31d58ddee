# The test suite mirrors the source layout: runtime, frontend, codegen, end to end, tools and
# the Python module.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_subdirectory(runtime)
add_subdirectory(frontend)
add_subdirectory(codegen)
add_subdirectory(end_to_end)
add_subdirectory(tools)
if(SINGC_PYTHON)
  add_subdirectory(python)
endif()

add_test(NAME "tests: no test case is named from '-'"
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)
