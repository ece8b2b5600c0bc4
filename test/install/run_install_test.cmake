# Installs the package from BUILD_DIR into a fresh prefix, then configures, builds and runs the
# consumer project against that prefix only. Invoked by CTest with -DBUILD_DIR=... -DWORK_DIR=...
# -DSOURCE_DIR=...
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "step failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

run_step(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/include/CGAL/Surface_mesh_analysis/topology.h")
  message(FATAL_ERROR "headers not installed under ${prefix}/include")
endif()
run_step(${CMAKE_COMMAND} -S "${SOURCE_DIR}/test/install/consumer" -B "${WORK_DIR}/build"
         -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
run_step(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run_step("${WORK_DIR}/build/consumer")
if(EXISTS "${BUILD_DIR}/libSurface_mesh_analysis_compiled.a")
  if(NOT EXISTS "${WORK_DIR}/build/consumer_compiled")
    message(FATAL_ERROR "the package has the compiled library, but the consumer did not find it")
  endif()
  run_step("${WORK_DIR}/build/consumer_compiled")
endif()
