# GoogleTest is found by the top-level CMakeLists.txt (the plugins' tests need it first).

# Test support shared by the plugins' unit tests (plugins/*/tests): a fake
# RefinementContext for the subdividing elements (<chord_test/fake_refinement_context.hpp>)
# and an element's trials from its initial configuration (<chord_test/element_trials.hpp>).
add_library(chord_test_support INTERFACE)
target_include_directories(chord_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(chord_test_support INTERFACE chord_sdk)

# Unit tests of the kernel itself: one executable of all tests/unit/*.cpp. The plugins'
# unit tests are in each plugin's tests/ folder (plugins/CMakeLists.txt). The frontal solver
# is checked against the sparse solver plugin: its object library is linked.
file(GLOB CHORD_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(chord_unit_tests ${CHORD_UNIT_TESTS})
target_link_libraries(chord_unit_tests PRIVATE chord_app chord_solvers_objects chord_warnings
                                               GTest::gtest_main)
target_compile_definitions(chord_unit_tests PRIVATE
  CHORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CHORD_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(chord_unit_tests DISCOVERY_TIMEOUT 60)

# Plugin unit tests: every plugins/<name>/tests/CMakeLists.txt, built here once GoogleTest is found.
file(GLOB CHORD_PLUGIN_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/plugins/*/tests")
foreach(dir IN LISTS CHORD_PLUGIN_TEST_DIRS)
  if(EXISTS "${dir}/CMakeLists.txt")
    get_filename_component(plugin_dir "${dir}" DIRECTORY)
    get_filename_component(plugin "${plugin_dir}" NAME)
    add_subdirectory("${dir}" "${CMAKE_CURRENT_BINARY_DIR}/plugins/${plugin}")
  endif()
endforeach()

# The Python module's pytest tests (when the module is built).
add_subdirectory(python)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt")
  add_subdirectory(integration)
endif()

# The out-of-tree plugin proof (tests/plugin_sdk): install, build the user plugins against
# the installed package (a truss from the SDK alone, a beam element from chord::beam), run
# them.
add_test(NAME plugin_sdk.out_of_tree_plugin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plugin_sdk/run_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/plugin_sdk_work)
# An out-of-tree element whose parameter is a list of registered materials (nested objects).
add_test(NAME plugin_sdk.nested_materials
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plugin_nested/run_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/plugin_nested_work)

# The layout rules of plugins/ and tests/ (tools/check-plugin-layout): no relative includes
# across plugin folders or into plugins/, plugins link only the SDK, chord_beam and their
# own libraries.
add_test(NAME layout.plugin_includes_and_links
         COMMAND ${PROJECT_SOURCE_DIR}/tools/check-plugin-layout ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
# The kernel's layering: SDK <- core <- app (no yaml-cpp or MPI in the core), on the sources
# and on the built libraries.
add_test(NAME layout.kernel_layering
         COMMAND ${PROJECT_SOURCE_DIR}/tools/check-layering ${PROJECT_BINARY_DIR})

# Fuzz targets: replayed over a seed corpus in ctest; libFuzzer executables with CHORD_FUZZ=ON.
add_subdirectory(fuzz)
