# Tests of skeleton_deformation.h (thesis Section 5.1) and of `sma deform`.
sma_add_test(deformation test_deformation.cpp FAMILY applications)
sma_add_test(body_split test_body_split.cpp FAMILY applications)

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
  # Bodies: a generated sphere with 4 holes split into 4 cylinders, sub-patch 1 turned; without
  # --sub the command lists the sub-patches; --sub out of range, and on a cylinder, refused. The
  # cow's body patch 7 of the Reeb segmentation (4 boundaries: 4 cylinders), its smallest limb
  # sub-patch turned (the picture of doc/pages/deformation.md).
  add_test(NAME deform_cli_body_setup COMMAND sma generate sphere-holes --holes 4 --out deform_body.off
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_body_setup PROPERTIES LABELS "unit;cli" FIXTURES_SETUP deform_body)
  add_test(NAME deform_cli_body_sub
    COMMAND sma deform deform_body.off deform_body_out.off --sub 1 --nodes 8 --range 4:7 --rotate 10
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_body_sub PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED deform_body
    PASS_REGULAR_EXPRESSION "\"kind\": \"cylinder\".*\"sub\": 1,.*\"sub_patches\": 4.*\"written\": true")
  add_test(NAME deform_cli_body_needs_sub
    COMMAND sma deform deform_body.off deform_bad.off --rotate 10
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_body_needs_sub PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED deform_body
    PASS_REGULAR_EXPRESSION "--sub: needed: IN is a body \\(4 boundaries\\), split by nearest boundary into 4 sub-patches; cones: none; cylinders: 0, 1, 2, 3; small bodies: none; choose one with --sub K")
  add_test(NAME deform_cli_body_sub_out_of_range
    COMMAND sma deform deform_body.off deform_bad.off --sub 4 --rotate 10
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_body_sub_out_of_range PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED deform_body
    PASS_REGULAR_EXPRESSION "--sub 4: IN is a body \\(4 boundaries\\), split by nearest boundary into 4 sub-patches")
  add_test(NAME deform_cli_sub_not_body
    COMMAND sma deform deform_tube.off deform_bad.off --sub 0 --rotate 10
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_sub_not_body PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED deform_tube
    PASS_REGULAR_EXPRESSION "--sub: only for a body patch \\(three or more boundaries\\); IN is a cylinder")
  add_test(NAME deform_cli_cow_body_limb
    COMMAND sma deform ${cow} deform_cow_body.off --segment reeb --direction 0,1,0 --patch 7 --sub 2 --nodes 10
            --range 0:4 --rotate 10 --axis 0,0,1 --json deform_cow_body.json --png deform_cow_body.png
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_cli_cow_body_limb PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "\"exact\": {[^}]*\"self_intersects\": false.*\"kind\": \"cylinder\".*\"sub\": 2,.*\"written\": true")
endif()
