# The `doc` target: Doxygen HTML of the public headers, README.md (the main page) and
# doc/pages/*.md, in <build>/doc/html. Warnings fail the build, so an undocumented public
# symbol or a broken reference fails it too; CTest checks this with the doc_build test.

set(SMA_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
set(SMA_DOC_INPUT "${PROJECT_SOURCE_DIR}/include/CGAL/Surface_mesh_analysis ${CMAKE_CURRENT_SOURCE_DIR}/pages")
set(SMA_DOC_MAINPAGE "")
if(EXISTS ${PROJECT_SOURCE_DIR}/README.md)
  set(SMA_DOC_MAINPAGE ${PROJECT_SOURCE_DIR}/README.md)
  string(APPEND SMA_DOC_INPUT " ${SMA_DOC_MAINPAGE}")
endif()
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  add_custom_target(doc
    # From an empty folder: a page that no longer exists must not survive from an earlier build.
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/html
    COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Doxygen: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
    VERBATIM)
else()
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E echo
            "doc: doxygen was not found (Debian package: doxygen); the documentation cannot be built"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()

if(SMA_BUILD_TESTS)
  add_test(NAME doc_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target doc)
  set_tests_properties(doc_build PROPERTIES LABELS doc FIXTURES_SETUP doc_html)
  # The built pages: every image, link and anchor resolves, and every page loads in headless
  # Chromium with all its pictures (the browser part is skipped without Chromium).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND AND DOXYGEN_FOUND)
    add_test(NAME doc_html COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/doc/check_doc_html.py
      ${CMAKE_CURRENT_BINARY_DIR}/html)
    set_tests_properties(doc_html PROPERTIES LABELS "doc;browser" FIXTURES_REQUIRED doc_html TIMEOUT 600)
  endif()
endif()
