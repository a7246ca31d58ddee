# Runs `singc --emit-equations INPUT [OPTIONS]` and compares its output with the EXPECTED file.
# Set UPDATE=1 to rewrite the expected file instead.
execute_process(COMMAND ${SINGC} --emit-equations ${INPUT} ${OPTIONS}
  OUTPUT_VARIABLE actual ERROR_VARIABLE errors RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "singc failed (${status}): ${errors}")
endif()
if(UPDATE)
  file(WRITE ${EXPECTED} "${actual}")
  return()
endif()
file(READ ${EXPECTED} expected)
if(NOT actual STREQUAL expected)
  file(WRITE ${EXPECTED}.actual "${actual}")
  message(FATAL_ERROR "--emit-equations output differs from ${EXPECTED}; "
    "see ${EXPECTED}.actual (diff them; rerun with -DUPDATE=1 to accept)")
endif()
