# chord_beam (chord::beam): the shared beam code, a SHARED library installed with its
# headers (include/chord_beam/) and exported in the chord CMake package, so that plugins
# built out of tree can define beam elements from BeamElement2d/3d and their own laws
# (docs/plugin-guide.md). It holds the 2D and 3D chord transformations (thesis 2.1.2,
# 2.2.2), the elastic quartic (2.3) and cubic (Jennings 1968; 3.3) chord laws, the chord
# elements BeamElement2d/3d, the fully plastic interaction surfaces (3.2), the beam
# parameters (sections, orientation: the one local-axes rule, imperfections), the factory
# helpers of the beam plugins, and the linear (small-displacement) frame matrices.
add_library(chord_beam SHARED
  src/beam_factory.cpp
  src/beam_params.cpp
  src/beam_params3d.cpp
  src/chord2d.cpp
  src/chord3d.cpp
  src/cubic2d.cpp
  src/cubic3d.cpp
  src/member_axes.cpp
  src/member_load_set.cpp
  src/member_loads2d.cpp
  src/member_loads3d.cpp
  src/orientation.cpp
  src/geometric_refinement.cpp
  src/quartic2d.cpp
  src/quartic2d_geometric.cpp
  src/quartic3d.cpp
  src/quartic3d_geometric.cpp
  src/quartic_axial_integral.cpp)
add_library(chord::beam ALIAS chord_beam)
# Each vector width of its loop must do the same IEEE operations: no fused multiply-adds
# (GCC contracts a·b + c by default where the target has them, as AVX-512 does).
set_source_files_properties(src/quartic_axial_integral.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=off)
target_include_directories(chord_beam PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(chord_beam PUBLIC chord_sdk PRIVATE chord_warnings chord_shared_linking)
set_target_properties(chord_beam PROPERTIES OUTPUT_NAME chord_beam EXPORT_NAME beam
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  INSTALL_RPATH "$ORIGIN")
install(TARGETS chord_beam EXPORT chordTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/chord_beam DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

chord_plugin_tests(chord_beam
  SOURCES tests/test_beam_element3d.cpp tests/test_chord2d.cpp tests/test_chord3d.cpp
          tests/test_cubic2d.cpp tests/test_interaction_surface.cpp tests/test_local_axes.cpp
          tests/test_member_loads.cpp tests/test_quartic2d.cpp tests/test_quartic2d_subdivision.cpp
          tests/test_quartic3d.cpp tests/test_quartic3d_geometric.cpp
  LIBRARIES chord_beam)
