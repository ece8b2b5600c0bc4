# Tests of skeleton_deformation.h (thesis Section 5.1) and of `sma deform`.
sma_add_test(deformation test_deformation.cpp FAMILY applications)

# The command line (the JSON report's keys are in alphabetical order): the cow's leg (the patch of
# its lowest vertex, 901, in the Reeb segmentation of the height) turned and written; a generated tube given back unchanged without an edit, and
# refused as self-intersecting when a short range is bent into a loop; bad patches and options
# refused with a message naming the option.
if(TARGET sma)
  set(cow "${SMA_DATA_DIR}/meshes/cow.off")
  add_test(NAME deform_cli_tube_setup COMMAND sma generate cylinder --out deform_tube.off
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_tube_setup PROPERTIES LABELS "unit;cli" FIXTURES_SETUP deform_tube)
  add_test(NAME deform_cli_cow_leg
    COMMAND sma deform ${cow} deform_cow_leg.off --segment reeb --direction 0,1,0 --patch-at 901 --nodes 12
            --range 0:6 --rotate 25 --axis 0,0,1 --json deform_cow_leg.json --png deform_cow_leg.png
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_cow_leg PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "\"exact\": {[^}]*\"self_intersects\": false.*\"kind\": \"cone\".*\"written\": true")
  add_test(NAME deform_cli_identity
    COMMAND sma deform deform_tube.off deform_identity.off
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_identity PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED deform_tube
    PASS_REGULAR_EXPRESSION "\"kind\": \"cylinder\".*\"moved_vertices\": 0,")
  add_test(NAME deform_cli_loop_refused
    COMMAND sma deform deform_tube.off deform_loop.off --nodes 40 --range 10:20 --bend 360 --axis 1,0,0
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_loop_refused PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED deform_tube
    PASS_REGULAR_EXPRESSION "the deformed mesh self-intersects \\([0-9]+ new pairs of intersecting faces\\); no file written")
  add_test(NAME deform_cli_loop_wrote_nothing COMMAND ${CMAKE_COMMAND} -E cat deform_loop.off
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_loop_wrote_nothing PROPERTIES LABELS "unit;cli" WILL_FAIL TRUE
    DEPENDS deform_cli_loop_refused)
  add_test(NAME deform_cli_closed_mesh
    COMMAND sma deform ${cow} deform_bad.off --rotate 10
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_closed_mesh PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "genus 0 and 0 boundaries \\(a closed surface\\)")
  add_test(NAME deform_cli_missing_patch
    COMMAND sma deform ${cow} deform_bad.off --segment reeb --direction 0,1,0
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_missing_patch PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "--patch or --patch-at: needed with --segment reeb; the segmentation has [0-9]+ patches; cones: ")
  add_test(NAME deform_cli_bad_scale
    COMMAND sma deform deform_tube.off deform_bad.off --scale nan
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_bad_scale PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED deform_tube
    PASS_REGULAR_EXPRESSION "--scale: expected a finite positive factor")
  add_test(NAME deform_cli_bad_range
    COMMAND sma deform deform_tube.off deform_bad.off --nodes 8 --range 2:9 --rotate 5
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_bad_range PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED deform_tube
    PASS_REGULAR_EXPRESSION "--range 2:9: expected A:B, two node indices with 0 <= A <= B <= 7 \\(--nodes 8\\)")
endif()
