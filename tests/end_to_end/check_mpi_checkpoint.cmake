# Coordinated checkpoints under `MPIEXEC`: a job of 3 ranks checkpointing every 0.2 s, one
# rank killed with SIGKILL, resumes with 2 ranks to the boxes of an uninterrupted run; a job
# stopped by SIGTERM on one rank writes a last checkpoint that one process resumes; a plain
# process's checkpoint resumes under mpirun; and a job's memory stays flat while its solution
# boxes grow, the boxes streamed to rank 0 (and its checkpoints' solution log) as they come.
# SOLVER runs ARGS (a search of a few seconds); MEMORY_SOLVER runs MEMORY_ARGS at the sigmas
# MEMORY_SIGMAS (two, the second with at least 3 times the boxes); WORK_DIR holds the files.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
separate_arguments(args UNIX_COMMAND "${ARGS}")
set(mpirun ${MPIEXEC} --oversubscribe --allow-run-as-root)

include(${CMAKE_CURRENT_LIST_DIR}/sorted_rows.cmake)

# Runs a command; sets status and err in the caller.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET
    TIMEOUT 300)
  set(status "${status}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect expected_status label)
  run(${ARGN})
  if(NOT status STREQUAL expected_status)
    message(FATAL_ERROR "${label}: exit ${status}, expected ${expected_status}:\n${err}")
  endif()
  set(err "${err}" PARENT_SCOPE)
endfunction()

# The job of RANKS ranks in which the rank named `rank` first runs the shell command WHAT.
function(job_with_rank ranks rank what)
  run(${mpirun} -np ${ranks}
    sh -c "if [ \"$OMPI_COMM_WORLD_RANK\" = ${rank} ]\nthen ${what}\nfi\nexec \"$0\" \"$@\""
    ${ARGN})
  set(status "${status}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_boxes_of_whole file label)
  sorted_rows(${file} rows)
  if(NOT rows STREQUAL whole)
    list(LENGTH rows count)
    message(FATAL_ERROR "${label}: ${count} rows, not the boxes of the uninterrupted run")
  endif()
endfunction()

expect(0 "one process" ${SOLVER} ${args} --threads 2 --out ${WORK_DIR}/whole.csv)
sorted_rows(${WORK_DIR}/whole.csv whole)

# Rank 1 is killed 1.5 s into the job: mpirun ends it, the last checkpoint survives.
set(ck ${WORK_DIR}/killed.json)
job_with_rank(3 1 "(sleep 1.5 && kill -9 $$) &" ${SOLVER} ${args} --threads 1
  --checkpoint ${ck} --checkpoint-interval 0.2 --out ${WORK_DIR}/killed.csv)
if(status EQUAL 0 OR EXISTS ${WORK_DIR}/killed.csv)
  message(FATAL_ERROR "the job with a killed rank finished (${status}); give it more work")
endif()
if(NOT EXISTS ${ck} OR NOT EXISTS ${ck}.solutions)
  message(FATAL_ERROR "the job with a killed rank left no checkpoint:\n${err}")
endif()
file(READ ${ck} doc)
string(JSON saved_boxes GET "${doc}" solution_boxes)
string(JSON open_boxes LENGTH "${doc}" open)
if(saved_boxes EQUAL 0 OR open_boxes EQUAL 0)
  message(FATAL_ERROR "the killed job's checkpoint holds ${saved_boxes} solution boxes and "
    "${open_boxes} open boxes: it was not taken during the search")
endif()
expect(0 "resumed with 2 ranks" ${mpirun} -np 2 ${SOLVER} ${args} --threads 1 --resume ${ck}
  --checkpoint ${ck} --checkpoint-interval 0.2 --out ${WORK_DIR}/resumed.csv)
if(NOT err MATCHES "; 2 ranks, .*; explored 1\n")
  message(FATAL_ERROR "the resumed job did not end with all explored:\n${err}")
endif()
if(EXISTS ${ck} OR EXISTS ${ck}.solutions)
  message(FATAL_ERROR "the checkpoint of a finished job is still there")
endif()
expect_boxes_of_whole(${WORK_DIR}/resumed.csv "killed on 3 ranks, resumed on 2")

# Rank 2 is asked to stop: the job writes a last checkpoint and an incomplete result.
set(ck ${WORK_DIR}/stopped.json)
job_with_rank(3 2 "(sleep 1.5 && kill -TERM $$) &" ${SOLVER} ${args} --threads 1
  --checkpoint ${ck} --out ${WORK_DIR}/stopped.csv)
if(NOT status EQUAL 3 OR NOT EXISTS ${ck} OR NOT err MATCHES "continue with --resume")
  message(FATAL_ERROR "a stopped rank: exit ${status}, expected 3 and a checkpoint:\n${err}")
endif()
expect(0 "resumed as one process" ${SOLVER} ${args} --threads 2 --resume ${ck}
  --out ${WORK_DIR}/continued.csv)
expect_boxes_of_whole(${WORK_DIR}/continued.csv "stopped on 3 ranks, resumed as one process")

# A plain process's checkpoint (a box limit) resumes under mpirun.
set(ck ${WORK_DIR}/limited.json)
expect(3 "one process, limited" ${SOLVER} ${args} --threads 2 --max-boxes 2000
  --checkpoint ${ck} --out ${WORK_DIR}/limited.csv)
expect(0 "resumed with 3 ranks" ${mpirun} -np 3 ${SOLVER} ${args} --threads 1 --resume ${ck}
  --out ${WORK_DIR}/ranks.csv)
expect_boxes_of_whole(${WORK_DIR}/ranks.csv "limited as one process, resumed on 3 ranks")

# Memory: the peak of the largest rank (the summary's "MB peak") at two sigmas, with checkpoints.
separate_arguments(memory_args UNIX_COMMAND "${MEMORY_ARGS}")
set(sizes "")
foreach(sigma IN LISTS MEMORY_SIGMAS)
  expect(0 "memory at sigma ${sigma}" ${mpirun} -np 2 ${MEMORY_SOLVER} ${memory_args} --sigma
    ${sigma} --threads 1 --checkpoint ${WORK_DIR}/memory.json --checkpoint-interval 0.2
    --out ${WORK_DIR}/memory.csv)
  if(NOT err MATCHES "([0-9]+) solution boxes, .* ([0-9]+) MB peak\\); 2 ranks")
    message(FATAL_ERROR "no summary with the peak memory:\n${err}")
  endif()
  list(APPEND sizes "${CMAKE_MATCH_1}|${CMAKE_MATCH_2}")
endforeach()
list(GET sizes 0 small)
list(GET sizes 1 large)
string(REPLACE "|" ";" small "${small}")
string(REPLACE "|" ";" large "${large}")
list(GET small 0 small_boxes)
list(GET small 1 small_mb)
list(GET large 0 large_boxes)
list(GET large 1 large_mb)
math(EXPR enough "3 * ${small_boxes}")
if(large_boxes LESS enough)
  message(FATAL_ERROR "the larger run has ${large_boxes} boxes, the smaller ${small_boxes}")
endif()
# Held in memory, the extra boxes (six sides of 16 bytes, and a vector's overhead) would take
# about 100 bytes each, over 10 MB; streamed, the peak grows by less than 3 MB.
math(EXPR limit "${small_mb} + 3")
if(large_mb GREATER limit)
  message(FATAL_ERROR "peak memory grew from ${small_mb} MB (${small_boxes} boxes) to "
    "${large_mb} MB (${large_boxes} boxes)")
endif()
list(LENGTH whole count)
message(STATUS "mpi checkpoints: killed on 3 ranks and resumed on 2, stopped and resumed as one "
  "process, limited and resumed on 3 ranks: the ${count} boxes each time; memory ${small_mb} MB "
  "for ${small_boxes} boxes, ${large_mb} MB for ${large_boxes}")
