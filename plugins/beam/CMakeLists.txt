# chord_beam: static helper library shared by the beam element plugins (quartic,
# cubic_elastic, ...): 2D chord transformations (thesis 2.1.2), the elastic quartic (2.3)
# and cubic (Jennings 1968; 3.3) chord formulations, and a generic 2D chord element.
add_library(chord_beam STATIC
  src/beam_params.cpp
  src/chord2d.cpp
  src/cubic2d.cpp
  src/quartic2d.cpp)
target_sources(chord_beam PRIVATE src/chord3d.cpp src/quartic3d.cpp)  # 3D chord + quartic (issue 4)
target_include_directories(chord_beam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(chord_beam PUBLIC chord_sdk PRIVATE chord_warnings)
set_target_properties(chord_beam PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_sources(chord_beam PRIVATE src/beam_params3d.cpp src/cubic3d.cpp)  # 3D element parameters, 3D cubic (issue 4)
