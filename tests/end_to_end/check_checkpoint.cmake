# Runs that survive: a run killed with SIGKILL (execute_process's TIMEOUT) and a run stopped by
# --max-boxes both leave a checkpoint; --resume continues each, and the result is the same set
# of boxes as an uninterrupted run. SOLVER runs ARGS; WORK_DIR holds the files.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
separate_arguments(args UNIX_COMMAND "${ARGS}")

include(${CMAKE_CURRENT_LIST_DIR}/sorted_rows.cmake)

function(run expected_status)
  execute_process(COMMAND ${SOLVER} ${args} ${ARGN} RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status STREQUAL expected_status)
    message(FATAL_ERROR "${SOLVER} ${ARGN}: exit ${status}, expected ${expected_status}:\n${err}")
  endif()
  set(err "${err}" PARENT_SCOPE)
endfunction()

run(0 --out ${WORK_DIR}/whole.csv)
sorted_rows(${WORK_DIR}/whole.csv whole)

# Killed: the output is never half-written, the checkpoint is there.
set(ck ${WORK_DIR}/killed.json)
execute_process(COMMAND ${SOLVER} ${args} --checkpoint ${ck} --checkpoint-interval 0.2
    --out ${WORK_DIR}/killed.csv
  TIMEOUT 2 RESULT_VARIABLE status ERROR_QUIET)
if(EXISTS ${WORK_DIR}/killed.csv)
  message(FATAL_ERROR "the killed run finished (${status}); give it more work")
endif()
if(NOT EXISTS ${ck})
  message(FATAL_ERROR "the killed run left no checkpoint")
endif()
run(0 --resume ${ck} --checkpoint ${ck} --out ${WORK_DIR}/resumed.csv)
if(EXISTS ${ck})
  message(FATAL_ERROR "the checkpoint of a finished run is still there")
endif()
sorted_rows(${WORK_DIR}/resumed.csv resumed)
if(NOT resumed STREQUAL whole)
  message(FATAL_ERROR "killed and resumed: not the boxes of the uninterrupted run")
endif()

# Stopped by a limit: exit code 3 and a checkpoint to continue from.
set(ck ${WORK_DIR}/limited.json)
run(3 --max-boxes 200 --checkpoint ${ck} --out ${WORK_DIR}/limited.csv)
# The summary says how much was explored (rounded down), and the checkpoint keeps it: the
# resumed run's first progress report starts from there, and it ends at 1.
if(NOT err MATCHES "; explored (0\\.[0-9]+)\n")
  message(FATAL_ERROR "the limited run's summary gives no share below 1:\n${err}")
endif()
set(stopped_share ${CMAKE_MATCH_1})
run(0 --resume ${ck} --out ${WORK_DIR}/continued.csv --progress=json --progress-interval 0.001)
string(REGEX MATCH "{[^\n]*}" first_report "${err}")
string(JSON resumed_share GET "${first_report}" explored)
if(resumed_share LESS stopped_share)
  message(FATAL_ERROR "resumed at ${resumed_share} explored, the run stopped at ${stopped_share}")
endif()
if(NOT err MATCHES "; explored 1\n")
  message(FATAL_ERROR "the resumed run did not end with all explored:\n${err}")
endif()
sorted_rows(${WORK_DIR}/continued.csv continued)
if(NOT continued STREQUAL whole)
  message(FATAL_ERROR "stopped and resumed: not the boxes of the uninterrupted run")
endif()

# A checkpoint of another run is refused.
run(2 --resume ${ck} --sigma 0.7 --out ${WORK_DIR}/other.csv)
list(LENGTH whole count)
message(STATUS "checkpoints: killed, resumed and limited runs all gave the ${count} boxes")
