# Compiles INPUT with `singc INPUT -o WORK_DIR/solver`, runs `solver cspace --sigma 0.1` and
# checks that it succeeded and wrote boxes.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(ENV{SINGC_CACHE_DIR} ${WORK_DIR}/cache)  # a build, never a hit from an earlier run
execute_process(COMMAND ${SINGC} ${INPUT} -o ${WORK_DIR}/solver
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "singc failed (${status}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK_DIR}/solver cspace --sigma 0.1 --out ${WORK_DIR}/boxes.csv
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the solver failed (${status}): ${err}")
endif()
file(STRINGS ${WORK_DIR}/boxes.csv rows)
list(LENGTH rows count)
if(count LESS 10)
  message(FATAL_ERROR "expected many boxes, got ${count} rows")
endif()
message(STATUS "singc -o: solver wrote ${count} rows; ${err}")
