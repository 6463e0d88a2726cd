# cubic: the elasto-plastic cubic beam-column (thesis 3.3) and quartic_spread (3.4.2), 2D
# and 3D. The element math is in headers (include/chord_cubic/; chord_beam's
# BeamElement2d/3d do the chord transformations): the objects library is an INTERFACE
# library until it has sources.
chord_plugin_objects(chord_cubic LIBRARIES chord_beam)
chord_add_plugin(chord_cubic SOURCES src/cubic_plugin.cpp LIBRARIES chord_cubic_objects chord_beam)
chord_plugin_tests(chord_cubic
  SOURCES tests/test_cubic_plastic.cpp tests/test_spread_element.cpp tests/test_spread_element3d.cpp
  LIBRARIES chord_materials_objects chord_sections_objects chord_test_support)
