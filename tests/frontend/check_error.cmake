# Runs `singc --emit-equations INPUT` on bad input: singc must exit with code 2 and print
# exactly one line.
# - A bad .sym file: its first line reads "# expect: LINE:COLUMN: MESSAGE", and the line printed
#   must be "INPUT:LINE:COLUMN: error: MESSAGE".
# - A bad URDF file (run with --tip tip): its first line reads "<!-- expect: LINE: MESSAGE -->",
#   or "<!-- expect: -: MESSAGE -->" for an error of the whole file, and the line printed must
#   be "INPUT:LINE: error: MESSAGE" (tinyxml2 gives elements a line, not a column), or
#   "INPUT: error: MESSAGE".
# - A bad --fix (FIX set): INPUT is a good file, and the line must be "error: EXPECTED".
# - Bad options (OPTIONS set, a list): the line must be EXPECTED.
set(args --emit-equations ${INPUT})
if(DEFINED FIX)
  list(APPEND args --fix ${FIX})
  set(wanted "error: ${EXPECTED}")
elseif(DEFINED OPTIONS)
  list(APPEND args ${OPTIONS})
  set(wanted "${EXPECTED}")
else()
  file(READ ${INPUT} head LIMIT 4000)
  if(INPUT MATCHES "\\.urdf$")
    list(APPEND args --tip tip)
    string(REGEX MATCH "^<!-- expect: ([^\n]*) -->" first "${head}")
  else()
    string(REGEX MATCH "^# expect: ([^\n]*)" first "${head}")
  endif()
  if(NOT first)
    message(FATAL_ERROR "${INPUT} does not open with the error it expects")
  endif()
  string(REGEX MATCH "^(-|[0-9]+|[0-9]+:[0-9]+): (.*)$" parts "${CMAKE_MATCH_1}")
  if(CMAKE_MATCH_1 STREQUAL "-")
    set(wanted "${INPUT}: error: ${CMAKE_MATCH_2}")
  else()
    set(wanted "${INPUT}:${CMAKE_MATCH_1}: error: ${CMAKE_MATCH_2}")
  endif()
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
