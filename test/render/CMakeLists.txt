sma_add_test(png test_png.cpp FAMILY basics)
# zlib, when present, is a second and independent inflater for the PNG test.
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_link_libraries(test_basics PRIVATE ZLIB::ZLIB)
  target_compile_definitions(test_basics PRIVATE SMA_TEST_HAVE_ZLIB)
endif()

sma_add_test(render_mesh test_render_mesh.cpp FAMILY basics)
