/// \file generalized_alpha_plugin.cpp
/// Registers the `generalized_alpha` time integrator (Chung & Hulbert 1993).

#include <chord/plugin.hpp>

#include <chord_generalized_alpha/generalized_alpha.hpp>

namespace chord::dynamics {
namespace {

void register_generalized_alpha(Registry& registry) {
  registry.add_integrator("generalized_alpha", generalized_alpha_description(),
                          generalized_alpha_schema(), make_generalized_alpha);
}

}  // namespace
}  // namespace chord::dynamics

CHORD_PLUGIN(chord::dynamics::register_generalized_alpha)
