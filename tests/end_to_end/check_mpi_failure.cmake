# Failures under `MPIEXEC -np 3`, none of which may leave a result that looks whole: a bad
# option, the set `aspects` and a missing checkpoint are one `error:` line and exit code 2; a rank
# that runs another search, or alone has a bad option, is named; a rank killed during the
# search (SIGKILL) fails the job with no result file; a rank stopped by SIGTERM stops them all,
# and rank 0 writes what was found, marked incomplete, with exit code 3. SOLVER runs ARGS (a search of
# several seconds on one rank); WORK_DIR holds the files.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
separate_arguments(args UNIX_COMMAND "${ARGS}")
set(mpirun ${MPIEXEC} -np 3 --oversubscribe --allow-run-as-root)

# Runs the job; sets status and err in the caller.
function(job)
  execute_process(COMMAND ${mpirun} ${ARGN} RESULT_VARIABLE status ERROR_VARIABLE err
    OUTPUT_QUIET TIMEOUT 120)
  set(status "${status}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# A rank whose environment names it (OMPI_COMM_WORLD_RANK) runs the shell command WHAT
# before it execs SOLVER ... (lines, not semicolons, which would split a CMake list).
function(job_with_rank rank what)
  job(sh -c "if [ \"$OMPI_COMM_WORLD_RANK\" = ${rank} ]\nthen ${what}\nfi\nexec \"$0\" \"$@\""
    ${ARGN})
  set(status "${status}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_usage_error message)
  job(${ARGN})
  string(REGEX MATCHALL "(^|\n)error: " lines "${err}")
  list(LENGTH lines count)
  if(NOT status EQUAL 2 OR NOT count EQUAL 1 OR NOT err MATCHES "${message}")
    message(FATAL_ERROR "${ARGN}: exit ${status} with ${count} error lines, expected 2 and one "
      "line saying '${message}':\n${err}")
  endif()
endfunction()

expect_usage_error("--sigma -1: sigma must be > 0" ${SOLVER} cspace --sigma -1)
expect_usage_error("the set 'aspects' does not run under mpirun" ${SOLVER} aspects)
expect_usage_error("--resume: cannot read the checkpoint"
  ${SOLVER} ${args} --resume ${WORK_DIR}/never.json)

# Rank 1 shrinks boxes with another rho: its boxes would not mix with the others'.
job_with_rank(1 "set -- \"$@\" --rho 0.7" ${SOLVER} ${args} --out ${WORK_DIR}/mixed.csv)
if(NOT status EQUAL 2 OR NOT err MATCHES "error: rank 1 of 3: this rank's search differs" OR
   EXISTS ${WORK_DIR}/mixed.csv)
  message(FATAL_ERROR "a rank with another rho: exit ${status}, expected 2:\n${err}")
endif()

# Only rank 1 is given a bad option (and no --threads, whose default every rank works out
# together): the others must not wait for it, and the error names it.
job_with_rank(1 "set -- \"$@\" --rho 2" ${SOLVER} cspace --out ${WORK_DIR}/one_bad.csv)
if(NOT status EQUAL 2 OR NOT err MATCHES "error: rank 1 of 3: --rho 2: rho must be in" OR
   EXISTS ${WORK_DIR}/one_bad.csv)
  message(FATAL_ERROR "a bad option on rank 1 only: exit ${status}, expected 2:\n${err}")
endif()

# Rank 1 dies a second into the search, without a word.
set(out ${WORK_DIR}/killed.csv)
job_with_rank(1 "(sleep 1 && kill -9 $$) &" ${SOLVER} ${args} --out ${out})
# mpirun's own words (Open MPI's): the job ended because of the signal, and of nothing else.
if(status EQUAL 0 OR EXISTS ${out} OR NOT err MATCHES "rank 1 .*signal 9")
  message(FATAL_ERROR "a killed rank: exit ${status}, expected a failure naming rank 1's "
    "signal 9 and no ${out}:\n${err}")
endif()

# Rank 2 is asked to stop: every rank stops, rank 0 writes the boxes found so far.
set(out ${WORK_DIR}/stopped.json)
job_with_rank(2 "(sleep 2 && kill -TERM $$) &" ${SOLVER} ${args} --out ${out})
if(NOT status EQUAL 3 OR NOT err MATCHES "incomplete: " OR NOT EXISTS ${out})
  message(FATAL_ERROR "a stopped rank: exit ${status}, expected 3 and a result:\n${err}")
endif()
file(READ ${out} doc)
string(JSON complete GET "${doc}" complete)
string(JSON ranks GET "${doc}" summary ranks)
if(complete OR NOT ranks EQUAL 3)
  message(FATAL_ERROR "a stopped rank: complete is ${complete}, ranks ${ranks} in ${out}")
endif()
message(STATUS "mpi failures: usage errors, another search, a killed and a stopped rank")
