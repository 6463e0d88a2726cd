# Generalized-alpha time integrator (Chung & Hulbert 1993): the scheme of the time_schemes library.
chord_plugin_objects(chord_generalized_alpha SOURCES src/generalized_alpha.cpp LIBRARIES chord_time_schemes)
chord_add_plugin(chord_generalized_alpha SOURCES src/generalized_alpha_plugin.cpp LIBRARIES chord_generalized_alpha_objects chord_time_schemes)
