# A downstream project that knows only the install tree of Surface_mesh_analysis.
cmake_minimum_required(VERSION 3.16)
project(sma_consumer CXX)
find_package(Surface_mesh_analysis REQUIRED)
# Header-only, and with the compiled companion library when the package has it.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::Surface_mesh_analysis)
if(TARGET CGAL::Surface_mesh_analysis_compiled)
  add_executable(consumer_compiled main.cpp)
  target_link_libraries(consumer_compiled PRIVATE CGAL::Surface_mesh_analysis_compiled)
endif()
