# Runs `singc --emit-equations INPUT` on a bad input. Its first line reads
# "# expect: LINE:COLUMN: MESSAGE"; singc must exit with code 2 and print exactly one line,
# "INPUT:LINE:COLUMN: error: MESSAGE".
file(READ ${INPUT} head LIMIT 4000)
string(REGEX MATCH "^# expect: ([^\n]*)" first "${head}")
set(expected "${CMAKE_MATCH_1}")
execute_process(COMMAND ${SINGC} --emit-equations ${INPUT}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
string(REGEX REPLACE "\n$" "" err "${err}")
string(REGEX MATCH "^([0-9]+:[0-9]+): (.*)$" parts "${expected}")
set(wanted "${INPUT}:${CMAKE_MATCH_1}: error: ${CMAKE_MATCH_2}")
if(NOT status EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${status}; stderr: ${err}")
endif()
if(NOT err STREQUAL wanted)
  message(FATAL_ERROR "expected\n  ${wanted}\ngot\n  ${err}")
endif()
