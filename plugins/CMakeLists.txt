# Every folder here with a CMakeLists.txt is a built-in plugin library (or a helper library
# shared by several plugins, e.g. beam/). Built-ins are plugins like any user's.
add_subdirectory(beam)
file(GLOB CHORD_PLUGIN_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT CHORD_PLUGIN_DIRS)
foreach(dir IN LISTS CHORD_PLUGIN_DIRS)
  get_filename_component(leaf "${dir}" NAME)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt" AND NOT leaf STREQUAL "beam")
    add_subdirectory("${dir}")
  endif()
endforeach()
