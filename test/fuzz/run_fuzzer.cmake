# Runs one fuzz target for a fixed number of runs (the CTest test of test/fuzz/CMakeLists.txt):
#   cmake -DFUZZER=... -DCORPUS=<seeds> -DRUNS=<n> -DMAX_LEN=<bytes> -DWORK=<scratch dir> -P run_fuzzer.cmake
# (-DREGRESSIONS=<folder of past reproducers>, optional, run too when it exists.)
# New corpus entries and crash reproducers go to WORK (the first corpus directory given to
# libFuzzer is the one it writes to), never to the seeds in the repository.
foreach(var FUZZER CORPUS RUNS MAX_LEN WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: ${var} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/corpus")
set(corpora "${WORK}/corpus" "${CORPUS}")
if(DEFINED REGRESSIONS AND IS_DIRECTORY "${REGRESSIONS}")
  list(APPEND corpora "${REGRESSIONS}")
endif()
execute_process(
  COMMAND "${FUZZER}" ${corpora}
          -runs=${RUNS} -max_len=${MAX_LEN} -timeout=10 -rss_limit_mb=2048 -seed=1
          -artifact_prefix=${WORK}/ -print_final_stats=1
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  file(GLOB artifacts "${WORK}/crash-*" "${WORK}/leak-*" "${WORK}/timeout-*" "${WORK}/oom-*")
  message(FATAL_ERROR "${FUZZER} failed (status ${status}); reproducers: ${artifacts}")
endif()
