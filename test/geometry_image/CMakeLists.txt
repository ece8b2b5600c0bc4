sma_add_test(geometry_image test_geometry_image.cpp FAMILY applications)

# The command line: a genus-2 mesh resampled (the disk domain) with every output; a bad size.
if(TARGET sma)
  add_test(NAME cli_geometry_image
    COMMAND sma geometry-image "${SMA_DATA_DIR}/meshes/eight.off" --size 32 --out gim_eight.png
            --normals nim_eight.png --mesh gim_eight.off --json gim_eight.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_geometry_image PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "\"bijective\": true,.*\"domain\": \"disk\"")
  add_test(NAME cli_geometry_image_bad_size
    COMMAND sma geometry-image "${SMA_DATA_DIR}/meshes/eight.off" --size 1 --out gim_bad.png)
  set_tests_properties(cli_geometry_image_bad_size PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "size.*2 to 4096|must be in \\[2, 4096\\]|out of range")
endif()
