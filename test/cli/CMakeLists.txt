# Runs the sma executable as a user would and checks its exit status, stdout and stderr.
if(TARGET sma)
  # The two slowest groups of cases (labels in test_cli.cpp) run as tests of their own, so that
  # ctest -j runs them beside the rest.
  sma_add_test(cli test_cli.cpp ARGS --run_test=!@bad_input_matrix --run_test=!@write_failures)
  target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
  foreach(group bad_input_matrix write_failures)
    add_test(NAME cli_${group} COMMAND test_cli --run_test=@${group} --log_level=test_suite
      --report_level=short)
    set_tests_properties(cli_${group} PROPERTIES LABELS unit
      ENVIRONMENT "CGAL_DATA_DIR=${SMA_DATA_DIR}")
  endforeach()
  # Each in a folder of its own: their cases write files of the same names.
  foreach(test cli cli_bad_input_matrix cli_write_failures)
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${test}_run)
    set_tests_properties(${test} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${test}_run)
  endforeach()
  # The tests find sma through the environment: a path compiled in would differ between clones.
  set_property(TEST cli cli_bad_input_matrix cli_write_failures APPEND PROPERTY ENVIRONMENT
    "SMA_EXECUTABLE=$<TARGET_FILE:sma>")

  # sma analyze: report.json and index.html checked against computations of the Python script
  # (topology from the OFF file, radii, exact UV orientations, PNG decoding); the browser test
  # opens the page in headless Chromium and is skipped (77) when Chromium is not installed.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    set(check_analyze ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_analyze_report.py)
    add_test(NAME cli_analyze_generated COMMAND ${check_analyze} generated $<TARGET_FILE:sma>)
    add_test(NAME cli_analyze_elephant
             COMMAND ${check_analyze} run $<TARGET_FILE:sma> ${SMA_DATA_DIR}/meshes/elephant.off)
    add_test(NAME cli_analyze_bad_input COMMAND ${check_analyze} bad-input $<TARGET_FILE:sma>)
    set_tests_properties(cli_analyze_generated cli_analyze_elephant cli_analyze_bad_input
                         PROPERTIES LABELS cli TIMEOUT 120)
    add_test(NAME cli_analyze_browser
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_check.py $<TARGET_FILE:sma>
                     ${SMA_DATA_DIR}/meshes/elephant.off)
    set_tests_properties(cli_analyze_browser PROPERTIES LABELS "cli;browser" SKIP_RETURN_CODE 77 TIMEOUT 180)
  endif()
endif()
