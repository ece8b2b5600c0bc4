# Tests of segmentation.h: invariants computed independently from the face sets, known answers
# of the Reeb method, the 0-genus stop criterion, bad input.
sma_add_test(segmentation test_segmentation.cpp FAMILY shapes)

# The command-line tool: a Reeb segmentation of eight.off (genus 2: χ = −2 = cones − Σ (b − 2),
# at least one body), a persistence segmentation, bad input (one line, exit status 2).
if(TARGET sma)
  set(sma_eight "${SMA_DATA_DIR}/meshes/eight.off")
  add_test(NAME cli_segment_reeb COMMAND sma segment ${sma_eight} --field height --direction 1,0.2,0.1
    --out ${CMAKE_CURRENT_BINARY_DIR}/eight_segments.ply --png ${CMAKE_CURRENT_BINARY_DIR}/eight_segments.png)
  set_tests_properties(cli_segment_reeb PROPERTIES PASS_REGULAR_EXPRESSION "\"bodies\": [1-9]" LABELS cli)
  add_test(NAME cli_segment_persistence COMMAND sma segment ${sma_eight} --method persistence --auto 3
    --json ${CMAKE_CURRENT_BINARY_DIR}/eight_persistence.json)
  set_tests_properties(cli_segment_persistence PROPERTIES PASS_REGULAR_EXPRESSION "\"patches\": [1-9]" LABELS cli)
  add_test(NAME cli_segment_plumber COMMAND sma segment "${SMA_DATA_DIR}/meshes/cow.off" --method plumber
    --fractions 0.02,0.04,0.06,0.08,0.1,0.12 --json ${CMAKE_CURRENT_BINARY_DIR}/cow_plumber.json)
  set_tests_properties(cli_segment_plumber PROPERTIES PASS_REGULAR_EXPRESSION "\"patches\": [1-9]" LABELS cli)
  add_test(NAME cli_segment_bad_method COMMAND sma segment ${sma_eight} --method nope)
  set_tests_properties(cli_segment_bad_method PROPERTIES
    PASS_REGULAR_EXPRESSION "sma segment: --method 'nope' is none of" LABELS cli)
  add_test(NAME cli_segment_no_radii COMMAND sma segment ${sma_eight} --method curvature)
  set_tests_properties(cli_segment_no_radii PROPERTIES
    PASS_REGULAR_EXPRESSION "exactly one of --radii, --auto N, --fractions" LABELS cli)
  add_test(NAME cli_segment_bad_radii COMMAND sma segment ${sma_eight} --method persistence --radii 0.2,0.1)
  set_tests_properties(cli_segment_bad_radii PROPERTIES PASS_REGULAR_EXPRESSION "strictly increasing" LABELS cli)
endif()
if(TARGET sma)
  add_test(NAME cli_segment_adaptive COMMAND sma segment ${SMA_DATA_DIR}/meshes/eight.off --method adaptive
    --field height --criterion L2 --adaptive-threshold 1.2 --max-refinements 2)
  set_tests_properties(cli_segment_adaptive PROPERTIES PASS_REGULAR_EXPRESSION "\"refinements\": [1-9]" LABELS cli)
  add_test(NAME cli_segment_bad_criterion COMMAND sma segment ${SMA_DATA_DIR}/meshes/eight.off --method adaptive
    --criterion nope)
  set_tests_properties(cli_segment_bad_criterion PROPERTIES PASS_REGULAR_EXPRESSION "--criterion 'nope' is none of" LABELS cli)
endif()
