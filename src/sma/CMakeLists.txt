add_executable(sma main.cpp info.cpp generate.cpp render.cpp dual.cpp reconstruct.cpp smooth.cpp param.cpp cut.cpp field.cpp contours.cpp reeb.cpp bubbles.cpp analyze.cpp plumber.cpp segment.cpp atlas.cpp geometry_image.cpp deform.cpp remesh.cpp domain_field.cpp)
target_link_libraries(sma PRIVATE sma_build_settings Boost::program_options nlohmann_json::nlohmann_json)
sma_use_precompiled_headers(sma)
if(SMA_UNITY_BUILD)
  # Commands that instantiate the same algorithms for sma::Mesh share a translation unit.
  set_target_properties(sma PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set_source_files_properties(segment.cpp atlas.cpp plumber.cpp analyze.cpp
    PROPERTIES UNITY_GROUP segmentation)
  set_source_files_properties(param.cpp cut.cpp geometry_image.cpp remesh.cpp deform.cpp domain_field.cpp
    PROPERTIES UNITY_GROUP parameterization)
  set_source_files_properties(field.cpp contours.cpp reeb.cpp bubbles.cpp PROPERTIES UNITY_GROUP fields)
  set_source_files_properties(main.cpp info.cpp generate.cpp render.cpp dual.cpp reconstruct.cpp
    smooth.cpp PROPERTIES UNITY_GROUP basics)
endif()
install(TARGETS sma RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
