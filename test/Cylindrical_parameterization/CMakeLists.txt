# One test executable from every test_*.cpp here (CGAL and Eigen compile slowly:
# one link, one precompiled header), its tests registered one by one with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB cylindrical_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(cylindrical_tests ${cylindrical_test_sources})
# OpenImageIO: the EXR writer, and an independent reader of every image the tests write.
target_link_libraries(cylindrical_tests PRIVATE cylindrical_tool_support cylindrical_image_io GTest::gtest GTest::gtest_main)
target_precompile_headers(cylindrical_tests PRIVATE test_precompiled.h)
target_compile_definitions(cylindrical_tests PRIVATE
  CYLINDRICAL_TOOL_PATH="$<TARGET_FILE:cylindrical_parameterization>")
add_dependencies(cylindrical_tests cylindrical_parameterization)
gtest_discover_tests(cylindrical_tests DISCOVERY_TIMEOUT 120
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
