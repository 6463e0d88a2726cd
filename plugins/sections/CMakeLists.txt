# Cross-sections: elastic resultants, the steel shapes of the thesis (fig. 3.11, section
# types 1-3) and box, channel, tee, angle; fibre and reinforced-concrete sections (issue 22).
# Its code is still all in headers (include/chord_sections/): the objects library is an
# INTERFACE library until it has sources.
chord_plugin_objects(chord_sections LIBRARIES chord_beam)  # section_shape.hpp, the outline
chord_add_plugin(chord_sections SOURCES src/sections_plugin.cpp LIBRARIES chord_sections_objects)
# The shapes', fibre and RC sections' tests: resultants, plastic resultants through
# chord_beam's interaction surface, moment-curvature through the cubic element's section
# (with the concrete and Menegotto-Pinto laws).
chord_plugin_tests(chord_sections
  SOURCES tests/test_sections.cpp tests/test_steel_shapes.cpp tests/test_fibre_sections.cpp
          tests/test_rc_moment_curvature.cpp
  LIBRARIES chord_materials_objects chord_cubic_objects chord_concrete_steel_laws chord_beam)
target_compile_definitions(chord_sections_tests PRIVATE CHORD_HAVE_CONCRETE_STEEL)
