# Non-structural dynamic elements (thesis 6.3): lumped_mass, dashpot, cubic_mass, rayleigh.
# rayleigh_constants.hpp: header-only helper for the Rayleigh constants of eq. 6.19.
chord_add_plugin(chord_dynamic_elements SOURCES dynamic_elements_plugin.cpp)
