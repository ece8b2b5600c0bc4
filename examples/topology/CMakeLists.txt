sma_add_example(mesh_report mesh_report.cpp "${SMA_DATA_DIR}/meshes/eight.off" 2)
# The same program on a mesh with boundaries.
add_test(NAME example_mesh_report_shark
  COMMAND example_mesh_report "${SMA_DATA_DIR}/meshes/mech-holes-shark.off" 0)
set_tests_properties(example_mesh_report_shark PROPERTIES LABELS example)
# The README's example, compiled as the README writes it: its C++ block is extracted at configure
# time (a change of README.md reconfigures) and run beside CGAL's eight.off (genus 2, no boundary).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
file(READ ${PROJECT_SOURCE_DIR}/README.md readme)
if(NOT readme MATCHES "```cpp\n([^`]*)```")
  message(FATAL_ERROR "README.md has no ```cpp block: the README example test needs one")
endif()
set(readme_code "${CMAKE_MATCH_1}")
set(readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
set(written "")
if(EXISTS ${readme_example})
  file(READ ${readme_example} written)
endif()
if(NOT written STREQUAL readme_code) # rewritten only when changed: no rebuild otherwise
  file(WRITE ${readme_example} "${readme_code}")
endif()
sma_add_example(readme ${readme_example})
set_tests_properties(example_readme PROPERTIES PASS_REGULAR_EXPRESSION "^2 0\n$"
  WORKING_DIRECTORY ${SMA_DATA_DIR}/meshes)
