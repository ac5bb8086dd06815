# The reference and user manual: `cmake --build build --target doc` (Doxygen). The
# build fails on any Doxygen warning, so the documentation stays complete.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Reference manual in ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
    VERBATIM)
  if(CYLINDRICAL_BUILD_TESTS)
    # CI builds the manual too: any Doxygen warning fails this test.
    add_test(NAME documentation_builds_without_warnings
             COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target doc)
  endif()
else()
  message(STATUS "Doxygen not found: no doc target")
endif()
