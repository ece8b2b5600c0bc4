sma_add_test(isocontours test_isocontours.cpp FAMILY fields)
sma_add_test(scalar_fields test_scalar_fields.cpp FAMILY fields)
sma_add_test(reeb_graph test_reeb_graph.cpp FAMILY fields)

# The command-line tool on a real mesh: the Reeb graph of eight.off has two cycles, by slicing
# and exactly; bad input gives one line on stderr (exit status 2, checked by test/cli for all commands).
if(TARGET sma)
  set(sma_eight "${SMA_DATA_DIR}/meshes/eight.off")
  add_test(NAME cli_reeb_er COMMAND sma reeb ${sma_eight} --field harmonic --levels 12
    --out ${CMAKE_CURRENT_BINARY_DIR}/eight_graph.obj --svg ${CMAKE_CURRENT_BINARY_DIR}/eight_graph.svg)
  set_tests_properties(cli_reeb_er PROPERTIES PASS_REGULAR_EXPRESSION "\"cycles\": 2," LABELS cli)
  add_test(NAME cli_reeb_pl COMMAND sma reeb ${sma_eight} --field height --direction 0.3,0.2,1 --graph pl)
  set_tests_properties(cli_reeb_pl PROPERTIES PASS_REGULAR_EXPRESSION "\"cycles\": 2," LABELS cli)
  add_test(NAME cli_contours COMMAND sma contours ${sma_eight} --field height --levels 8
    --out ${CMAKE_CURRENT_BINARY_DIR}/eight_contours.ply)
  set_tests_properties(cli_contours PROPERTIES PASS_REGULAR_EXPRESSION "\"moved_vertices\": 0" LABELS cli)
  add_test(NAME cli_field COMMAND sma field ${sma_eight} --kind geodesic --method exact --source 3
    --out ${CMAKE_CURRENT_BINARY_DIR}/eight_geodesic.ply)
  set_tests_properties(cli_field PROPERTIES PASS_REGULAR_EXPRESSION "\"min\": 0" LABELS cli)
  add_test(NAME cli_field_bad_kind COMMAND sma field ${sma_eight} --kind nope)
  add_test(NAME cli_field_bad_source COMMAND sma field ${sma_eight} --kind rings --source 999999)
  set_tests_properties(cli_field_bad_kind PROPERTIES PASS_REGULAR_EXPRESSION "sma field: unknown field 'nope'" LABELS cli)
  set_tests_properties(cli_field_bad_source PROPERTIES PASS_REGULAR_EXPRESSION "sma field: --source 999999 is not a vertex index" LABELS cli)
endif()
