sma_add_test(disk_parameterization test_disk_parameterization.cpp FAMILY parameterization)
sma_add_test(patch_parameterization test_patch_parameterization.cpp FAMILY parameterization)
sma_add_test(sparse_solvers test_sparse_solvers.cpp FAMILY parameterization)
sma_add_test(cut_graph test_cut_graph.cpp FAMILY parameterization)
sma_add_test(reeb_meridians test_reeb_meridians.cpp FAMILY parameterization)
sma_add_test(polygonal_schema test_polygonal_schema.cpp FAMILY parameterization)
sma_add_test(schema_border test_schema_border.cpp FAMILY parameterization)
sma_add_test(cut_shortening test_cut_shortening.cpp FAMILY parameterization)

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
  # Any orientable surface: a genus-2 mesh and a closed genus-0 mesh are cut open along a cut graph.
  add_test(NAME param_cli_genus_2
    COMMAND sma param "${SMA_DATA_DIR}/meshes/eight.off" param_eight.obj --svg param_eight.svg
            --json param_eight.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_genus_2 PROPERTIES LABELS unit FIXTURES_SETUP param_eight
    PASS_REGULAR_EXPRESSION "\"cut\": \"loops\",[^}]*\"genus\": 2")
  # The layout colours the cut by the schema's identifications: one colour per glued label.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME param_cli_schema_colours
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema_svg.py param_eight.svg param_eight.json
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(param_cli_schema_colours PROPERTIES LABELS unit FIXTURES_REQUIRED param_eight)
  endif()
  # --border schema: each chart on its schema polygon; refused for a disk, which has no cut.
  add_test(NAME param_cli_schema_border
    COMMAND sma param "${SMA_DATA_DIR}/meshes/eight.off" param_eight_schema.obj --border schema
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_schema_border PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "\"schema_polygon\": true")
  add_test(NAME param_cli_schema_border_disk
    COMMAND sma param "${SMA_DATA_DIR}/meshes/mushroom.off" param_mushroom_schema.obj --border schema
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_schema_border_disk PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "--border schema maps the charts of a surface cut along a cut graph")
  add_test(NAME param_cli_closed_genus_0
    COMMAND sma param "${SMA_DATA_DIR}/meshes/cow.off" param_cow.obj --cut loops
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_closed_genus_0 PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "\"bijective\": true,[^{]*\"boundaries\": 0")
  # --field: the field of the Reeb meridians, with the options of sma cut; its geodesic source is
  # --field-source, beside param's own --source (the vertex of --link source).
  add_test(NAME param_cli_field
    COMMAND sma param "${SMA_DATA_DIR}/meshes/eight.off" param_eight_field.obj --cut reeb
            --field geodesic --field-source 5 --method exact --source 3 --stretch-branches 2
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_field PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "\"field\": \"geodesic\"[^}]*\"genus\": 2")
  add_test(NAME param_cli_field_source_range
    COMMAND sma param "${SMA_DATA_DIR}/meshes/eight.off" param_eight_bad_source.obj --cut reeb
            --field geodesic --field-source 999999 --source 3
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_field_source_range PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "--field-source 999999 is not a vertex index \\(0 to 314\\)")
  add_test(NAME param_cli_source_range
    COMMAND sma param "${SMA_DATA_DIR}/meshes/mech-holes-shark.off" param_shark_bad_source.obj --link source
            --source 999999
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_source_range PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "--source 999999 is not a vertex index \\(0 to 5245\\)")
  sma_add_cli_refusal(param_cli_field_needs_reeb MESSAGE "--field places the meridians of --cut reeb"
    COMMAND sma param "${SMA_DATA_DIR}/meshes/eight.off" param_eight_no_field.obj --field height)
  # --link dijkstra | straight with --cut reeb: the boundaries left by the meridians joined as a
  # patch's are; the JSON of each chart counts the straight links that fell back to Dijkstra.
  add_test(NAME param_cli_reeb_patch_links
    COMMAND sma param "${SMA_DATA_DIR}/meshes/eight.off" param_eight_dijkstra.obj --cut reeb --link dijkstra
            --lambda 0.5
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_reeb_patch_links PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "\"bijective\": true,[^}]*\"cut\": \"reeb\",[^}]*\"dijkstra_fallback_links\": 0")
  sma_add_cli_refusal(param_cli_patch_links_need_reeb
    MESSAGE "--link straight joins the boundaries left by the meridians of --cut reeb"
    COMMAND sma param "${SMA_DATA_DIR}/meshes/eight.off" param_eight_straight.obj --link straight)
  add_test(NAME param_cli_lambda_range
    COMMAND sma param "${SMA_DATA_DIR}/meshes/mech-holes-shark.off" param_shark_lambda.obj --link dijkstra
            --lambda 2
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_lambda_range PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "sma param: --lambda 2 is not in \\[0, 1\\]")
  add_test(NAME cut_cli_reeb_straight_links
    COMMAND sma cut "${SMA_DATA_DIR}/meshes/eight.off" --cut reeb --link straight
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cut_cli_reeb_straight_links PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "\"dijkstra_fallback_links\": 0,[^}]*\"meridians\": 2,[^}]*\"method\": \"reeb\"")
  add_test(NAME cut_cli_reeb
    COMMAND sma cut "${SMA_DATA_DIR}/meshes/eight.off" --cut reeb --link no-bifurcations
            --out cut_eight.obj --png cut_eight.png --json cut_eight.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cut_cli_reeb PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "\"meridians\": 2,[^}]*\"method\": \"reeb\"")
  # --shorten: the loops from one root, shortened, are no longer than without it.
  add_test(NAME cut_cli_shorten_plain
    COMMAND sma cut "${SMA_DATA_DIR}/meshes/eight.off" --roots 1 --json cut_eight_r1.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cut_cli_shorten_plain PROPERTIES LABELS unit FIXTURES_SETUP cut_shorten
    PASS_REGULAR_EXPRESSION "\"shortened_branches\": 0")
  add_test(NAME cut_cli_shorten
    COMMAND sma cut "${SMA_DATA_DIR}/meshes/eight.off" --roots 1 --shorten --json cut_eight_r1_short.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cut_cli_shorten PROPERTIES LABELS unit FIXTURES_SETUP cut_shorten
    PASS_REGULAR_EXPRESSION "\"genus\": 2,[^}]*\"shortened_branches\": [0-9]+")
  if(Python3_Interpreter_FOUND)
    add_test(NAME cut_cli_shorten_length
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_shortened_cut.py
              cut_eight_r1.json cut_eight_r1_short.json
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(cut_cli_shorten_length PROPERTIES LABELS unit FIXTURES_REQUIRED cut_shorten
      PASS_REGULAR_EXPRESSION ": ok")
  endif()
  add_test(NAME param_cli_shorten
    COMMAND sma param "${SMA_DATA_DIR}/meshes/eight.off" param_eight_short.obj --cut reeb --shorten
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(param_cli_shorten PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "\"bijective\": true")
endif()
