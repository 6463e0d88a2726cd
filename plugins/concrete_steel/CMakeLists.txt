# concrete_steel: materials for reinforced-concrete and steel fibre sections (issue 22):
# `concrete` (Kent-Scott-Park envelope, Yassin 1994 cycles), `confined_concrete` (Mander et
# al. 1988) and `menegotto_pinto` (Giuffre-Menegotto-Pinto steel, Filippou et al. 1983).
# The laws are an OBJECT library linked by the plugin module and by the unit tests.
add_library(chord_concrete_steel_laws OBJECT
  src/concrete_envelopes.cpp
  src/mander_confinement.cpp
  src/yassin_concrete.cpp
  src/menegotto_pinto.cpp
  src/concrete_params.cpp
  src/menegotto_pinto_params.cpp)
target_include_directories(chord_concrete_steel_laws PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(chord_concrete_steel_laws PUBLIC chord_sdk chord_beam PRIVATE chord_warnings)
set_target_properties(chord_concrete_steel_laws PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                           VISIBILITY_INLINES_HIDDEN ON)
chord_add_plugin(chord_concrete_steel SOURCES src/concrete_steel_plugin.cpp
                 LIBRARIES chord_concrete_steel_laws)
# The unit tests (tests/) are added by tests/CMakeLists.txt, after GoogleTest is found.
# The stress-strain curves of docs/materials.md (tools/material_curves draws them); not installed.
add_executable(chord_material_curves tools/material_curves.cpp)
target_link_libraries(chord_material_curves PRIVATE chord_concrete_steel_laws chord_warnings)
