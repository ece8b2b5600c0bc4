# One Boost.Test executable per capability, registered with CTest.
# Tests find CGAL's data set through CGAL_DATA_DIR (set below), as CGAL::data_file_path() does.

add_library(sma_test_settings INTERFACE)
target_link_libraries(sma_test_settings INTERFACE sma_build_settings Boost::unit_test_framework)
# No absolute path is compiled in (CGAL_DATA_DIR comes from the environment, see
# common/data_dir.h), so that ccache recognises the same sources in another clone.
target_compile_definitions(sma_test_settings INTERFACE BOOST_TEST_DYN_LINK)
target_include_directories(sma_test_settings INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)

if(SMA_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized misfires inside CGAL's filtered predicates (Epic_converter's
  # std::make_pair(Segment_2(), false)) once they are inlined at -O1 with the sanitizers. The
  # Release build keeps the warning as an error.
  target_compile_options(sma_test_settings INTERFACE -Wno-maybe-uninitialized)
endif()

# sma_add_test(NAME source...) builds test_NAME and registers it.
function(sma_add_test name)
  add_executable(test_${name} ${ARGN})
  target_link_libraries(test_${name} PRIVATE sma_test_settings)
  add_test(NAME ${name} COMMAND test_${name} --log_level=test_suite --report_level=short)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "CGAL_DATA_DIR=${SMA_DATA_DIR}"
    LABELS unit)
endfunction()

add_subdirectory(topology)
add_subdirectory(cli)
add_subdirectory(install)
add_subdirectory(render)
add_subdirectory(parameterization)
add_subdirectory(duality)
add_subdirectory(test_surfaces)
add_subdirectory(reeb)
add_subdirectory(bubbles)
add_subdirectory(progress)
add_subdirectory(plumber)
add_subdirectory(shape_graph)
add_subdirectory(segmentation)
add_subdirectory(atlas)
add_subdirectory(geometry_image)
add_subdirectory(deformation)
add_subdirectory(remeshing)
