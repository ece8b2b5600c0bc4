sma_add_test(png test_png.cpp FAMILY basics)
# zlib, when present, is a second and independent inflater for the PNG test.
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_link_libraries(test_basics PRIVATE ZLIB::ZLIB)
  target_compile_definitions(test_basics PRIVATE SMA_TEST_HAVE_ZLIB)
endif()

sma_add_test(render_mesh test_render_mesh.cpp FAMILY basics)
sma_add_test(legend test_legend.cpp FAMILY basics)
sma_add_test(svg_layout test_svg_layout.cpp FAMILY basics)

# The pictures of the command line carry their legends and colour scales (SVG parsed as XML).
if(TARGET sma)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME render_cli_annotations
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_annotations.py $<TARGET_FILE:sma>
              "${SMA_DATA_DIR}/meshes" ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(render_cli_annotations PROPERTIES LABELS "unit;cli"
      PASS_REGULAR_EXPRESSION "check_cli_annotations: ok")
  endif()
endif()
