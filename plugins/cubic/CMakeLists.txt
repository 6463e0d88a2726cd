# cubic: the elasto-plastic cubic beam-column (thesis 3.3) and quartic_spread (3.4.2), 2D
# and 3D. The element math is in headers (include/chord_cubic/; chord_beam's
# BeamElement2d/3d do the chord transformations): the objects library is an INTERFACE
# library until it has sources.
chord_plugin_objects(chord_cubic LIBRARIES chord_beam)
chord_add_plugin(chord_cubic SOURCES src/cubic_plugin.cpp LIBRARIES chord_cubic_objects chord_beam)
chord_plugin_tests(chord_cubic
  SOURCES tests/test_cubic_plastic.cpp tests/test_spread_element.cpp tests/test_spread_element3d.cpp
  LIBRARIES chord_materials_objects chord_sections_objects chord_test_support)

# One end-to-end run through `chord` (test_pushover_run.cpp: the vs_opensees pushover with
# the yield-front splitting against a fine uniform pattern).
if(CHORD_BUILD_TESTS)
  add_executable(chord_cubic_run_tests tests/test_pushover_run.cpp)
  target_link_libraries(chord_cubic_run_tests PRIVATE chord_warnings GTest::gtest_main)
  target_include_directories(chord_cubic_run_tests PRIVATE
                             "${PROJECT_SOURCE_DIR}/tests/integration")  # run_chord.hpp
  target_compile_definitions(chord_cubic_run_tests PRIVATE
    CHORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CHORD_EXECUTABLE="$<TARGET_FILE:chord>"
    CHORD_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
  set_target_properties(chord_cubic_run_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                         "${PROJECT_BINARY_DIR}/tests/bin")
  add_dependencies(chord_cubic_run_tests chord chord_cubic chord_sections chord_materials)
  gtest_discover_tests(chord_cubic_run_tests DISCOVERY_TIMEOUT 60)
endif()
