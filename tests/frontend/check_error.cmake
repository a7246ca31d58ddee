# Runs `singc --emit-equations INPUT` on bad input: singc must exit with code 2 and print
# exactly one line.
# - A bad file: its first line reads "# expect: LINE:COLUMN: MESSAGE", and the line printed
#   must be "INPUT:LINE:COLUMN: error: MESSAGE".
# - A bad --fix (FIX set): INPUT is a good file, and the line must be "error: EXPECTED".
set(args --emit-equations ${INPUT})
if(DEFINED FIX)
  list(APPEND args --fix ${FIX})
  set(wanted "error: ${EXPECTED}")
else()
  file(READ ${INPUT} head LIMIT 4000)
  string(REGEX MATCH "^# expect: ([^\n]*)" first "${head}")
  string(REGEX MATCH "^([0-9]+:[0-9]+): (.*)$" parts "${CMAKE_MATCH_1}")
  set(wanted "${INPUT}:${CMAKE_MATCH_1}: error: ${CMAKE_MATCH_2}")
endif()
execute_process(COMMAND ${SINGC} ${args}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
string(REGEX REPLACE "\n$" "" err "${err}")
if(NOT status EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${status}; stderr: ${err}")
endif()
if(NOT err STREQUAL wanted)
  message(FATAL_ERROR "expected\n  ${wanted}\ngot\n  ${err}")
endif()
