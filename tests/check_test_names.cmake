# No Catch2 test case may be named from "-": Catch reads such a name on the command line that
# CTest runs it with as an option, and the test never runs (two did not, once, while CTest
# passed them on the help text Catch printed instead).
file(GLOB_RECURSE sources "${SOURCE_DIR}/*.cpp")
foreach(source ${sources})
  file(STRINGS "${source}" lines REGEX "TEST_CASE\\(\"-")
  if(lines)
    message(FATAL_ERROR "${source}: a test case named from '-': ${lines}")
  endif()
endforeach()
