# Compiles INPUT twice with an empty cache (SINGC_CACHE_DIR = WORK_DIR/cache): the first run
# builds, the second copies the cached solver; both solvers run. Then --no-cache builds again.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(ENV{SINGC_CACHE_DIR} ${WORK_DIR}/cache)

function(compile output expect_cached)
  execute_process(COMMAND ${SINGC} ${INPUT} -o ${WORK_DIR}/${output} ${ARGN}
    RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "singc failed (${status}):\n${err}")
  endif()
  string(FIND "${err}" "from the cache" at)
  if(expect_cached AND at EQUAL -1)
    message(FATAL_ERROR "${output}: expected a cache hit, singc said:\n${err}")
  elseif(NOT expect_cached AND NOT at EQUAL -1)
    message(FATAL_ERROR "${output}: expected a build, singc said:\n${err}")
  endif()
  execute_process(COMMAND ${WORK_DIR}/${output} all --sigma 0.01
    RESULT_VARIABLE status OUTPUT_VARIABLE boxes ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT boxes MATCHES "IIM")
    message(FATAL_ERROR "${output} does not work (${status}): ${err}")
  endif()
endfunction()

compile(first FALSE)
compile(second TRUE)
compile(third FALSE --no-cache)
message(STATUS "singc: a build, a cache hit, a --no-cache build")
