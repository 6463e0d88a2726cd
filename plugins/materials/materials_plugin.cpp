/// \file materials_plugin.cpp
/// Registers the uniaxial materials: `elastic` (bilinear and multisurface come later).

#include <chord/plugin.hpp>

#include "elastic_material.hpp"

namespace chord::materials {
namespace {

void register_materials(Registry& registry) {
  registry.add_material("elastic",
                        "linear elastic uniaxial material: stress = E * strain (no yield)",
                        elastic_material_schema(), make_elastic_material);
}

}  // namespace
}  // namespace chord::materials

CHORD_PLUGIN(chord::materials::register_materials)
