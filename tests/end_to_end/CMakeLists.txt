# End-to-end tests: the shipped examples compiled by singc into solvers (at build time, with
# singc_add_solver), run as a user would, and their boxes checked against the known sets.
singc_add_solver(three_slider_solver "${PROJECT_SOURCE_DIR}/examples/three_slider.sym")
singc_add_solver(planar_2dof_solver "${PROJECT_SOURCE_DIR}/examples/planar_2dof.sym")
singc_add_solver(four_bar_solver "${PROJECT_SOURCE_DIR}/examples/four_bar_equations.sym")
singc_add_solver(four_bar_links_solver "${PROJECT_SOURCE_DIR}/examples/four_bar.sym")
singc_add_solver(four_bar_kite_solver "${PROJECT_SOURCE_DIR}/examples/four_bar_kite.sym")
singc_add_solver(planar_2dof_links_solver "${PROJECT_SOURCE_DIR}/examples/planar_2dof_links.sym")
singc_add_solver(slider_crank_solver "${PROJECT_SOURCE_DIR}/examples/slider_crank.sym")
singc_add_solver(arm3R_solver "${PROJECT_SOURCE_DIR}/examples/arm3R.sym")
singc_add_solver(arm2R_solver "${PROJECT_SOURCE_DIR}/examples/arm2R.sym")
singc_add_solver(three_rpr_slice_solver "${PROJECT_SOURCE_DIR}/examples/three_rpr.sym"
  FIX platform=0)
# Held out from the examples: Innocenti and Parenti-Castelli's 3-RPR, leg 1 held (aspects).
singc_add_solver(innocenti_3rpr_solver
  "${CMAKE_CURRENT_SOURCE_DIR}/mechanisms/innocenti_3rpr.sym" FIX P1=14.98)
# Held out too: Wenger's orthogonal 3R, a cuspidal arm (aspects).
singc_add_solver(wenger_3r_solver "${CMAKE_CURRENT_SOURCE_DIR}/mechanisms/wenger_3r.sym")
# And an elbow 3R without offsets, not cuspidal (cuspidal).
singc_add_solver(elbow_3r_solver "${CMAKE_CURRENT_SOURCE_DIR}/mechanisms/elbow_3r.sym")
# And a 3R arm drawn at random, without cusp points (cusp).
singc_add_solver(generic_3r_solver "${CMAKE_CURRENT_SOURCE_DIR}/mechanisms/generic_3r.sym")
# Spatial linkages and URDF robots, whose solvers are the largest to build. The sanitized CI
# check leaves them out (SINGC_SPATIAL_END_TO_END=OFF): the main test run has them, and a
# build with ASan would spend most of its time compiling their kernels.
option(SINGC_SPATIAL_END_TO_END "build and run the spatial examples' end-to-end tests" ON)
set(solvers three_slider_solver planar_2dof_solver four_bar_solver four_bar_links_solver
  four_bar_kite_solver planar_2dof_links_solver slider_crank_solver arm3R_solver
  arm2R_solver three_rpr_slice_solver innocenti_3rpr_solver wenger_3r_solver elbow_3r_solver
  generic_3r_solver)
set(sources progress_test.cpp streaming_test.cpp three_slider_test.cpp three_slider_sets_test.cpp four_bar_test.cpp
  planar_2dof_test.cpp four_bar_kite_test.cpp planar_2dof_links_test.cpp slider_crank_test.cpp
  arm3R_test.cpp three_rpr_test.cpp components_test.cpp aspects_test.cpp
  aspects_regions_test.cpp cuspidal_test.cpp cusp_test.cpp certify_test.cpp)
if(SINGC_SPATIAL_END_TO_END)
  # In the slices of docs/results.md (the solvers' --param moves them).
  singc_add_solver(ur5e_slice_solver "${PROJECT_SOURCE_DIR}/examples/ur5e.sym"
    FIX shoulder_pan=0 wrist_3=0 shoulder_lift=-1 wrist_1=0.3)
  # Its aspects: det J does not depend on the first and last joints.
  singc_add_solver(ur5e_aspects_solver "${PROJECT_SOURCE_DIR}/examples/ur5e.sym"
    FIX shoulder_pan=0 wrist_3=0)
  set(sg_orientation phi=2deg theta=30deg psi=87deg)
  singc_add_solver(stewart_gough_links_z_solver "${PROJECT_SOURCE_DIR}/examples/stewart_gough_links.sym"
    FIX ${sg_orientation} x=10 y=5)
  singc_add_solver(stewart_gough_links_y_solver "${PROJECT_SOURCE_DIR}/examples/stewart_gough_links.sym"
    FIX ${sg_orientation} x=4 z=50)
  singc_add_solver(stewart_gough_links_y_full_solver
    "${PROJECT_SOURCE_DIR}/examples/stewart_gough_links.sym" FIX ${sg_orientation} x=4 z=50
    ARGS --legs full)
  singc_add_solver(rssr_solver "${PROJECT_SOURCE_DIR}/examples/rssr.sym")
  singc_add_solver(three_rps_slice_solver "${PROJECT_SOURCE_DIR}/examples/three_rps.sym"
    FIX P2=2 P3=2.5)
  # Robots read from URDF files: the UR5e's slice as ur5e.sym's, a 3R arm, the four-bar knee.
  set(urdf_dir "${PROJECT_SOURCE_DIR}/tests/frontend/urdf")
  singc_add_solver(ur5e_urdf_slice_solver "${PROJECT_SOURCE_DIR}/examples/ur5e.urdf"
    ARGS --tip tool0 FIX shoulder_pan=0 wrist_3=0 shoulder_lift=-1 wrist_1=0.3)
  singc_add_solver(elbow_3r_slice_solver "${urdf_dir}/elbow_3r.urdf"
    ARGS --tip tip --outputs vx,vy,vz FIX waist=0.5)
  singc_add_solver(knee_solver "${urdf_dir}/knee.sym" DEPENDS "${urdf_dir}/knee.urdf")
  # Real robots' files as xacro writes them (tests/frontend/urdf/robots/): the Kinova Jaco 2 in
  # a slice of its off-centre joints 2 and 3, the Franka Panda to its flange past its hand's
  # mimic fingers, and a 2R arm whose names no identifier holds.
  set(robots_dir "${urdf_dir}/robots")
  singc_add_solver(jaco2_slice_solver "${robots_dir}/kinova_j2n6s300.urdf"
    ARGS --tip j2n6s300_end_effector
    FIX j2n6s300_joint_1=0 j2n6s300_joint_4=0.5 j2n6s300_joint_5=1.2 j2n6s300_joint_6=0.3)
  singc_add_solver(panda_flange_solver "${robots_dir}/franka_panda.urdf" ARGS --tip panda_link8)
  singc_add_solver(odd_names_2r_solver "${urdf_dir}/odd_names_2r.urdf"
    ARGS --tip tool_ --outputs vx,vy)
  # 6R arms whose tool's frame is the pose of `ik` and `cuspidal` (cuspidal_6r_test.cpp).
  singc_add_solver(ur5e_frames_solver "${PROJECT_SOURCE_DIR}/examples/ur5e.sym"
    ARGS --frames variables)
  singc_add_solver(wenger_6r_solver "${CMAKE_CURRENT_SOURCE_DIR}/mechanisms/wenger_6r.sym"
    ARGS --frames variables)
  list(APPEND solvers ur5e_slice_solver ur5e_aspects_solver stewart_gough_links_z_solver
    stewart_gough_links_y_solver stewart_gough_links_y_full_solver rssr_solver three_rps_slice_solver ur5e_urdf_slice_solver
    elbow_3r_slice_solver knee_solver jaco2_slice_solver panda_flange_solver
    odd_names_2r_solver ur5e_frames_solver wenger_6r_solver)
  list(APPEND sources ur5e_test.cpp stewart_gough_links_test.cpp rssr_test.cpp
    three_rps_test.cpp urdf_test.cpp urdf_robots_test.cpp cuspidal_6r_test.cpp)
endif()

set(output_dir "${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY "${output_dir}")
add_executable(end_to_end_tests catch_main.cpp ${sources})
# util: forkpty, for the progress bar drawn on a pseudo-terminal.
target_link_libraries(end_to_end_tests PRIVATE Catch2::Catch2 Eigen3::Eigen nlohmann_json::nlohmann_json
  util tinyxml2::tinyxml2)
target_include_directories(end_to_end_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(end_to_end_tests PRIVATE
  SINGC_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")
# Each solver's path as a macro: three_slider_solver -> SINGC_THREE_SLIDER_SOLVER.
foreach(solver ${solvers})
  string(TOUPPER "SINGC_${solver}" macro)
  target_compile_definitions(end_to_end_tests PRIVATE "${macro}=\"$<TARGET_FILE:${solver}>\"")
endforeach()
target_compile_definitions(end_to_end_tests PRIVATE SINGC_TEST_OUTPUT_DIR="${output_dir}")
add_dependencies(end_to_end_tests ${solvers})
singc_warnings(end_to_end_tests)
catch_discover_tests(end_to_end_tests TEST_PREFIX "end to end: ")

# The user's path: `singc FILE -o SOLVER` (a nested CMake build against the build-tree
# package), then the solver run on its own.
add_test(NAME "end to end: singc -o builds a working solver"
  COMMAND ${CMAKE_COMMAND} -DSINGC=$<TARGET_FILE:singc>
    -DINPUT=${PROJECT_SOURCE_DIR}/examples/three_slider.sym
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/user_path -DMIMALLOC=${SINGC_MIMALLOC}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_user_path.cmake)
# A solver run on its own loads no MPI library: the runtime loads its MPI part only under an
# MPI launcher (the dynamic loader's own list of the files it opens, LD_DEBUG=files).
add_test(NAME "end to end: a solver run without mpirun loads no MPI library"
  COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files
    $<TARGET_FILE:three_slider_solver> cspace --sigma 0.5 --out ${output_dir}/no_mpi.csv)
set_tests_properties("end to end: a solver run without mpirun loads no MPI library" PROPERTIES
  PASS_REGULAR_EXPRESSION "file=[^ ]*libsingc_runtime.so" FAIL_REGULAR_EXPRESSION "libmpi|libsingc_mpi")
# And a solver of singc_add_solver() allocates with mimalloc too (SINGC_MIMALLOC).
if(SINGC_MIMALLOC)
  add_test(NAME "end to end: a solver of singc_add_solver allocates with mimalloc"
    COMMAND ${CMAKE_COMMAND} -E env MIMALLOC_VERBOSE=1 $<TARGET_FILE:three_slider_solver> --help)
  set_tests_properties("end to end: a solver of singc_add_solver allocates with mimalloc"
    PROPERTIES PASS_REGULAR_EXPRESSION "mimalloc: process init")
endif()

# A rebuild of an unchanged mechanism is a cache hit.
add_test(NAME "end to end: singc reuses the solver of an unchanged mechanism"
  COMMAND ${CMAKE_COMMAND} -DSINGC=$<TARGET_FILE:singc>
    -DINPUT=${PROJECT_SOURCE_DIR}/examples/three_slider.sym
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cache.cmake)

# Runs that survive (issue: reliability): SIGKILL, resume; a limit, resume.
add_test(NAME "end to end: a killed or stopped run resumes to the same boxes"
  COMMAND ${CMAKE_COMMAND} -DSOLVER=$<TARGET_FILE:planar_2dof_solver>
    "-DARGS=cspace --sigma 0.05 --threads 2"
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/checkpoint_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_checkpoint.cmake)
set_tests_properties("end to end: a killed or stopped run resumes to the same boxes"
  PROPERTIES PROCESSORS 2)
add_test(NAME "end to end: SIGINT and SIGTERM stop a run with a checkpoint and an incomplete result"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_signals.sh $<TARGET_FILE:planar_2dof_solver>
    ${CMAKE_CURRENT_BINARY_DIR}/signals_test cspace 0.15)
set_tests_properties("end to end: SIGINT and SIGTERM stop a run with a checkpoint and an incomplete result"
  PROPERTIES PROCESSORS 2)

# The generic path is the oracle of the generated kernels: the same boxes, in the same order.
foreach(set cspace all)
  add_test(NAME "end to end: --generic gives the boxes of the generated kernels (3-slider ${set})"
    COMMAND ${CMAKE_COMMAND} -DSOLVER=$<TARGET_FILE:three_slider_solver>
      "-DARGS=${set} --sigma 0.01 --param L2=0.8"
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/generic_${set}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generic.cmake)
endforeach()

# The installed package: `cmake --install` into a scratch prefix, then the installed singc
# compiles a mechanism against the installed runtime, with no reference to the build tree.
add_test(NAME "end to end: the installed singc builds a working solver"
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DINPUT=${PROJECT_SOURCE_DIR}/examples/three_slider.sym
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed
    $<$<BOOL:${SINGC_MPI}>:-DMPIEXEC=${MPIEXEC_EXECUTABLE}>
    $<$<BOOL:${SINGC_PYTHON}>:-DPYTHON=${Python_EXECUTABLE}>
    $<$<BOOL:${SINGC_PYTHON}>:-DPYTHON_SITE=${SINGC_PYTHON_INSTALL_DIR}>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)

# A build that fails shows what cmake and the compiler said, and exits with code 1.
add_test(NAME "end to end: a failed solver build is reported"
  COMMAND ${CMAKE_COMMAND} -E env SINGC_PACKAGE_DIR=/nonexistent/singc
    $<TARGET_FILE:singc> ${PROJECT_SOURCE_DIR}/examples/three_slider.sym
    -o ${CMAKE_CURRENT_BINARY_DIR}/never_built)
set_tests_properties("end to end: a failed solver build is reported" PROPERTIES
  WILL_FAIL TRUE)
add_test(NAME "end to end: a failed solver build shows cmake's errors"
  COMMAND ${CMAKE_COMMAND} -E env SINGC_PACKAGE_DIR=/nonexistent/singc
    $<TARGET_FILE:singc> ${PROJECT_SOURCE_DIR}/examples/three_slider.sym
    -o ${CMAKE_CURRENT_BINARY_DIR}/never_built)
set_tests_properties("end to end: a failed solver build shows cmake's errors" PROPERTIES
  PASS_REGULAR_EXPRESSION "find_package.*singc.*error: building the solver for 'three_slider' failed")

# Distributed runs under mpirun (SINGC_MPI): three ranks on two cores give the boxes of one
# process; failures end the job with a clear error. Named "mpi: " so that a run can leave
# them out (ctest -E "mpi: ").
if(SINGC_MPI)
  set(mpi_cases
    "3-slider's C-space|three_slider_solver|cspace --sigma 0.005 --param L2=0.8|ON|OFF"
    "2-DOF manipulator's C-space|planar_2dof_solver|cspace --sigma 0.5|OFF|OFF"
    "kite's labelled singularities, all|four_bar_kite_solver|all --sigma 0.05|ON|ON"
    # A union: the Stewart-Gough legs' forward set is J's system and the six legs' locks.
    "Stewart-Gough legs' forward set, a union of systems|stewart_gough_links_y_solver|forward --sigma 0.2 --param x=4.180958478122484 --param z=50|OFF|OFF|3"
    "Stewart-Gough legs' labelled singularities, all|stewart_gough_links_y_solver|all --sigma 0.2 --param x=4.180958478122484 --param z=50|OFF|ON|3")
  foreach(case IN LISTS mpi_cases)
    string(REPLACE "|" ";" case "${case}")
    list(GET case 0 label)
    list(GET case 1 solver)
    list(GET case 2 args)
    list(GET case 3 json)
    list(GET case 4 same_order)
    # Isolated points (the legs' slice) give few boxes: a case may say how few it expects.
    set(min_rows 10)
    list(LENGTH case fields)
    if(fields GREATER 5)
      list(GET case 5 min_rows)
    endif()
    set(name "mpi: 3 ranks give the boxes of one process (${label})")
    add_test(NAME "${name}"
      COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DRANKS=3
        -DSOLVER=$<TARGET_FILE:${solver}> "-DARGS=${args}" -DJSON=${json}
        -DSAME_ORDER=${same_order} -DMIN_ROWS=${min_rows}
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mpi_${solver}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi.cmake)
    set_tests_properties("${name}" PROPERTIES PROCESSORS 2 TIMEOUT 300)
  endforeach()
  add_test(NAME "mpi: a job killed or stopped resumes from its checkpoint on other ranks"
    COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
      -DSOLVER=$<TARGET_FILE:planar_2dof_solver> "-DARGS=cspace --sigma 0.05"
      -DMEMORY_SOLVER=$<TARGET_FILE:three_slider_solver> "-DMEMORY_ARGS=cspace"
      "-DMEMORY_SIGMAS=0.0004;0.0001"
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mpi_checkpoints
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_checkpoint.cmake)
  set_tests_properties("mpi: a job killed or stopped resumes from its checkpoint on other ranks"
    PROPERTIES PROCESSORS 2 TIMEOUT 300)
  add_test(NAME "mpi: the SLURM example resubmits itself until the result is whole"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm_example.sh
      ${PROJECT_SOURCE_DIR}/examples/cluster/solve.slurm ${MPIEXEC_EXECUTABLE}
      $<TARGET_FILE:planar_2dof_solver> ${CMAKE_CURRENT_BINARY_DIR}/slurm_example cspace 0.05)
  set_tests_properties("mpi: the SLURM example resubmits itself until the result is whole"
    PROPERTIES PROCESSORS 2 TIMEOUT 300)
  # A solver whose runtime has no MPI plugin beside it (only its library copied, found first
  # through LD_LIBRARY_PATH) says so under mpirun, and how to build it.
  add_test(NAME "mpi: a runtime without its MPI plugin says so under mpirun"
    COMMAND sh -c "rm -rf \"$0\" && mkdir -p \"$0\" && cp \"$1\" \"$0\"/ && cd \"$0\" && \
LD_LIBRARY_PATH=\"$0\" \"$2\" -np 2 --oversubscribe --allow-run-as-root -x LD_LIBRARY_PATH \
\"$3\" cspace --sigma 0.5 --out boxes.csv"
      ${CMAKE_CURRENT_BINARY_DIR}/mpi_no_plugin $<TARGET_FILE:singc_runtime>
      ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:three_slider_solver>)
  set_tests_properties("mpi: a runtime without its MPI plugin says so under mpirun" PROPERTIES
    PASS_REGULAR_EXPRESSION "its MPI part [^ ]*mpi_no_plugin/libsingc_mpi.so cannot be loaded \\(is it built\\? cmake --build BUILD_DIR --target singc_mpi\\)"
    PROCESSORS 2 TIMEOUT 120)
  # Each rank stops at its own box limit, at its own time: the ranks agree to skip the union's
  # other systems together (a rank searching alone would wait for the others for ever).
  add_test(NAME "mpi: a union of systems stopped by a limit ends incomplete on every rank"
    COMMAND sh -c "timeout 120 \"$0\" -np 3 --oversubscribe --allow-run-as-root \"$1\" forward \
--sigma 0.2 --param x=4.180958478122484 --param z=50 --threads 1 --max-boxes 2 --out \"$2\"; \
test $? -eq 3"
      ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:stewart_gough_links_y_solver>
      ${CMAKE_CURRENT_BINARY_DIR}/mpi_union_stopped.csv)
  set_tests_properties("mpi: a union of systems stopped by a limit ends incomplete on every rank"
    PROPERTIES PROCESSORS 2 TIMEOUT 180)
  add_test(NAME "mpi: a bad option, another search or a failed rank ends the job with an error"
    COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
      -DSOLVER=$<TARGET_FILE:planar_2dof_solver> "-DARGS=cspace --sigma 0.05 --threads 1"
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mpi_failures
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_failure.cmake)
  set_tests_properties("mpi: a bad option, another search or a failed rank ends the job with an error"
    PROPERTIES PROCESSORS 2 TIMEOUT 300)
endif()
