# quartic: the elastic quartic beam-column with imperfections (thesis 2.3), 2D and 3D.
chord_add_plugin(chord_quartic SOURCES src/quartic_plugin.cpp LIBRARIES chord_beam)
