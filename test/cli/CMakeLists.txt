# Runs the sma executable as a user would and checks its exit status, stdout and stderr.
if(TARGET sma)
  sma_add_test(cli test_cli.cpp)
  target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE SMA_EXECUTABLE="$<TARGET_FILE:sma>")
endif()
