# Installs the headers and a CMake package config, so that a downstream project does
#   find_package(Surface_mesh_analysis REQUIRED)
#   target_link_libraries(app PRIVATE CGAL::Surface_mesh_analysis)            # header-only
#   target_link_libraries(app PRIVATE CGAL::Surface_mesh_analysis_compiled)   # or precompiled
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Surface_mesh_analysis EXPORT Surface_mesh_analysisTargets)
if(TARGET Surface_mesh_analysis_compiled)
  install(TARGETS Surface_mesh_analysis_compiled EXPORT Surface_mesh_analysisTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
install(EXPORT Surface_mesh_analysisTargets
  NAMESPACE CGAL::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_analysis)

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/Surface_mesh_analysisConfig.cmake.in
  ${PROJECT_BINARY_DIR}/Surface_mesh_analysisConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_analysis)
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/Surface_mesh_analysisConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES
  ${PROJECT_BINARY_DIR}/Surface_mesh_analysisConfig.cmake
  ${PROJECT_BINARY_DIR}/Surface_mesh_analysisConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_analysis)
