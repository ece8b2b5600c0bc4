sma_add_test(bubbles test_bubbles.cpp FAMILY shapes)
sma_add_test(bubbles_polyhedron test_bubbles_polyhedron.cpp FAMILY shapes)
sma_add_test(bubbles_descriptors test_bubbles_descriptors.cpp FAMILY shapes)

# The command-line tool: labels and a query on a small real mesh; bad input gives exit status 2.
if(TARGET sma)
  set(sma_pig "${SMA_DATA_DIR}/meshes/pig.off")
  add_test(NAME cli_bubbles COMMAND sma bubbles ${sma_pig} --auto 4 --scale 1
    --out ${CMAKE_CURRENT_BINARY_DIR}/pig_labels.ply)
  set_tests_properties(cli_bubbles PROPERTIES PASS_REGULAR_EXPRESSION "\"vertices\": 468" LABELS cli)
  add_test(NAME cli_query COMMAND sma query ${sma_pig} "OR [*,(T M),*]" --auto 3
    --out ${CMAKE_CURRENT_BINARY_DIR}/pig_query.ply)
  set_tests_properties(cli_query PROPERTIES PASS_REGULAR_EXPRESSION "\"matched\": [1-9]" LABELS cli)
  add_test(NAME cli_bubbles_bad_scale COMMAND sma bubbles ${sma_pig} --auto 3 --scale 3)
  set_tests_properties(cli_bubbles_bad_scale PROPERTIES
    PASS_REGULAR_EXPRESSION "--scale 3 is out of range \\(3 radii\\)" LABELS cli)
  add_test(NAME cli_query_bad COMMAND sma query ${sma_pig} "AND [*,X]" --auto 2)
  set_tests_properties(cli_query_bad PROPERTIES PASS_REGULAR_EXPRESSION "unknown label 'X'" LABELS cli)
  add_test(NAME cli_bubbles_bad_radii COMMAND sma bubbles ${sma_pig} --radii 0.2,0.1)
  set_tests_properties(cli_bubbles_bad_radii PROPERTIES PASS_REGULAR_EXPRESSION "strictly increasing" LABELS cli)
endif()
