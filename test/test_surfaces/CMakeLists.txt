sma_add_test(test_surfaces test_test_surfaces.cpp FAMILY basics)

# sma generate genus-holes: the file it writes has the asked genus and boundaries.
if(TARGET sma)
  add_test(NAME cli_generate_genus_holes COMMAND sma generate genus-holes --genus 2 --holes 3
    --out genus2_holes3.off WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_generate_genus_holes PROPERTIES LABELS cli FIXTURES_SETUP genus_holes)
  add_test(NAME cli_info_genus_holes COMMAND sma info genus2_holes3.off
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_info_genus_holes PROPERTIES LABELS cli FIXTURES_REQUIRED genus_holes
    PASS_REGULAR_EXPRESSION "\"boundaries\": 3,[^}]*\"genus\": 2,")
endif()
