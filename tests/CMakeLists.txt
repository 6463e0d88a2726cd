find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one executable of all tests/unit/*.cpp, linked to the kernel and the beam
# helper library (plugin internals are tested directly, end-to-end runs through `chord`).
file(GLOB CHORD_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(chord_unit_tests ${CHORD_UNIT_TESTS})
# The sparse solver plugin's source is tested directly, against the frontal solver.
target_sources(chord_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}/plugins/solvers/sparse_solver.cpp")
target_link_libraries(chord_unit_tests PRIVATE chord_app chord_beam chord_joint_curve chord_warnings GTest::gtest_main)
target_compile_definitions(chord_unit_tests PRIVATE
  CHORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CHORD_BINARY_DIR="${PROJECT_BINARY_DIR}")
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)  # found by plugins/solvers
  target_include_directories(chord_unit_tests SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(chord_unit_tests PRIVATE ${CHOLMOD_LIBRARY})
  target_compile_definitions(chord_unit_tests PRIVATE CHORD_HAVE_CHOLMOD)
endif()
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

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt")
  add_subdirectory(integration)
endif()

# The out-of-tree plugin proof (tests/plugin_sdk): install, build a user plugin, run it.
add_test(NAME plugin_sdk.out_of_tree_plugin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plugin_sdk/run_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/plugin_sdk_work)
# An out-of-tree element whose parameter is a list of registered materials (nested objects).
add_test(NAME plugin_sdk.nested_materials
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plugin_nested/run_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/plugin_nested_work)

# Fuzz targets: replayed over a seed corpus in ctest; libFuzzer executables with CHORD_FUZZ=ON.
add_subdirectory(fuzz)
