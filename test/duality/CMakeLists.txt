sma_add_test(duality test_duality.cpp FAMILY duality)
sma_add_test(duality_exact test_duality_exact.cpp FAMILY duality)

# The dual of cow.off (polygons up to strongly non-planar ones) is read back by every command:
# its polygons are triangulated (the CDT, then hole filling, then a fan), genus 0 kept.
if(TARGET sma)
  add_test(NAME cli_dual_cow COMMAND sma dual "${SMA_DATA_DIR}/meshes/cow.off" cow_dual.off
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_dual_cow PROPERTIES LABELS cli FIXTURES_SETUP cow_dual)
  add_test(NAME cli_info_of_dual COMMAND sma info cow_dual.off
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_info_of_dual PROPERTIES LABELS cli FIXTURES_REQUIRED cow_dual
    PASS_REGULAR_EXPRESSION "\"genus\": 0,")
endif()
