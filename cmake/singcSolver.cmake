# singc_add_solver(<target> <file> [MECHANISM <name>] [FIX NAME=V...] [ARGS singc-options...]
#                  [DEPENDS files...]): at build time, singc writes the mechanism's C++ sources
# (a slice, with each FIX as a `singc --fix`; ARGS passed as they are, e.g. `ARGS --tip tool0`
# for a URDF file; DEPENDS, the URDF file a .sym file's `robot` line reads); they are
# built as executable <target>, linked with singc::solver. The mechanism's name is read from
# a .sym file's `mechanism NAME` line or a URDF file's `<robot name="...">` unless given.
function(singc_add_solver target sym)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "MECHANISM" "FIX;ARGS;DEPENDS")
  get_filename_component(sym "${sym}" ABSOLUTE)
  set(name "${arg_MECHANISM}")
  if(NOT name AND sym MATCHES "\\.urdf$")
    # singc names the mechanism after the robot, other characters than [A-Za-z0-9_] made '_'.
    file(READ "${sym}" text)
    string(REGEX MATCH "<robot[^>]*[ \t\n]name=\"([^\"]*)\"" found "${text}")
    string(REGEX REPLACE "[^A-Za-z0-9_]" "_" name "${CMAKE_MATCH_1}")
    if(name MATCHES "^[0-9]")
      set(name "robot_${name}")
    endif()
  elseif(NOT name)
    file(STRINGS "${sym}" line REGEX "^[ \t]*mechanism[ \t]+[A-Za-z_][A-Za-z0-9_]*" LIMIT_COUNT 1)
    string(REGEX REPLACE "^[ \t]*mechanism[ \t]+([A-Za-z_][A-Za-z0-9_]*).*" "\\1" name "${line}")
  endif()
  if(NOT name)
    message(FATAL_ERROR "singc_add_solver: no 'mechanism NAME' line or robot name in ${sym}")
  endif()
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_sources")
  set(sources "${dir}/${name}_model.hpp" "${dir}/${name}_model.cpp" "${dir}/${name}_main.cpp")
  set(fixes "")
  foreach(fix ${arg_FIX})
    list(APPEND fixes --fix ${fix})
  endforeach()
  add_custom_command(OUTPUT ${sources}
    COMMAND ${SINGC_COMPILER_TARGET} --emit-cpp "${dir}" --no-build ${fixes} ${arg_ARGS} "${sym}"
    DEPENDS "${sym}" ${arg_DEPENDS} ${SINGC_COMPILER_TARGET}
    COMMENT "singc: generating the solver sources of ${name}"
    VERBATIM)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE singc::solver)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()
