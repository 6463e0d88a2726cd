# chord_add_plugin(<name> SOURCES <files...> [LIBRARIES <targets...>])
# Builds a run-time plugin library (a MODULE) against the chord plugin SDK (chord::sdk). In the chord build
# it lands in the built-in plugin folder; out of tree (find_package(chord)) it stays in the
# caller's build folder, to be named in a run file's `plugins:` or in CHORD_PLUGIN_PATH.
function(chord_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET chord_sdk)
    target_link_libraries(${name} PRIVATE chord_sdk chord_warnings chord_shared_linking
                          ${ARG_LIBRARIES})
    # Installed in <prefix>/lib/chord/plugins: libchord_beam.so is two folders up; so it is
    # in the build tree too (no build RPATH: it ends with an empty entry, the current folder).
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CHORD_PLUGIN_OUTPUT_DIR}"
                                             INSTALL_RPATH "$ORIGIN/../.."
                                             BUILD_WITH_INSTALL_RPATH ON)
    install(TARGETS ${name} LIBRARY DESTINATION "${CHORD_PLUGIN_SUBDIR}")
  else()
    target_link_libraries(${name} PRIVATE chord::sdk ${ARG_LIBRARIES})
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                                           VISIBILITY_INLINES_HIDDEN ON)
endfunction()
