# Linear elements: elastic_beam (small-displacement Euler-Bernoulli frame member) and
# spring; the frame matrices and local axes are chord_beam's (beam_matrices.hpp,
# member_axes.hpp).
chord_plugin_objects(chord_linear_elements SOURCES src/linear_elements.cpp LIBRARIES chord_beam)
chord_add_plugin(chord_linear_elements SOURCES src/linear_elements_plugin.cpp
                 LIBRARIES chord_linear_elements_objects chord_beam)
chord_plugin_tests(chord_linear_elements SOURCES tests/test_linear_elements.cpp
                   LIBRARIES chord_materials_objects chord_sections_objects)
