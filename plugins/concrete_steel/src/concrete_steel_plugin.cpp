/// \file concrete_steel_plugin.cpp
/// Registers `concrete` (Kent-Scott-Park / Yassin 1994), `confined_concrete` (Mander et al.
/// 1988) and `menegotto_pinto` (Filippou et al. 1983).

#include <chord/plugin.hpp>
#include <chord_concrete_steel/material_params.hpp>

namespace chord::concrete_steel {
namespace {

void register_materials(Registry& registry) {
  registry.add_material("concrete", kConcreteDescription, concrete_schema, make_concrete);
  registry.add_material("confined_concrete", kConfinedConcreteDescription, confined_concrete_schema,
                        make_confined_concrete);
  registry.add_material("menegotto_pinto", kMenegottoPintoDescription, menegotto_pinto_schema,
                        make_menegotto_pinto);
}

}  // namespace
}  // namespace chord::concrete_steel

CHORD_PLUGIN(chord::concrete_steel::register_materials)
