# The Python module's tests (pytest), each file one CTest test: the module from the build tree,
# the examples, and the 3-slider's and the 2R arm's solver binaries to compare with.
set(environment
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "SINGC_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples"
  "SINGC_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/output"
  "SINGC_THREE_SLIDER_SOLVER=$<TARGET_FILE:three_slider_solver>"
  "SINGC_ARM2R_SOLVER=$<TARGET_FILE:arm2R_solver>"
  "SINGC_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache"
  "MPLBACKEND=Agg")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/output")
foreach(test compile solve results threads)
  add_test(NAME "python: ${test}"
    COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider
      "${CMAKE_CURRENT_SOURCE_DIR}/test_${test}.py")
  set_tests_properties("python: ${test}" PROPERTIES ENVIRONMENT "${environment}")
endforeach()
# The solve tests build models (cmake and the compiler, once each: then the cache has them).
set_tests_properties("python: solve" "python: threads" "python: results" PROPERTIES PROCESSORS 2)
