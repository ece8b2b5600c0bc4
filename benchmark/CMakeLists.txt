# Benchmarks (doc/pages/developer.md: Tests): each program times ours and a peer on the same inputs in the same
# run and prints one row per case (case, size, ours_ms, peer_ms, ratio). scripts/bench builds
# them in Release and runs them all; CTest runs them once on tiny inputs (bench_smoke).

add_library(sma_benchmark_settings INTERFACE)
target_link_libraries(sma_benchmark_settings INTERFACE sma_build_settings)
# The data folder is found at run time (test/common/data_dir.h), not compiled in.
target_include_directories(sma_benchmark_settings INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/test/common)

# Builds every benchmark, for scripts/bench.
add_custom_target(sma_benchmarks)

# sma_add_benchmark(NAME source...) builds bench_NAME and adds it to the list scripts/bench and
# bench_smoke run.
function(sma_add_benchmark name)
  add_executable(bench_${name} ${ARGN})
  target_link_libraries(bench_${name} PRIVATE sma_benchmark_settings)
  sma_use_precompiled_headers(bench_${name})
  add_dependencies(sma_benchmarks bench_${name})
  set_property(GLOBAL APPEND PROPERTY SMA_BENCHMARK_FILES "$<TARGET_FILE:bench_${name}>")
endfunction()

sma_add_benchmark(topology bench_topology.cpp)
sma_add_benchmark(duality bench_duality.cpp)
sma_add_benchmark(parameterization bench_parameterization.cpp)
sma_add_benchmark(cut_graph bench_cut_graph.cpp)
sma_add_benchmark(remeshing bench_remeshing.cpp)

sma_add_benchmark(reeb bench_reeb.cpp)

sma_add_benchmark(smoothing_quality bench_smoothing_quality.cpp)
# OpenMesh (Debian's libopenmesh-dev) is a peer of this benchmark only; without it, its rows are
# skipped with a printed note.
find_library(SMA_OPENMESH_CORE OpenMeshCore)
find_library(SMA_OPENMESH_TOOLS OpenMeshTools)
find_path(SMA_OPENMESH_INCLUDE OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh PATHS /usr/include)
if(SMA_OPENMESH_CORE AND SMA_OPENMESH_TOOLS AND SMA_OPENMESH_INCLUDE)
  target_include_directories(bench_smoothing_quality SYSTEM PRIVATE ${SMA_OPENMESH_INCLUDE})
  target_link_libraries(bench_smoothing_quality PRIVATE ${SMA_OPENMESH_TOOLS} ${SMA_OPENMESH_CORE})
  target_compile_definitions(bench_smoothing_quality PRIVATE SMA_HAVE_OPENMESH _USE_MATH_DEFINES)
else()
  message(STATUS "OpenMesh not found: bench_smoothing_quality runs without the OpenMesh peer")
endif()

sma_add_benchmark(bubbles bench_bubbles.cpp)
sma_add_benchmark(plumber bench_plumber.cpp)

# ---------------------------------------------------------------- after the last benchmark
get_property(sma_benchmark_files GLOBAL PROPERTY SMA_BENCHMARK_FILES)
string(REPLACE ";" "\n" sma_benchmark_lines "${sma_benchmark_files}")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/benchmarks.txt CONTENT "${sma_benchmark_lines}\n")

if(SMA_BUILD_TESTS OR SMA_BUILD_EXAMPLES)
  add_test(NAME bench_smoke
    COMMAND ${CMAKE_COMMAND} -DLIST=${CMAKE_CURRENT_BINARY_DIR}/benchmarks.txt -DARGS=--smoke
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.cmake)
  set_tests_properties(bench_smoke PROPERTIES LABELS benchmark
    ENVIRONMENT "CGAL_DATA_DIR=${SMA_DATA_DIR}")
endif()
