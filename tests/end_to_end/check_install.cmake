# Installs BUILD_DIR into WORK_DIR/prefix, compiles INPUT with the installed singc and runs the
# solver it built, under MPIEXEC's mpirun as well when given; with PYTHON, also compiles and
# solves it with the installed Python package (PYTHON_SITE: where it goes, relative to the
# prefix). SINGC_PACKAGE_DIR is cleared so that
# only the installed package can serve.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
  RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "install failed: ${err}")
endif()
unset(ENV{SINGC_PACKAGE_DIR})
execute_process(COMMAND ${WORK_DIR}/prefix/bin/singc ${INPUT} -o ${WORK_DIR}/solver -v --no-cache
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "installed singc failed (${status}):\n${out}\n${err}")
endif()
if(NOT err MATCHES "singc_DIR=${WORK_DIR}/prefix/")
  message(FATAL_ERROR "installed singc did not use the installed package:\n${err}")
endif()
execute_process(COMMAND ${WORK_DIR}/solver cspace --sigma 0.2 --out ${WORK_DIR}/boxes.csv
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the solver failed (${status}): ${err}")
endif()
# With MPIEXEC (SINGC_MPI), the installed solver runs under mpirun too: its runtime finds the
# installed MPI plugin beside it.
if(DEFINED MPIEXEC)
  execute_process(COMMAND ${MPIEXEC} -np 2 --oversubscribe --allow-run-as-root ${WORK_DIR}/solver
      cspace --sigma 0.2 --out ${WORK_DIR}/ranks.csv
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT err MATCHES "2 ranks")
    message(FATAL_ERROR "the installed solver failed under mpirun (${status}):\n${out}\n${err}")
  endif()
endif()
if(DEFINED PYTHON)
  set(ENV{PYTHONPATH} "${WORK_DIR}/prefix/${PYTHON_SITE}")
  set(ENV{SINGC_CACHE_DIR} "${WORK_DIR}/cache")
  execute_process(COMMAND ${PYTHON} -c "
import singc
assert singc.__file__.startswith('${WORK_DIR}/prefix/'), singc.__file__
r = singc.compile('${INPUT}').solve('cspace', sigma=0.2)
assert r.complete and len(r) > 0, r
print(len(r))"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the installed Python package failed (${status}):\n${out}\n${err}")
  endif()
endif()
