# Generalized-alpha time integrator (Chung & Hulbert 1993); shares newmark/newmark_scheme.hpp.
chord_add_plugin(chord_generalized_alpha SOURCES generalized_alpha_plugin.cpp)
