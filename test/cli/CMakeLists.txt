# Runs the sma executable as a user would and checks its exit status, stdout and stderr.
if(TARGET sma)
  sma_add_test(cli test_cli.cpp)
  target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
  # The tests find sma through the environment: a path compiled in would differ between clones.
  set_property(TEST cli APPEND PROPERTY ENVIRONMENT "SMA_EXECUTABLE=$<TARGET_FILE:sma>")
endif()
