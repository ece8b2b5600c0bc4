# Tests of shape_graph.h: known answers on hand-made segmentations of generated surfaces.
sma_add_test(shape_graph test_shape_graph.cpp FAMILY shapes)

# The command-line tool: sma field --gradient (known answer on a generated disk); sma plumber on a
# sphere (no tubular feature at any scale: one body, no arc) and its bad inputs (exit 2, one line).
if(TARGET sma)
  set(sg_dir ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME cli_plumber_sphere_setup COMMAND sma generate sphere -n 6 --out ${sg_dir}/plumber_sphere.off)
  set_tests_properties(cli_plumber_sphere_setup PROPERTIES FIXTURES_SETUP plumber_sphere LABELS cli)
  add_test(NAME cli_plumber_sphere COMMAND sma plumber ${sg_dir}/plumber_sphere.off --auto 4
    --out ${sg_dir}/plumber_sphere.ply --json ${sg_dir}/plumber_sphere.json --dot ${sg_dir}/plumber_sphere.dot
    --png ${sg_dir}/plumber_sphere.png --width 64 --height 48)
  set_tests_properties(cli_plumber_sphere PROPERTIES FIXTURES_REQUIRED plumber_sphere LABELS cli
    PASS_REGULAR_EXPRESSION "\"arcs\": 0,.*\"bodies\": 1,.*\"caps\": 0,.*\"tubes\": 0")
  add_test(NAME cli_plumber_bad_radii COMMAND sma plumber ${sg_dir}/plumber_sphere.off --radii 0.2,0.1
    --dot ${sg_dir}/bad.dot)
  set_tests_properties(cli_plumber_bad_radii PROPERTIES FIXTURES_REQUIRED plumber_sphere LABELS cli
    PASS_REGULAR_EXPRESSION "strictly increasing")
  add_test(NAME cli_plumber_no_output COMMAND sma plumber ${sg_dir}/plumber_sphere.off --auto 3)
  set_tests_properties(cli_plumber_no_output PROPERTIES FIXTURES_REQUIRED plumber_sphere LABELS cli
    PASS_REGULAR_EXPRESSION "give at least one of --out, --json, --dot, --png")
  add_test(NAME cli_plumber_two_radii_kinds COMMAND sma plumber ${sg_dir}/plumber_sphere.off --auto 3
    --radii 0.1,0.2 --dot ${sg_dir}/bad.dot)
  set_tests_properties(cli_plumber_two_radii_kinds PROPERTIES FIXTURES_REQUIRED plumber_sphere LABELS cli
    PASS_REGULAR_EXPRESSION "give exactly one of --radii, --auto N, --fractions")
  add_test(NAME cli_plumber_bad_extension COMMAND sma plumber ${sg_dir}/plumber_sphere.off --auto 3
    --json ${sg_dir}/graph.txt)
  set_tests_properties(cli_plumber_bad_extension PROPERTIES FIXTURES_REQUIRED plumber_sphere LABELS cli
    PASS_REGULAR_EXPRESSION "must end in .json")
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME cli_field_gradient COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_gradient.py
             $<TARGET_FILE:sma> ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(cli_field_gradient PROPERTIES PASS_REGULAR_EXPRESSION "gradient ok: 96 faces" LABELS cli)
    add_test(NAME cli_plumber_sphere_outputs
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_plumber_outputs.py ${sg_dir})
    set_tests_properties(cli_plumber_sphere PROPERTIES FIXTURES_SETUP plumber_outputs)
    set_tests_properties(cli_plumber_sphere_outputs PROPERTIES
      FIXTURES_REQUIRED "plumber_sphere;plumber_outputs" PASS_REGULAR_EXPRESSION "plumber outputs ok" LABELS cli)
  endif()
endif()

# On real Plumber segmentations of generated bodies with tubes (depends on plumber.h).
sma_add_test(shape_graph_plumber test_shape_graph_plumber.cpp FAMILY shapes)
