# Tests of the 2.5D analysis (domain_field.h, thesis Section 5.3) and of `sma domain-field`.
sma_add_test(domain_field test_domain_field.cpp FAMILY applications)

# The command line: a genus-2 CGAL mesh and a disk, the report parsed and checked (counts on the
# domain = on the surface, Morse relation, the picture); a constant field refused with exit 2 and
# no file written (the height along z on a flat disk).
find_package(Python3 COMPONENTS Interpreter)
if(TARGET sma AND Python3_Interpreter_FOUND)
  set(checker ${CMAKE_CURRENT_SOURCE_DIR}/check_domain_field_cli.py)
  add_test(NAME domain_field_cli_eight
    COMMAND ${Python3_EXECUTABLE} ${checker} $<TARGET_FILE:sma> "${SMA_DATA_DIR}/meshes/eight.off" harmonic 2
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME domain_field_cli_mushroom
    COMMAND ${Python3_EXECUTABLE} ${checker} $<TARGET_FILE:sma> "${SMA_DATA_DIR}/meshes/mushroom.off" geodesic 0
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME domain_field_cli_flat_disk
    COMMAND sma generate disk --out domain_field_flat_disk.off
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(domain_field_cli_flat_disk PROPERTIES FIXTURES_SETUP domain_field_flat_disk)
  add_test(NAME domain_field_cli_constant_refused
    COMMAND ${Python3_EXECUTABLE} ${checker} $<TARGET_FILE:sma> domain_field_flat_disk.off height 0 refusal
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(domain_field_cli_constant_refused PROPERTIES FIXTURES_REQUIRED domain_field_flat_disk)
  set_tests_properties(domain_field_cli_eight domain_field_cli_mushroom domain_field_cli_flat_disk
    domain_field_cli_constant_refused PROPERTIES LABELS "unit;cli")
  add_test(NAME domain_field_cli_help COMMAND sma domain-field --help)
  set_tests_properties(domain_field_cli_help PROPERTIES LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "Morse relation.*--levels.*--svg.*--json.*--field")
endif()
