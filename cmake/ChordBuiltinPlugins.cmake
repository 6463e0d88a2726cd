# Helpers for the built-in plugins of plugins/ (not installed: out-of-tree plugins use
# chord_add_plugin() of ChordPlugin.cmake). Every plugin folder is laid out alike:
#   include/chord_<plugin>/  headers, public to the plugin's own tests
#   src/                     the code; src/<plugin>_plugin.cpp holds only CHORD_PLUGIN()
#   tests/                   its unit tests (GoogleTest), registered with ctest
# The code is an OBJECT library, <target>_objects, that both the plugin MODULE and the
# test executable link: the tests compile nothing of the plugin again and need no
# relative includes into plugins/.

# chord_plugin_objects(<target> SOURCES <src/...> [LIBRARIES <targets...>])
# The OBJECT library <target>_objects of plugin <target> (e.g. chord_materials), its
# include/ folder public, compiled as the plugin is (hidden visibility, the warnings).
# LIBRARIES: what the code links besides the plugin SDK (e.g. chord_beam). Without SOURCES
# (a plugin whose code is all in headers) it is an INTERFACE library of include/.
function(chord_plugin_objects target)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    # All of the plugin's code is still in its headers: an INTERFACE library of include/.
    add_library(${target}_objects INTERFACE)
    target_include_directories(${target}_objects INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
    target_link_libraries(${target}_objects INTERFACE chord_sdk ${ARG_LIBRARIES})
    return()
  endif()
  add_library(${target}_objects OBJECT ${ARG_SOURCES})
  target_include_directories(${target}_objects PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
  target_link_libraries(${target}_objects PUBLIC chord_sdk ${ARG_LIBRARIES} PRIVATE chord_warnings)
  set_target_properties(${target}_objects PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                     VISIBILITY_INLINES_HIDDEN ON)
endfunction()

# chord_plugin_tests(<target> SOURCES <tests/...> [LIBRARIES <targets...>])
# The unit-test executable <target>_tests: the tests, <target>_objects, LIBRARIES (e.g.
# the object libraries of the plugins whose materials or sections a test uses) and
# gtest_main; every test case is registered with ctest under its GoogleTest name.
function(chord_plugin_tests target)
  if(NOT CHORD_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${target}_tests ${ARG_SOURCES})
  set(objects)
  if(TARGET ${target}_objects)
    set(objects ${target}_objects)
  endif()
  target_link_libraries(${target}_tests PRIVATE ${objects} ${ARG_LIBRARIES} chord_warnings
                                                GTest::gtest_main)
  target_compile_definitions(${target}_tests PRIVATE
    CHORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CHORD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${target}_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                   "${PROJECT_BINARY_DIR}/tests/bin")
  gtest_discover_tests(${target}_tests DISCOVERY_TIMEOUT 60)
endfunction()
