# libFuzzer targets with AddressSanitizer and UndefinedBehaviorSanitizer (doc/pages/developer.md,
# "Fuzzing"). Clang only. Two ways in:
#  - from the top-level project with -DSMA_FUZZ=ON (and CMAKE_CXX_COMPILER=clang++);
#  - standalone, as scripts/fuzz does:
#      cmake -S test/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
# Each target gets a CTest test (label `fuzz`) that runs it on its seed corpus, corpus/<target>/,
# and on the reproducers of the bugs it found, regressions/<target>/, for a short fixed number of
# runs. The library is used header-only: the compiled companion
# library would have to be built with the same sanitizer and coverage flags.

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(Surface_mesh_analysis_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
  find_package(CGAL 5.5 REQUIRED)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  include(CGAL_Eigen3_support)
  if(NOT TARGET CGAL::Eigen3_support)
    message(FATAL_ERROR "Eigen 3.4 is required (Debian package libeigen3-dev)")
  endif()
  set(SMA_FUZZ ON)
endif()

option(SMA_FUZZ "Build the libFuzzer targets of test/fuzz (clang only)" OFF)
if(NOT SMA_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SMA_FUZZ needs clang (libFuzzer); the compiler is ${CMAKE_CXX_COMPILER_ID}: "
                  "no fuzz target is built")
  return()
endif()

enable_testing()
set(SMA_FUZZ_RUNS 2000 CACHE STRING "Runs of each fuzz target in its CTest test")

get_filename_component(sma_fuzz_include "${CMAKE_CURRENT_SOURCE_DIR}/../../include" ABSOLUTE)

add_library(sma_fuzz_settings INTERFACE)
target_include_directories(sma_fuzz_settings INTERFACE ${sma_fuzz_include})
target_link_libraries(sma_fuzz_settings INTERFACE CGAL::CGAL CGAL::Eigen3_support)
# -UNDEBUG: CGAL's and Eigen's assertions stay on whatever the build type (a failed CGAL
# assertion throws a CGAL::Failure_exception, which is not Invalid_input, hence a finding).
target_compile_options(sma_fuzz_settings INTERFACE
  -O1 -g -UNDEBUG -fno-omit-frame-pointer
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -Wall -Wextra)
target_link_options(sma_fuzz_settings INTERFACE -fsanitize=fuzzer,address,undefined)

set(sma_fuzz_targets fuzz_read_off fuzz_read_obj fuzz_read_ply fuzz_read_stl fuzz_algorithms)
foreach(target ${sma_fuzz_targets})
  # The algorithms' seeds include a genus-2 surface of 7 KB.
  if(target STREQUAL fuzz_algorithms)
    set(max_len 8192)
  else()
    set(max_len 4096)
  endif()
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sma_fuzz_settings)
  # Runs on a copy of the seeds' list only (no corpus directory is written: the seeds are
  # passed as files), so the repository stays clean.
  add_test(NAME ${target}
    COMMAND ${CMAKE_COMMAND}
      -DFUZZER=$<TARGET_FILE:${target}>
      -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
      -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}
      -DRUNS=${SMA_FUZZ_RUNS}
      -DMAX_LEN=${max_len}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/ctest-${target}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 900)
endforeach()
