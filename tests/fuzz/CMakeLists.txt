# libFuzzer targets (SINGC_FUZZ=ON, clang): the .sym frontend, the URDF reader and singplot's result readers.
# Each target also runs, as a CTest test, over its seed corpus and its regressions (inputs a
# fuzzing run once found crashing or slow), so those stay fixed in every sanitized build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SINGC_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

function(singc_fuzz_target name source corpus)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  singc_warnings(${name})
  file(GLOB inputs CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}/*
    ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${corpus}/*)
  add_test(NAME "fuzz: ${name} on its corpus and regressions"
    COMMAND ${name} -timeout=10 ${inputs})
endfunction()

singc_fuzz_target(fuzz_frontend fuzz_frontend.cpp sym)
target_link_libraries(fuzz_frontend PRIVATE singc_frontend)
singc_fuzz_target(fuzz_result_reader fuzz_result_reader.cpp result)
target_link_libraries(fuzz_result_reader PRIVATE singplot_core)
singc_fuzz_target(fuzz_urdf fuzz_urdf.cpp urdf)
target_link_libraries(fuzz_urdf PRIVATE singc_frontend)
