# Tests of atlas.h (graph-based atlas, thesis Section 4.7.2) and of `sma atlas`.
sma_add_test(atlas test_atlas.cpp FAMILY shapes)

# The command line: CGAL's cow segmented by two methods, every output written; bad options and
# an output over the input refused with a message naming the option.
if(TARGET sma)
  add_test(NAME atlas_cli_reeb
    COMMAND sma atlas "${SMA_DATA_DIR}/meshes/cow.off" atlas_cow_reeb.obj --method reeb
            --svg atlas_cow_reeb.svg --json atlas_cow_reeb.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(atlas_cli_reeb PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "\"bijective\": true,[^]]*\"certified\": true")
  add_test(NAME atlas_cli_persistence
    COMMAND sma atlas "${SMA_DATA_DIR}/meshes/cow.off" atlas_cow_persistence.obj --method persistence
            --weights mean-value --png atlas_cow_persistence.png --json atlas_cow_persistence.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(atlas_cli_persistence PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "\"bijective\": true,[^]]*\"kind\": \"(cone|cylinder|body)\"")
  add_test(NAME atlas_cli_bad_method
    COMMAND sma atlas "${SMA_DATA_DIR}/meshes/cow.off" atlas_bad.obj --method bogus
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(atlas_cli_bad_method PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "--method bogus: expected one of adaptive, curvature, persistence, plumber, reeb")
  add_test(NAME atlas_cli_bad_extension
    COMMAND sma atlas "${SMA_DATA_DIR}/meshes/cow.off" atlas_bad.off --method reeb
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(atlas_cli_bad_extension PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "must end in .obj")
  add_test(NAME atlas_cli_radii_without_bubbles
    COMMAND sma atlas "${SMA_DATA_DIR}/meshes/cow.off" atlas_bad.obj --method reeb --radii 0.1,0.2
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(atlas_cli_radii_without_bubbles PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "--radii: only --method persistence and curvature")
endif()
