#pragma once
/// \file elastic_material.hpp
/// Linear elastic uniaxial material: stress = E·strain. Class, schema and factory are
/// header-only so unit tests can use them without loading the plugin.

#include <chord/material.hpp>
#include <chord/params.hpp>
#include <memory>

namespace chord::materials {

/// Shear modulus from Young's modulus and Poisson's ratio, G = E / (2 (1 + nu)).
inline double shear_modulus_from_poisson(double E, double nu) { return E / (2.0 * (1.0 + nu)); }

class ElasticMaterial final : public UniaxialMaterial {
 public:
  ElasticMaterial(double E, double G) : E_(E), G_(G) {}

  MaterialResponse trial(double strain_increment) override {
    trial_strain_ = committed_strain_ + strain_increment;
    return {E_ * trial_strain_, E_};
  }
  void commit() override { committed_strain_ = trial_strain_; }
  void revert() override { trial_strain_ = committed_strain_; }
  bool save_state(StateWriter& out) const override {
    out(committed_strain_, trial_strain_);
    return true;
  }
  void load_state(StateReader& in) override { in(committed_strain_, trial_strain_); }
  double young_modulus() const override { return E_; }
  double shear_modulus() const override { return G_; }
  std::unique_ptr<UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<ElasticMaterial>(E_, G_);
  }

  double committed_strain() const { return committed_strain_; }

 private:
  double E_;
  double G_;
  double committed_strain_ = 0.0;
  double trial_strain_ = 0.0;
};

/// Declares `nu` and `G` (shared by every material: the shear modulus is elastic).
inline ParamSchema& add_shear_modulus_params(ParamSchema& schema) {
  schema
      .optional("nu", ParamType::real, "0.3",
                "Poisson's ratio, gives the shear modulus G = E/(2(1+nu)) when G is not given")
      .range(-1.0, 0.5)
      .optional_no_default("G", ParamType::real, "shear modulus (torsion); overrides nu when given")
      .positive();
  return schema;
}

/// G from `G` when given, else from `nu` (see add_shear_modulus_params).
inline double shear_modulus_from_params(const ParamSet& params, double E) {
  if (params.has("G")) return params.real("G");
  const double nu = params.real("nu");
  if (!(nu > -1.0)) params.fail("nu", "must be > -1");
  return shear_modulus_from_poisson(E, nu);
}

inline ParamSchema elastic_material_schema() {
  ParamSchema schema;
  schema.required("E", ParamType::real, "Young's modulus").positive();
  return add_shear_modulus_params(schema);
}

inline std::unique_ptr<UniaxialMaterial> make_elastic_material(const ParamSet& params) {
  const double E = params.real("E");
  return std::make_unique<ElasticMaterial>(E, shear_modulus_from_params(params, E));
}

}  // namespace chord::materials
