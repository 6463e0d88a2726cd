# Uniaxial material laws (thesis chapter 4).
chord_add_plugin(chord_materials SOURCES materials_plugin.cpp)
