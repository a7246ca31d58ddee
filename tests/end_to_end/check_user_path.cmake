# Compiles INPUT with `singc INPUT -o WORK_DIR/solver`, runs `solver cspace --sigma 0.1` and
# checks that it succeeded and wrote boxes, and that it allocates with mimalloc exactly when MIMALLOC.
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

# With MIMALLOC (SINGC_MIMALLOC), the solver allocates through mimalloc: asked to, mimalloc
# says so when the process starts; no mimalloc, no such line.
execute_process(COMMAND ${CMAKE_COMMAND} -E env MIMALLOC_VERBOSE=1 ${WORK_DIR}/solver --help
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}${err}" "mimalloc: process init" found)
if(MIMALLOC AND found EQUAL -1)
  message(FATAL_ERROR "the solver does not allocate with mimalloc:\n${out}\n${err}")
elseif(NOT MIMALLOC AND NOT found EQUAL -1)
  message(FATAL_ERROR "the solver allocates with mimalloc, which SINGC_MIMALLOC left out")
endif()
