# Newmark's beta-gamma time integrator (thesis 6.2). newmark_scheme.hpp is shared with hht/
# and generalized_alpha/ (same velocity/acceleration update, different residual weights).
chord_add_plugin(chord_newmark SOURCES newmark_plugin.cpp)
