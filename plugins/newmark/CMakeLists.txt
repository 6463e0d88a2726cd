# Newmark's beta-gamma time integrator (thesis 6.2): the scheme of the time_schemes library.
chord_plugin_objects(chord_newmark SOURCES src/newmark.cpp LIBRARIES chord_time_schemes)
chord_add_plugin(chord_newmark SOURCES src/newmark_plugin.cpp LIBRARIES chord_newmark_objects chord_time_schemes)
