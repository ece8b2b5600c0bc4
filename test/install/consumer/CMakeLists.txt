# A downstream project that knows only the install tree of Surface_mesh_analysis.
cmake_minimum_required(VERSION 3.16)
project(sma_consumer CXX)
find_package(Surface_mesh_analysis REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::Surface_mesh_analysis)
