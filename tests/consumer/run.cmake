# Installs the build tree into WORK_DIR/prefix, configures and builds the consumer, and runs it.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed: ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
# A sanitized library needs a sanitized consumer (CONSUMER_FLAGS is empty otherwise).
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
    "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
# The installed Python package imports from its install directory alone (no build tree).
if(PYTHON AND PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK_DIR}/prefix/${PYTHON_INSTALL_DIR}
                          ${PYTHON} -c "import mhs, os; assert os.path.dirname(mhs.__file__).startswith('${WORK_DIR}'); print(mhs.parking.plan('${DATA_DIR}/tpcap/Case1.csv').status)"
                  WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "solved")
    message(FATAL_ERROR "the installed Python package does not work:\n${out}\n${err}")
  endif()
endif()
message(STATUS "consumer built against the installed package and ran")
