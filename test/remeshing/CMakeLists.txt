# Tests of remeshing.h (regular and adaptive remeshing, thesis Section 5.2) and of `sma remesh`.
sma_add_test(remeshing test_remeshing.cpp FAMILY applications)

# The command line: CGAL's mushroom (a disk) regularly, eight.off (genus 2, closed) adaptively, both
# written and reported watertight; cow.off (closed, genus 0) and mushroom.off with --atlas through
# an atlas; bad options refused with a message naming the option.
if(TARGET sma)
  add_test(NAME remesh_cli_regular
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/mushroom.off" remesh_mushroom.off --regular 3
            --json remesh_mushroom.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_regular PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "\"flipped_domain_triangles\": 0,.*\"mode\": \"regular\".*\"watertight\": true")
  add_test(NAME remesh_cli_adaptive
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/eight.off" remesh_eight.obj --adaptive 0.01
            --json remesh_eight.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_adaptive PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "\"converged\": true,.*\"border_edges\": 0,.*\"genus\": 2,.*\"watertight\": true")
  add_test(NAME remesh_cli_both_modes
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/mushroom.off" remesh_bad.off --regular 2 --adaptive 0.1
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_both_modes PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "exactly one of --regular R and --adaptive EPS")
  add_test(NAME remesh_cli_level_out_of_range
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/mushroom.off" remesh_bad.off --regular 13
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_level_out_of_range PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "--regular 13 is out of range: it must be from 1 to 12")
  add_test(NAME remesh_cli_budget
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/mushroom.off" remesh_bad.off --regular 10 --max-faces 1000
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_budget PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "--regular 10: .*more than the budget of 1000.*--max-faces")
  add_test(NAME remesh_cli_bad_epsilon
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/mushroom.off" remesh_bad.off --adaptive -0.5
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_bad_epsilon PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "--adaptive -0.5: the error bound must be a positive distance")
  add_test(NAME remesh_cli_nan_epsilon
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/mushroom.off" remesh_bad.off --adaptive nan
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_nan_epsilon PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "--adaptive: 'nan' is not a finite decimal number")
endif()
if(TARGET sma)
  # a closed surface of genus 0 (cow.off): remeshed through the atlas of its segmentation, closed,
  # genus 0, watertight
  add_test(NAME remesh_cli_closed_genus_0
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/cow.off" remesh_cow.off --regular 2 --json remesh_cow.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_closed_genus_0 PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "\"chart_kind\": \"atlas\".*\"genus\": 0,.*\"border_edges\": 0,.*\"genus\": 0,.*\"watertight\": true")
  # --atlas on a mesh with a boundary: the charts of its segmentation, their borders shared
  add_test(NAME remesh_cli_atlas
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/mushroom.off" remesh_mushroom_atlas.off --adaptive 0.01 --atlas
            --json remesh_mushroom_atlas.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_atlas PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "\"border_samples\": [1-9][0-9]*,.*\"chart_kind\": \"atlas\",.*\"watertight\": true")
  add_test(NAME remesh_cli_method_without_atlas
    COMMAND sma remesh "${SMA_DATA_DIR}/meshes/mushroom.off" remesh_bad.off --regular 2 --method plumber
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(remesh_cli_method_without_atlas PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "--method chooses how the charts of --atlas are made: add --atlas")
endif()
