# Cross-sections: elastic resultants and the steel shapes (thesis fig. 3.11, section types 1-3).
chord_add_plugin(chord_sections SOURCES sections_plugin.cpp)
