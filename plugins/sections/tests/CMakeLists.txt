# Unit tests of the sections plugin: the steel shapes, the fibre and reinforced-concrete
# sections (header-only, compiled directly), their plastic resultants through chord_beam's
# interaction surface, and section moment-curvature through the cubic element's Gauss section.
file(GLOB SECTIONS_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(chord_sections_tests ${SECTIONS_TESTS})
# The SDK only (chord_kernel before issue 19's split): the tests read their YAML with
# flow_yaml.hpp, not the application's reader.
if(TARGET chord_sdk)
  target_link_libraries(chord_sections_tests PRIVATE chord_sdk)
else()
  target_link_libraries(chord_sections_tests PRIVATE chord_kernel)
endif()
target_link_libraries(chord_sections_tests PRIVATE chord_beam chord_warnings GTest::gtest_main)
# Plugin headers by folder: "sections/...", "cubic/...", "materials/...".
target_include_directories(chord_sections_tests PRIVATE "${PROJECT_SOURCE_DIR}/plugins")
if(TARGET chord_concrete_steel_laws)
  target_link_libraries(chord_sections_tests PRIVATE chord_concrete_steel_laws)
  target_compile_definitions(chord_sections_tests PRIVATE CHORD_HAVE_CONCRETE_STEEL)
endif()
gtest_discover_tests(chord_sections_tests DISCOVERY_TIMEOUT 60)
