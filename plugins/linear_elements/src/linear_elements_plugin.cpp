/// \file linear_elements_plugin.cpp
/// Registers the linear elements `elastic_beam` and `spring`.

#include <chord/plugin.hpp>
#include <chord_linear_elements/linear_elements.hpp>

namespace chord::linear {
namespace {

void register_linear_elements(Registry& registry) {
  registry.add_element("elastic_beam",
                       "linear elastic (small-displacement) Euler-Bernoulli frame member, 2D "
                       "and 3D; reports local end forces N, V(y,z), T, M(y,z) at both ends",
                       ElementShape{2, false}, elastic_beam_schema, make_elastic_beam);
  registry.add_element("spring",
                       "uncoupled linear springs between like freedoms of two nodes (global "
                       "axes); the nodes may coincide",
                       ElementShape{2, true}, spring_schema, make_spring);
}

}  // namespace
}  // namespace chord::linear

CHORD_PLUGIN(chord::linear::register_linear_elements)
