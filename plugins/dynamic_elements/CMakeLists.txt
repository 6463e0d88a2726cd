# Non-structural dynamic elements (thesis 6.3): lumped_mass, dashpot, cubic_mass, rayleigh
# (Rayleigh constants of eq. 6.19 in rayleigh_constants.hpp); member axes and frame
# matrices are chord_beam's.
chord_plugin_objects(chord_dynamic_elements
  SOURCES src/dynamic_elements.cpp src/mass_matrices.cpp src/rayleigh_constants.cpp
  LIBRARIES chord_beam)
chord_add_plugin(chord_dynamic_elements SOURCES src/dynamic_elements_plugin.cpp
                 LIBRARIES chord_dynamic_elements_objects chord_beam)
chord_plugin_tests(chord_dynamic_elements SOURCES tests/test_dynamic_elements.cpp
  LIBRARIES chord_linear_elements_objects chord_materials_objects chord_sections_objects
            chord_time_schemes)
