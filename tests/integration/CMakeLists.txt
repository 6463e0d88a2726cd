# End-to-end tests: run the `chord` executable on run files the way a user would and check
# exit codes, messages and numbers in the result files.
file(GLOB CHORD_INTEGRATION_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(chord_integration_tests ${CHORD_INTEGRATION_TESTS})
# zlib inflates the PNG plots in test_plots.cpp (Debian zlib1g-dev).
find_package(ZLIB REQUIRED)
target_link_libraries(chord_integration_tests PRIVATE chord_warnings Eigen3::Eigen ZLIB::ZLIB
                      GTest::gtest_main)
target_compile_definitions(chord_integration_tests PRIVATE
  CHORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHORD_EXECUTABLE="$<TARGET_FILE:chord>"
  CHORD_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
add_dependencies(chord_integration_tests chord)
if(MPI_CXX_FOUND)
  target_compile_definitions(chord_integration_tests PRIVATE CHORD_TEST_HAVE_MPI)
endif()
gtest_discover_tests(chord_integration_tests DISCOVERY_TIMEOUT 60)

# Faulty plugins for the loader's error paths (not installed, not in the built-in folder).
foreach(kind 1 2 3 4)
  add_library(chord_bad_plugin_${kind} MODULE bad_plugins.cpp)
  target_link_libraries(chord_bad_plugin_${kind} PRIVATE chord_sdk)
  target_compile_definitions(chord_bad_plugin_${kind} PRIVATE BAD_PLUGIN_KIND=${kind})
  set_target_properties(chord_bad_plugin_${kind} PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                        "${CMAKE_CURRENT_BINARY_DIR}/bad_plugins" CXX_VISIBILITY_PRESET hidden)
  add_dependencies(chord_integration_tests chord_bad_plugin_${kind})
endforeach()
target_compile_definitions(chord_integration_tests PRIVATE
  CHORD_BAD_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/bad_plugins")

# A user's plugin in two versions, for the plugin index (test_plugin_index.cpp).
foreach(version 1 2)
  add_library(chord_index_plugin_${version} MODULE index_plugins.cpp)
  target_link_libraries(chord_index_plugin_${version} PRIVATE chord_sdk)
  target_compile_definitions(chord_index_plugin_${version} PRIVATE INDEX_PLUGIN_VERSION=${version})
  set_target_properties(chord_index_plugin_${version} PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                        "${CMAKE_CURRENT_BINARY_DIR}/index_plugins" CXX_VISIBILITY_PRESET hidden)
  add_dependencies(chord_integration_tests chord_index_plugin_${version})
endforeach()
target_compile_definitions(chord_integration_tests PRIVATE
  CHORD_INDEX_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/index_plugins")

# Integrators swapped by name in a run file on the INSTALLED chord (no rebuild).
add_test(NAME integration.integrator_swap_installed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integrator_swap_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/integrator_swap_work ${PROJECT_SOURCE_DIR})
