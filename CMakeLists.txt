cmake_minimum_required(VERSION 3.16)
project(Surface_mesh_analysis VERSION 0.1.0 LANGUAGES CXX)

# Header-only library in the style of a CGAL package, plus the `sma` command-line tool.
# Layout and conventions: see README.md and doc/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL warns when the build type is not Release; we choose ours deliberately.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

option(SMA_BUILD_TESTS "Build the Boost.Test suites and register them with CTest" ON)
option(SMA_BUILD_EXAMPLES "Build the examples (run as tests)" ON)
option(SMA_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SMA_BUILD_CLI "Build the sma command-line tool" ON)
option(SMA_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMA_UNITY_BUILD
  "Compile sma's commands and each test family as a few combined translation units: a full build does the shared template work once (scripts/test turns it on)"
  OFF)
option(SMA_PRECOMPILED_HEADERS
  "Compile CGAL's kernel, Surface_mesh and Eigen's sparse module once for all our units (scripts/test turns it on)"
  OFF)
option(SMA_BUILD_COMPILED_LIBRARY
  "Build CGAL::Surface_mesh_analysis_compiled (the mesh-independent kernels compiled once) and link our own targets with it"
  ON)

find_program(SMA_CCACHE ccache)
if(SMA_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SMA_CCACHE})
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Eigen 3.4 is required (Debian package libeigen3-dev)")
endif()
find_package(TBB QUIET)
include(CGAL_TBB_support)

include(GNUInstallDirs)

# ---------------------------------------------------------------- the library
add_library(Surface_mesh_analysis INTERFACE)
add_library(CGAL::Surface_mesh_analysis ALIAS Surface_mesh_analysis)
target_include_directories(Surface_mesh_analysis INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Surface_mesh_analysis INTERFACE cxx_std_17)
target_link_libraries(Surface_mesh_analysis INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Surface_mesh_analysis INTERFACE CGAL::TBB_support)
endif()

# ---------------------------------------------------------------- our own build settings
# Warnings are errors for our code; CGAL, Eigen and Boost come in as system includes
# (imported targets), so their warnings do not stop us.
add_library(sma_compile_flags INTERFACE)
target_compile_options(sma_compile_flags INTERFACE -Wall -Wextra -Werror)
if(SMA_SANITIZE)
  # -fno-sanitize=bool: CGAL 5.5's Heat_method_3 (compute_divergence) swaps an uninitialised bool
  # member, which UBSan reports inside CGAL; every other check stays on and fatal.
  target_compile_options(sma_compile_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize=bool -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  target_link_options(sma_compile_flags INTERFACE -fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------- the compiled companion library
# Optional: the library stays header-only for a user who links CGAL::Surface_mesh_analysis; one
# who links CGAL::Surface_mesh_analysis_compiled gets the definitions of internal/compiled/ from
# it instead of compiling them in every translation unit (doc/pages/developer.md).
if(SMA_BUILD_COMPILED_LIBRARY)
  add_library(Surface_mesh_analysis_compiled STATIC
    src/library/pl_reeb_graph.cpp
    src/library/read_triangle_soup.cpp
    src/library/sparse_solvers.cpp
    src/library/test_surface_soups.cpp
    src/library/zlib_stream.cpp)
  add_library(CGAL::Surface_mesh_analysis_compiled ALIAS Surface_mesh_analysis_compiled)
  set_target_properties(Surface_mesh_analysis_compiled PROPERTIES
    POSITION_INDEPENDENT_CODE ON EXPORT_NAME Surface_mesh_analysis_compiled)
  target_link_libraries(Surface_mesh_analysis_compiled PUBLIC Surface_mesh_analysis
    PRIVATE $<BUILD_INTERFACE:sma_compile_flags>)
  target_compile_definitions(Surface_mesh_analysis_compiled PUBLIC
    CGAL_SURFACE_MESH_ANALYSIS_COMPILED_LIBRARY)
endif()

include(cmake/install.cmake)

add_library(sma_build_settings INTERFACE)
target_link_libraries(sma_build_settings INTERFACE sma_compile_flags)
if(SMA_BUILD_COMPILED_LIBRARY)
  target_link_libraries(sma_build_settings INTERFACE CGAL::Surface_mesh_analysis_compiled)
else()
  target_link_libraries(sma_build_settings INTERFACE CGAL::Surface_mesh_analysis)
endif()

if(SMA_PRECOMPILED_HEADERS)
  include(cmake/precompiled_headers.cmake)
else()
  function(sma_use_precompiled_headers target)
  endfunction()
endif()

# Only what is built needs its dependency: the library itself needs none of these.
set(sma_boost_components)
if(SMA_BUILD_TESTS)
  list(APPEND sma_boost_components unit_test_framework)
endif()
if(SMA_BUILD_CLI)
  list(APPEND sma_boost_components program_options)
endif()
if(sma_boost_components)
  find_package(Boost 1.74 REQUIRED COMPONENTS ${sma_boost_components})
endif()
if(SMA_BUILD_TESTS OR SMA_BUILD_CLI)
  find_package(nlohmann_json 3 REQUIRED)
endif()

set(SMA_DATA_DIR "${PROJECT_SOURCE_DIR}/data" CACHE PATH "Folder holding CGAL's data set (meshes/...)")

if(SMA_BUILD_CLI)
  add_subdirectory(src/sma)
endif()
if(SMA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(SMA_BUILD_EXAMPLES)
  enable_testing()
  add_subdirectory(examples)
endif()
if(SMA_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
add_subdirectory(doc)

option(SMA_FUZZ "Build the libFuzzer targets of test/fuzz (clang only)" OFF)
if(SMA_FUZZ)
  add_subdirectory(test/fuzz)
endif()
