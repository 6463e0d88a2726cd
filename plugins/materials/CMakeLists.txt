# Uniaxial material laws (thesis chapter 4): elastic, bilinear (4.2.1), multisurface (4.2.2).
chord_plugin_objects(chord_materials
  SOURCES src/bilinear_material.cpp src/cyclic_loop_tips.cpp src/elastic_material.cpp
          src/multisurface_material.cpp
  LIBRARIES chord_beam)  # chord_beam/section_shape.hpp: the yield stress the plastic elements ask
chord_add_plugin(chord_materials SOURCES src/materials_plugin.cpp LIBRARIES chord_materials_objects)
chord_plugin_tests(chord_materials SOURCES tests/test_steel_materials.cpp)
