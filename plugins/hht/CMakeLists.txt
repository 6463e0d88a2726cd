# HHT-alpha time integrator (Hilber, Hughes & Taylor 1977); shares newmark/newmark_scheme.hpp.
chord_add_plugin(chord_hht SOURCES hht_plugin.cpp)
