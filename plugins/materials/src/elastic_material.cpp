#include <chord_materials/elastic_material.hpp>

namespace chord::materials {

double shear_modulus_from_poisson(double E, double nu) { return E / (2.0 * (1.0 + nu)); }

ParamSchema& add_shear_modulus_params(ParamSchema& schema) {
  schema
      .optional("nu", ParamType::real, "0.3",
                "Poisson's ratio, gives the shear modulus G = E/(2(1+nu)) when G is not given")
      .range(-1.0, 0.5)
      .optional_no_default("G", ParamType::real, "shear modulus (torsion); overrides nu when given")
      .positive();
  return schema;
}

double shear_modulus_from_params(const ParamSet& params, double E) {
  if (params.has("G")) return params.real("G");
  const double nu = params.real("nu");
  if (!(nu > -1.0)) params.fail("nu", "must be > -1");
  return shear_modulus_from_poisson(E, nu);
}

ParamSchema elastic_material_schema() {
  ParamSchema schema;
  schema.required("E", ParamType::real, "Young's modulus").positive();
  return add_shear_modulus_params(schema);
}

std::unique_ptr<UniaxialMaterial> make_elastic_material(const ParamSet& params) {
  const double E = params.real("E");
  return std::make_unique<ElasticMaterial>(E, shear_modulus_from_params(params, E));
}

}  // namespace chord::materials
