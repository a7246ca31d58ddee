# singc_add_solver(<target> <file.sym> [MECHANISM <name>] [FIX NAME=V...]): at build time, singc
# writes the mechanism's C++ sources (a slice, with each FIX as a `singc --fix`); they are built
# as executable <target>, linked with singc::runtime. The mechanism's name is read from its
# `mechanism NAME` line unless given.
function(singc_add_solver target sym)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "MECHANISM" "FIX")
  get_filename_component(sym "${sym}" ABSOLUTE)
  set(name "${arg_MECHANISM}")
  if(NOT name)
    file(STRINGS "${sym}" line REGEX "^[ \t]*mechanism[ \t]+[A-Za-z_][A-Za-z0-9_]*" LIMIT_COUNT 1)
    string(REGEX REPLACE "^[ \t]*mechanism[ \t]+([A-Za-z_][A-Za-z0-9_]*).*" "\\1" name "${line}")
  endif()
  if(NOT name)
    message(FATAL_ERROR "singc_add_solver: no 'mechanism NAME' line in ${sym}")
  endif()
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_sources")
  set(sources "${dir}/${name}_model.hpp" "${dir}/${name}_model.cpp" "${dir}/${name}_main.cpp")
  set(fixes "")
  foreach(fix ${arg_FIX})
    list(APPEND fixes --fix ${fix})
  endforeach()
  add_custom_command(OUTPUT ${sources}
    COMMAND ${SINGC_COMPILER_TARGET} --emit-cpp "${dir}" --no-build ${fixes} "${sym}"
    DEPENDS "${sym}" ${SINGC_COMPILER_TARGET}
    COMMENT "singc: generating the solver sources of ${name}"
    VERBATIM)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE singc::runtime)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()
