add_executable(sma main.cpp info.cpp generate.cpp render.cpp dual.cpp reconstruct.cpp smooth.cpp param.cpp cut.cpp field.cpp contours.cpp reeb.cpp bubbles.cpp analyze.cpp plumber.cpp segment.cpp atlas.cpp geometry_image.cpp deform.cpp remesh.cpp)
target_link_libraries(sma PRIVATE sma_build_settings Boost::program_options nlohmann_json::nlohmann_json)
install(TARGETS sma RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
