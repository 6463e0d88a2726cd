/// \file materials_plugin.cpp
/// Registers the uniaxial materials (thesis chapter 4): `elastic`, `bilinear` (4.2.1,
/// model 1) and `multisurface` (4.2.2, Petersson-Popov, model 3).

#include <chord/plugin.hpp>
#include <chord_materials/bilinear_material.hpp>
#include <chord_materials/elastic_material.hpp>
#include <chord_materials/multisurface_material.hpp>

namespace chord::materials {
namespace {

void register_materials(Registry& registry) {
  registry.add_material("elastic",
                        "linear elastic uniaxial material: stress = E * strain (no yield)",
                        elastic_material_schema, make_elastic_material);
  registry.add_material("bilinear",
                        "bilinear steel with kinematic strain hardening (thesis 4.2.1, eq. "
                        "4.1-4.2; model 1): elastic range 2 fy moving with the stress, "
                        "post-yield slope hardening * E",
                        bilinear_material_schema, make_bilinear_material);
  registry.add_material("multisurface",
                        "Petersson-Popov multisurface mild steel (thesis 4.2.2, eq. 4.3-4.12; "
                        "model 3): virgin and cyclic curves blended by a weighting of the "
                        "accumulated plastic strain; cyclic softening, hardening and mean-stress "
                        "relaxation",
                        multisurface_material_schema, make_multisurface_material);
}

}  // namespace
}  // namespace chord::materials

CHORD_PLUGIN(chord::materials::register_materials)
