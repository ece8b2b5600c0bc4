sma_add_example(mesh_report mesh_report.cpp "${SMA_DATA_DIR}/meshes/eight.off" 2)
# The same program on a mesh with boundaries.
add_test(NAME example_mesh_report_shark
  COMMAND example_mesh_report "${SMA_DATA_DIR}/meshes/mech-holes-shark.off" 0)
set_tests_properties(example_mesh_report_shark PROPERTIES LABELS example)
# The README's example: eight.off has genus 2 and no boundary.
sma_add_example(readme readme_example.cpp "${SMA_DATA_DIR}/meshes/eight.off")
set_tests_properties(example_readme PROPERTIES PASS_REGULAR_EXPRESSION "^2 0\n$")
