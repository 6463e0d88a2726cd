# cubic: the elasto-plastic cubic beam-column (thesis 3.3), 2D and 3D. The element math is
# header-only (cubic_plastic.hpp; chord_beam's BeamElement2d/3d do the chord transformations) so the unit tests compile it directly.
chord_add_plugin(chord_cubic SOURCES cubic_plugin.cpp LIBRARIES chord_beam)
