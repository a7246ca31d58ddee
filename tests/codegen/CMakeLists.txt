# Codegen tests: the generated kernels of the shipped examples, compiled with -Werror into the
# test, against the frontend's own symbolic evaluation of the same IR (differential testing).
set(generated)
foreach(example three_slider planar_2dof four_bar_equations four_bar four_bar_kite
    planar_2dof_links slider_crank rssr three_rps arm3R)
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${example}")
  add_custom_command(OUTPUT "${dir}/${example}_model.cpp" "${dir}/${example}_model.hpp"
    COMMAND singc --emit-cpp "${dir}" --no-build "${PROJECT_SOURCE_DIR}/examples/${example}.sym"
    DEPENDS singc "${PROJECT_SOURCE_DIR}/examples/${example}.sym"
    COMMENT "singc: generating the kernels of ${example}" VERBATIM)
  list(APPEND generated "${dir}/${example}_model.cpp")
  list(APPEND generated_dirs "${dir}")
endforeach()

# The Stewart-Gough platform's constant-orientation slice: a spatial mechanism whose
# coefficients are functions of parameters (the fixed angles' cosines and sines).
set(dir "${CMAKE_CURRENT_BINARY_DIR}/stewart_gough")
add_custom_command(OUTPUT "${dir}/stewart_gough_model.cpp" "${dir}/stewart_gough_model.hpp"
  COMMAND singc --emit-cpp "${dir}" --no-build --fix phi=2deg --fix theta=30deg --fix psi=87deg
    "${PROJECT_SOURCE_DIR}/examples/stewart_gough.sym"
  DEPENDS singc "${PROJECT_SOURCE_DIR}/examples/stewart_gough.sym"
  COMMENT "singc: generating the kernels of a stewart_gough slice" VERBATIM)
list(APPEND generated "${dir}/stewart_gough_model.cpp")
list(APPEND generated_dirs "${dir}")

# The UR5e in the slice of docs/results.md: a serial arm's kernels, its coefficients
# functions of the four fixed joints' angles.
set(dir "${CMAKE_CURRENT_BINARY_DIR}/ur5e")
add_custom_command(OUTPUT "${dir}/ur5e_model.cpp" "${dir}/ur5e_model.hpp"
  COMMAND singc --emit-cpp "${dir}" --no-build --fix shoulder_pan=0 --fix wrist_3=0
    --fix shoulder_lift=-1 --fix wrist_1=0.3 "${PROJECT_SOURCE_DIR}/examples/ur5e.sym"
  DEPENDS singc "${PROJECT_SOURCE_DIR}/examples/ur5e.sym"
  COMMENT "singc: generating the kernels of a ur5e slice" VERBATIM)
list(APPEND generated "${dir}/ur5e_model.cpp")
list(APPEND generated_dirs "${dir}")

add_executable(codegen_tests catch_main.cpp kernels_test.cpp emit_test.cpp sampled_sets_test.cpp
  stewart_gough_test.cpp ${generated})
target_include_directories(codegen_tests PRIVATE ${generated_dirs})
target_link_libraries(codegen_tests PRIVATE singc_codegen singc::runtime Catch2::Catch2
  Eigen3::Eigen)
target_compile_definitions(codegen_tests PRIVATE
  SINGC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
set_source_files_properties(${generated} PROPERTIES COMPILE_OPTIONS "-Werror")
singc_warnings(codegen_tests)
catch_discover_tests(codegen_tests TEST_PREFIX "codegen: ")
