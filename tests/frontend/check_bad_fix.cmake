# Runs `singc --emit-equations INPUT --fix FIX`: a bad --fix must exit with code 2 and print
# exactly the one line "error: EXPECTED".
execute_process(COMMAND ${SINGC} --emit-equations ${INPUT} --fix ${FIX}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
string(REGEX REPLACE "\n$" "" err "${err}")
if(NOT status EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${status}; stderr: ${err}")
endif()
if(NOT err STREQUAL "error: ${EXPECTED}")
  message(FATAL_ERROR "expected\n  error: ${EXPECTED}\ngot\n  ${err}")
endif()
