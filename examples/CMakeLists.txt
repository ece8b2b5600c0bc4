# Every example is built and run as a test (label: example).
function(sma_add_example name source)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE sma_build_settings)
  add_test(NAME example_${name} COMMAND example_${name} ${ARGN}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_${name} PROPERTIES
    ENVIRONMENT "CGAL_DATA_DIR=${SMA_DATA_DIR}" LABELS example)
endfunction()
add_subdirectory(topology)
add_subdirectory(render)
add_subdirectory(test_surfaces)
add_subdirectory(duality)
add_subdirectory(parameterization)
add_subdirectory(reeb)
add_subdirectory(bubbles)
add_subdirectory(plumber)
add_subdirectory(segmentation)
add_subdirectory(atlas)
