# Cross-sections: elastic resultants and the steel shapes (thesis fig. 3.11, section types 1-3).
# Its code is still all in headers (include/chord_sections/): the objects library is an
# INTERFACE library until it has sources.
chord_plugin_objects(chord_sections)
chord_add_plugin(chord_sections SOURCES src/sections_plugin.cpp LIBRARIES chord_sections_objects)
chord_plugin_tests(chord_sections SOURCES tests/test_sections.cpp LIBRARIES chord_materials_objects)
