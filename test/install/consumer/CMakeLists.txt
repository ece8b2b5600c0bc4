# A downstream project that knows only the install tree of Surface_mesh_analysis.
cmake_minimum_required(VERSION 3.16)
project(sma_consumer CXX)
find_package(Surface_mesh_analysis REQUIRED)
# The package silences CGAL's build-type warning only while it finds its dependencies.
if(DEFINED CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE)
  message(FATAL_ERROR "find_package(Surface_mesh_analysis) left CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE set in the consumer's scope")
endif()
# Header-only, and with the compiled companion library when the package has it.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::Surface_mesh_analysis)
if(TARGET CGAL::Surface_mesh_analysis_compiled)
  add_executable(consumer_compiled main.cpp)
  target_link_libraries(consumer_compiled PRIVATE CGAL::Surface_mesh_analysis_compiled)
endif()
