# Linear elements: elastic_beam (small-displacement Euler-Bernoulli frame member) and spring.
chord_add_plugin(chord_linear_elements SOURCES linear_elements_plugin.cpp)
