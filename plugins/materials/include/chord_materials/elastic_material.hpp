#pragma once
/// \file elastic_material.hpp
/// Linear elastic uniaxial material: stress = E·strain. Class, schema and factory are
/// header-only so unit tests can use them without loading the plugin.

#include <chord/material.hpp>
#include <chord/params.hpp>
#include <chord/trial_committed.hpp>
#include <memory>

namespace chord::materials {

/// Shear modulus from Young's modulus and Poisson's ratio, G = E / (2 (1 + nu)).
double shear_modulus_from_poisson(double E, double nu);

class ElasticMaterial final : public UniaxialMaterial {
 public:
  ElasticMaterial(double E, double G) : E_(E), G_(G) {}

  MaterialResponse trial(double strain_increment) override {
    state_.trial = state_.committed + strain_increment;
    return {E_ * state_.trial, E_};
  }
  void commit() override { state_.commit(); }
  void revert() override { state_.revert(); }
  bool save_state(StateWriter& out) const override { return state_.save(out); }
  void load_state(StateReader& in) override { state_.load(in); }
  double young_modulus() const override { return E_; }
  double shear_modulus() const override { return G_; }
  std::unique_ptr<UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<ElasticMaterial>(E_, G_);
  }

  double committed_strain() const { return state_.committed; }

 private:
  double E_;
  double G_;
  TrialCommitted<double> state_;  ///< the total strain
};

/// Declares `nu` and `G` (shared by every material: the shear modulus is elastic).
ParamSchema& add_shear_modulus_params(ParamSchema& schema);

/// G from `G` when given, else from `nu` (see add_shear_modulus_params).
double shear_modulus_from_params(const ParamSet& params, double E);

ParamSchema elastic_material_schema();

std::unique_ptr<UniaxialMaterial> make_elastic_material(const ParamSet& params);

}  // namespace chord::materials
