/// \file hht_plugin.cpp
/// Registers the `hht` time integrator (HHT-alpha, Hilber, Hughes & Taylor 1977).

#include <chord/plugin.hpp>

#include <chord_hht/hht.hpp>

namespace chord::dynamics {
namespace {

void register_hht(Registry& registry) {
  registry.add_integrator("hht", hht_description(), hht_schema(), make_hht);
}

}  // namespace
}  // namespace chord::dynamics

CHORD_PLUGIN(chord::dynamics::register_hht)
