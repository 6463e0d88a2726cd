# Unit tests of the concrete_steel laws (linked from the plugin's object library) and one
# end-to-end run through `chord` (test_cantilever_run.cpp, with cantilever_moment_cycles.yaml).
file(GLOB CONCRETE_STEEL_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(chord_concrete_steel_tests ${CONCRETE_STEEL_TESTS})
target_link_libraries(chord_concrete_steel_tests PRIVATE chord_concrete_steel_laws chord_warnings
                      GTest::gtest_main)
target_include_directories(chord_concrete_steel_tests PRIVATE
                           "${PROJECT_SOURCE_DIR}/tests/integration")  # run_chord.hpp
target_compile_definitions(chord_concrete_steel_tests PRIVATE
  CHORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHORD_EXECUTABLE="$<TARGET_FILE:chord>"
  CHORD_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
  CONCRETE_STEEL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(chord_concrete_steel_tests chord chord_concrete_steel chord_cubic chord_sections
                 chord_materials)
gtest_discover_tests(chord_concrete_steel_tests DISCOVERY_TIMEOUT 60)
