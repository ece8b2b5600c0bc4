sma_add_test(parameterization test_disk_parameterization.cpp test_patch_parameterization.cpp)
sma_add_test(sparse_solvers test_sparse_solvers.cpp)

# The command line: a disk, a patch with four boundaries, and a torus that must be refused.
if(TARGET sma)
  add_test(NAME param_cli_disk
    COMMAND sma param "${SMA_DATA_DIR}/meshes/mushroom.off" param_mushroom.obj --weights mean-value
            --border square --svg param_mushroom.svg --json param_mushroom.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_disk PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "\"bijective\": true")
  add_test(NAME param_cli_patch
    COMMAND sma param "${SMA_DATA_DIR}/meshes/mech-holes-shark.off" param_shark.obj
            --link no-bifurcations --svg param_shark.svg
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_patch PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "\"links\": 3")
  add_test(NAME param_cli_wrong_topology
    COMMAND sma param "${SMA_DATA_DIR}/meshes/knot1.off" param_knot.obj
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_wrong_topology PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "wrong_topology|genus 1 and 0 boundaries: use global_parameterization")
endif()
