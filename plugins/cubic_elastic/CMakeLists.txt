# cubic_elastic: the elastic cubic beam-column (Jennings 1968), 2D and 3D.
chord_add_plugin(chord_cubic_elastic SOURCES src/cubic_elastic_plugin.cpp LIBRARIES chord_beam)
