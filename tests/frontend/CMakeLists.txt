# Frontend tests: the passes in process (Catch2), golden --emit-equations output, and one bad
# input per file, each naming the diagnostic it must produce on its first line.
add_executable(frontend_tests
  catch_main.cpp
  language/parse_test.cpp
  language/spatial_test.cpp
  urdf/urdf_test.cpp
  urdf/urdf_rules_test.cpp
  urdf/urdf_robots_test.cpp
  linkage/spatial_linkage_test.cpp
  linkage/legs_test.cpp
  linkage/joint_limits_test.cpp
  assembly/pose_test.cpp
  systems/velocity_test.cpp
  systems/quadratic_form_test.cpp
  systems/cusp_set_test.cpp)
target_include_directories(frontend_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(frontend_tests PRIVATE singc_frontend Catch2::Catch2 Eigen3::Eigen
  tinyxml2::tinyxml2)
target_compile_definitions(frontend_tests PRIVATE
  SINGC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  SINGC_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SINGC_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/scratch")
singc_warnings(frontend_tests)
catch_discover_tests(frontend_tests TEST_PREFIX "frontend: ")

foreach(example three_slider planar_2dof four_bar four_bar_kite planar_2dof_links
    slider_crank stewart_gough stewart_gough_columns rssr three_rps)
  add_test(NAME "frontend: golden --emit-equations ${example}"
    COMMAND ${CMAKE_COMMAND}
      -DSINGC=$<TARGET_FILE:singc>
      -DINPUT=${PROJECT_SOURCE_DIR}/examples/${example}.sym
      -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/golden/${example}.txt
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake)
endforeach()

# The Stewart-Gough legs reduced to distances, in the constant-orientation slice of
# docs/results.md: the legs, their ranges and locks, and the systems with the locks.
add_test(NAME "frontend: golden --emit-equations stewart_gough_links (orientation slice)"
  COMMAND ${CMAKE_COMMAND} -DSINGC=$<TARGET_FILE:singc>
    -DINPUT=${PROJECT_SOURCE_DIR}/examples/stewart_gough_links.sym
    "-DOPTIONS=--fix;phi=2deg;--fix;theta=30deg;--fix;psi=87deg"
    -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/golden/stewart_gough_links_slice.txt
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake)

# URDF robots: the chain as read and the systems, a planar 2R arm and the four-bar knee closed
# on a URDF tree (run from this folder, so that the file paths printed are the same anywhere).
foreach(case "planar_2r|urdf/planar_2r.urdf|--tip;tool;--outputs;vx,vy" "knee|urdf/knee.sym|")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 input)
  list(SUBLIST parts 2 -1 options)
  add_test(NAME "frontend: golden --emit-equations ${name} (URDF)"
    COMMAND ${CMAKE_COMMAND} -DSINGC=$<TARGET_FILE:singc> -DINPUT=${input} "-DOPTIONS=${options}"
      -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/golden/${name}_urdf.txt
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

file(GLOB bad_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad/*.sym
  ${CMAKE_CURRENT_SOURCE_DIR}/bad_urdf/*.urdf)
foreach(bad ${bad_inputs})
  get_filename_component(name ${bad} NAME)
  add_test(NAME "frontend: bad input ${name}"
    COMMAND ${CMAKE_COMMAND} -DSINGC=$<TARGET_FILE:singc> -DINPUT=${bad}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_error.cmake)
endforeach()

# Thousands of variables: a result within the timeout (about 6 s for 1000 on this machine).
add_test(NAME "frontend: a mechanism of 1000 coordinates compiles"
  COMMAND ${CMAKE_COMMAND} -DSINGC=$<TARGET_FILE:singc> -DCOUNT=1000
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_many_variables.cmake)
set_tests_properties("frontend: a mechanism of 1000 coordinates compiles" PROPERTIES TIMEOUT 120)

# singc --fix: a value that is not a number, and a quantity the mechanism lacks (a spatial
# joint with two freedoms has two quantities, neither named as the joint).
foreach(case "three_slider|xC=abc|--fix xC=abc: 'abc' is not a number"
    "three_slider|q=1|--fix q: the mechanism has no coordinate or angle 'q' (it has yA, yB, xC)"
    "rssr|SB=0|--fix SB: the mechanism has no coordinate or angle 'SB' (it has A, R)"
    "three_rps|P1=9|--fix P1=9: outside its range [0.2, 6]")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 example)
  list(GET parts 1 fix)
  list(GET parts 2 expected)
  add_test(NAME "frontend: singc --fix ${fix} is refused (${example})"
    COMMAND ${CMAKE_COMMAND} -DSINGC=$<TARGET_FILE:singc>
      -DINPUT=${PROJECT_SOURCE_DIR}/examples/${example}.sym "-DFIX=${fix}"
      "-DEXPECTED=${expected}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_error.cmake)
endforeach()

# A URDF file's chain is chosen by options: each wrong choice is an error naming the fix.
set(arm "${CMAKE_CURRENT_SOURCE_DIR}/urdf/planar_2r.urdf")
set(ur5e_sym "${PROJECT_SOURCE_DIR}/examples/ur5e.sym")
foreach(case
    "no --tip|${arm}||error: ${arm}: a URDF file needs --tip LINK, the link whose twist is the output"
    "no such tip|${arm}|--tip,hand|${arm}: error: no link 'hand' in the URDF (its links: base, upper, fore, tool)"
    "too many outputs|${arm}|--tip,tool|${arm}: error: the chain from 'base' to 'tool' has 2 moving joints (shoulder, elbow), but 6 outputs: choose 2 (or fewer, for a redundant arm's workspace) of the tip's twist wx, wy, wz, vx, vy, vz with --outputs, e.g. --outputs vx,vy, which move independently at a generic configuration"
    "an unknown output|${arm}|--tip,tool,--outputs,vx,speed|error: --outputs: 'speed' is no component of a twist (wx, wy, wz, vx, vy or vz)"
    "an output twice|${arm}|--tip,tool,--outputs,vx,vx|error: --outputs: 'vx' is named twice"
    "a root past the tip|${arm}|--tip,upper,--root,fore|${arm}: error: link 'fore' is not on the path from the tree's root to 'upper'"
    "--tip for a .sym file|${ur5e_sym}|--tip,tool0|error: --tip, --root and --outputs choose a URDF file's chain, and ${ur5e_sym} is not a .urdf file")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 input)
  list(GET parts 2 options)
  list(GET parts 3 expected)
  string(REPLACE "," ";" options "${options}")
  add_test(NAME "frontend: a URDF chain's options: ${name} is refused"
    COMMAND ${CMAKE_COMMAND} -DSINGC=$<TARGET_FILE:singc> -DINPUT=${input}
      "-DOPTIONS=${options}" "-DEXPECTED=${expected}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_error.cmake)
endforeach()
