# The distributed search: SOLVER ARGS under `MPIEXEC -np RANKS` gives the boxes of one process
# (as sorted rows), in one file written by rank 0, with every rank having done part of the
# work; with JSON, the summary counts the ranks, their messages and the boxes of the file;
# with SAME_ORDER (the set `all`, whose boxes come in the order of its plan), the file is the
# one process's, byte for byte. WORK_DIR holds the files; the one process's file must have
# at least MIN_ROWS lines (default 10), header included.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
separate_arguments(args UNIX_COMMAND "${ARGS}")
set(mpirun ${MPIEXEC} -np ${RANKS} --oversubscribe --allow-run-as-root)

function(sorted_rows file out)
  file(STRINGS ${file} rows)
  list(POP_FRONT rows header)
  list(SORT rows)
  set(${out} "${header};${rows}" PARENT_SCOPE)
endfunction()

function(run label)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status ERROR_VARIABLE err TIMEOUT 300)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${label}: exit ${status}:\n${err}")
  endif()
  set(err "${err}" PARENT_SCOPE)
endfunction()

run("one process" ${SOLVER} ${args} --threads 2 --out ${WORK_DIR}/one.csv)
sorted_rows(${WORK_DIR}/one.csv one)
# Lines, header included (a list would also split the `all` types' semicolons).
file(READ ${WORK_DIR}/one.csv one_text)
string(REGEX MATCHALL "\n" newlines "${one_text}")
list(LENGTH newlines count)
if(NOT DEFINED MIN_ROWS)
  set(MIN_ROWS 10)
endif()
if(count LESS MIN_ROWS)
  message(FATAL_ERROR "too few boxes to compare (${count} rows)")
endif()

run("${RANKS} ranks" ${mpirun} ${SOLVER} ${args} --threads 1 --out ${WORK_DIR}/ranks.csv)
if(SAME_ORDER)
  file(READ ${WORK_DIR}/ranks.csv ranks_text)
  if(NOT one_text STREQUAL ranks_text)
    message(FATAL_ERROR "${RANKS} ranks wrote another file than one process")
  endif()
endif()
sorted_rows(${WORK_DIR}/ranks.csv ranks)
if(NOT ranks STREQUAL one)
  message(FATAL_ERROR "${RANKS} ranks gave other rows than the ${count} lines of one process")
endif()
# The summary: "...; 3 ranks, M MPI messages (X per box processed), A to B boxes processed
# per rank". A rank with no box would mean that no work was stolen.
if(NOT err MATCHES "; ${RANKS} ranks, ([0-9]+) MPI messages \\(([0-9.]+) per box processed\\), ([0-9]+) to ([0-9]+) boxes processed per rank")
  message(FATAL_ERROR "no summary of the ranks on stderr:\n${err}")
endif()
set(messages ${CMAKE_MATCH_1})
# The ranks' shares explored add up to the whole search space.
if(NOT err MATCHES "; explored 1\n")
  message(FATAL_ERROR "the ranks' shares do not add up to 1:\n${err}")
endif()
set(fewest ${CMAKE_MATCH_3})
if(fewest EQUAL 0)
  message(FATAL_ERROR "a rank processed no box: the work was not shared\n${err}")
endif()

if(JSON)
  run("${RANKS} ranks, JSON" ${mpirun} ${SOLVER} ${args} --threads 1 --out ${WORK_DIR}/ranks.json)
  file(READ ${WORK_DIR}/ranks.json doc)
  string(JSON complete GET "${doc}" complete)
  string(JSON boxes LENGTH "${doc}" boxes)
  string(JSON reported GET "${doc}" summary solution_boxes)
  string(JSON ranks_field GET "${doc}" summary ranks)
  string(JSON per_rank LENGTH "${doc}" summary boxes_per_rank)
  string(JSON explored GET "${doc}" summary explored)
  if(NOT explored EQUAL 1)
    message(FATAL_ERROR "JSON of ${RANKS} ranks: explored ${explored}, not 1")
  endif()
  math(EXPR rows "${count} - 1")  # without the header
  if(NOT complete OR NOT boxes EQUAL rows OR NOT reported EQUAL rows OR NOT ranks_field EQUAL
     RANKS OR NOT per_rank EQUAL RANKS)
    message(FATAL_ERROR "JSON of ${RANKS} ranks: complete ${complete}, ${boxes} boxes and "
      "${reported} in the summary (expected ${rows}), ${ranks_field} ranks, ${per_rank} counts")
  endif()
endif()
math(EXPR rows "${count} - 1")
message(STATUS "${RANKS} ranks: the ${rows} boxes of one process, ${messages} messages, at least "
  "${fewest} boxes processed per rank")
