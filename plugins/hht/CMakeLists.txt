# HHT-alpha time integrator (Hilber, Hughes & Taylor 1977): the scheme of the time_schemes library.
chord_plugin_objects(chord_hht SOURCES src/hht.cpp LIBRARIES chord_time_schemes)
chord_add_plugin(chord_hht SOURCES src/hht_plugin.cpp LIBRARIES chord_hht_objects chord_time_schemes)
