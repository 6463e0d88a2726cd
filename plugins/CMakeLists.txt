# Every folder here with a CMakeLists.txt is a built-in plugin library, or a library shared
# by several plugins: beam/ (chord_beam, installed: chord::beam) and time_schemes/ (the
# Newmark family of newmark, hht and generalized_alpha). Built-ins are plugins like any
# user's. Each folder is laid out alike (cmake/ChordBuiltinPlugins.cmake): include/, src/,
# tests/, its code an object library that the plugin and its tests link.
include(${PROJECT_SOURCE_DIR}/cmake/ChordBuiltinPlugins.cmake)
set(CHORD_SHARED_PLUGIN_LIBRARIES beam time_schemes)
foreach(dir IN LISTS CHORD_SHARED_PLUGIN_LIBRARIES)
  add_subdirectory(${dir})
endforeach()
file(GLOB CHORD_PLUGIN_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT CHORD_PLUGIN_DIRS)
foreach(dir IN LISTS CHORD_PLUGIN_DIRS)
  get_filename_component(leaf "${dir}" NAME)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt"
     AND NOT leaf IN_LIST CHORD_SHARED_PLUGIN_LIBRARIES)
    add_subdirectory("${dir}")
  endif()
endforeach()
