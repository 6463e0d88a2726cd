# End-to-end tests: run the `chord` executable on run files the way a user would and check
# exit codes, messages and numbers in the result files.
file(GLOB CHORD_INTEGRATION_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(chord_integration_tests ${CHORD_INTEGRATION_TESTS})
target_link_libraries(chord_integration_tests PRIVATE chord_warnings Eigen3::Eigen GTest::gtest_main)
target_compile_definitions(chord_integration_tests PRIVATE
  CHORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHORD_EXECUTABLE="$<TARGET_FILE:chord>"
  CHORD_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
add_dependencies(chord_integration_tests chord)
gtest_discover_tests(chord_integration_tests DISCOVERY_TIMEOUT 60)
