#include <chord_materials/bilinear_material.hpp>

namespace chord::materials {

ParamSchema bilinear_material_schema() {
  ParamSchema schema;
  schema.required("E", ParamType::real, "Young's modulus").positive();
  schema
      .required("fy", ParamType::real, "initial yield stress (half the width of the elastic range)")
      .positive();
  schema
      .required("hardening", ParamType::real,
                "strain-hardening parameter mu = Et/E (post-yield slope over E), 0 <= mu < 1; "
                "kinematic: the elastic range keeps its width 2 fy and moves with the stress")
      .range(0.0, 1.0);
  return add_shear_modulus_params(schema);
}

std::unique_ptr<UniaxialMaterial> make_bilinear_material(const ParamSet& params) {
  const double E = params.real("E");
  const double mu = params.real("hardening");
  if (!(mu < 1.0)) params.fail("hardening", "must be < 1 (mu = 1 is elastic: use type elastic)");
  return std::make_unique<BilinearMaterial>(E, params.real("fy"), mu,
                                            shear_modulus_from_params(params, E));
}

}  // namespace chord::materials
