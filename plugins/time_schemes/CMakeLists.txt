# chord_time_schemes: the Newmark family of implicit one-step schemes (Newmark's β–γ of
# thesis 6.2, HHT-α, generalized-α) that the newmark, hht and generalized_alpha plugins
# register with their own parameters. A static library (position-independent, hidden
# visibility like the plugins) linked into the three plugin libraries.
add_library(chord_time_schemes STATIC src/newmark_scheme.cpp)
target_include_directories(chord_time_schemes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(chord_time_schemes PUBLIC chord_sdk PRIVATE chord_warnings)
set_target_properties(chord_time_schemes PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The schemes through the three plugins' parameters (defaults, checks, accuracy, damping).
chord_plugin_tests(chord_time_schemes SOURCES tests/test_integrators.cpp
  LIBRARIES chord_time_schemes chord_newmark_objects chord_hht_objects
            chord_generalized_alpha_objects)
