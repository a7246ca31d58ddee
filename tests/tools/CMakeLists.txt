# Tests of the tools beyond singc: singplot's reading, projection, pictures and VTK export,
# on hand-written inputs and on the 3-slider solver's results, and its mechanism drawings.
set(output_dir "${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY "${output_dir}")
add_executable(tools_tests catch_main.cpp singplot_reading_test.cpp singplot_pictures_test.cpp
  singplot_vtk_test.cpp singplot_errors_test.cpp singplot_mechanism_test.cpp
  singplot_shading_test.cpp)
target_link_libraries(tools_tests PRIVATE singplot_mechanism Catch2::Catch2)
target_compile_definitions(tools_tests PRIVATE
  SINGPLOT="$<TARGET_FILE:singplot>"
  SINGC_THREE_SLIDER_SOLVER="$<TARGET_FILE:three_slider_solver>"
  SINGC_PLANAR_2DOF_LINKS_SOLVER="$<TARGET_FILE:planar_2dof_links_solver>"
  SINGC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  SINGPLOT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SINGPLOT_TEST_OUTPUT_DIR="${output_dir}")
add_dependencies(tools_tests singplot three_slider_solver planar_2dof_links_solver)
singc_warnings(tools_tests)
catch_discover_tests(tools_tests TEST_PREFIX "tools: ")

# singplot --html in a real browser: headless Chromium through Selenium (Debian's chromium,
# chromium-driver and python3-selenium). The Stewart-Gough slice's test (issue 36's) needs the
# spatial examples' solver: a test of its own, with them.
set(browser_environment "SINGPLOT=$<TARGET_FILE:singplot>"
  "SINGPLOT_TEST_OUTPUT_DIR=${output_dir}/browser"
  "SINGC_PLANAR_2DOF_LINKS_SOLVER=$<TARGET_FILE:planar_2dof_links_solver>"
  "SINGC_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples")
file(MAKE_DIRECTORY "${output_dir}/browser")
add_test(NAME "tools: the --html page in a browser"
  COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider -k "not stewart_gough"
    "${CMAKE_CURRENT_SOURCE_DIR}/browser/test_html_page.py")
set_tests_properties("tools: the --html page in a browser" PROPERTIES
  ENVIRONMENT "${browser_environment}" PROCESSORS 2)
if(SINGC_SPATIAL_END_TO_END)
  singc_add_solver(stewart_gough_orientation_solver "${PROJECT_SOURCE_DIR}/examples/stewart_gough.sym"
    FIX phi=2deg theta=30deg psi=87deg)
  add_test(NAME "tools: the Stewart-Gough slice's page in a browser"
    COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider -k stewart_gough
      "${CMAKE_CURRENT_SOURCE_DIR}/browser/test_html_page.py")
  set_tests_properties("tools: the Stewart-Gough slice's page in a browser" PROPERTIES
    ENVIRONMENT "${browser_environment};SINGC_STEWART_GOUGH_ORIENTATION_SOLVER=$<TARGET_FILE:stewart_gough_orientation_solver>"
    PROCESSORS 2)
endif()
