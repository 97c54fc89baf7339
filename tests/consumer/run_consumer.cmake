# Run by ctest: builds tests/consumer against gaitkin, either installed into a temporary
# prefix (MODE=find_package) or pulled in with add_subdirectory (MODE=add_subdirectory),
# then runs the consumer program.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
endfunction()

set(gen_args -G "${GENERATOR}")
if(MODE STREQUAL "find_package")
  run(${CMAKE_COMMAND} ${gen_args} -S "${SOURCE_DIR}" -B "${WORK_DIR}/gaitkin-build"
      -DCMAKE_INSTALL_PREFIX=${WORK_DIR}/prefix -DGAITKIN_BUILD_TESTS=OFF
      -DGAITKIN_BUILD_CLI=OFF -DGAITKIN_BUILD_EXAMPLES=OFF -DGAITKIN_HEADER_CHECK=OFF
      -DGAITKIN_BUILD_PYTHON=OFF)
  run(${CMAKE_COMMAND} --install "${WORK_DIR}/gaitkin-build")
  run(${CMAKE_COMMAND} ${gen_args} -S "${SOURCE_DIR}/tests/consumer" -B "${WORK_DIR}/consumer-build"
      -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DGAITKIN_CONSUMER_MODE=find_package)
else()
  run(${CMAKE_COMMAND} ${gen_args} -S "${SOURCE_DIR}/tests/consumer" -B "${WORK_DIR}/consumer-build"
      -DGAITKIN_CONSUMER_MODE=add_subdirectory -DGAITKIN_SOURCE_DIR=${SOURCE_DIR})
endif()
run(${CMAKE_COMMAND} --build "${WORK_DIR}/consumer-build")
run("${WORK_DIR}/consumer-build/consumer")
message(STATUS "consumer (${MODE}) built and ran")
