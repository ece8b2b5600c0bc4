# Runs every benchmark listed in LIST (one executable per line) with the arguments ARGS, and
# fails if one of them fails (a crash, or ours and the peer disagreeing; never a time).
# Usage: cmake -DLIST=benchmarks.txt -DARGS=--smoke -P run_benchmarks.cmake
file(STRINGS "${LIST}" benchmarks)
separate_arguments(arguments UNIX_COMMAND "${ARGS}")
foreach(benchmark IN LISTS benchmarks)
  execute_process(COMMAND "${benchmark}" ${arguments} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${benchmark} ${ARGS} failed (exit status ${status})")
  endif()
endforeach()
