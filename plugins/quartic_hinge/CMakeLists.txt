# quartic_hinge: the plastic-hinge quartic beam-column (thesis 3.2), 2D and 3D.
chord_plugin_objects(chord_quartic_hinge SOURCES src/hinge_suppression.cpp LIBRARIES chord_beam)
chord_add_plugin(chord_quartic_hinge SOURCES src/quartic_hinge_plugin.cpp
                 LIBRARIES chord_quartic_hinge_objects chord_beam)
chord_plugin_tests(chord_quartic_hinge
  SOURCES tests/test_hinge_subdivision.cpp tests/test_quartic_hinge.cpp
  LIBRARIES chord_test_support)
