#pragma once
/// \file bilinear_material.hpp
/// Bilinear steel with kinematic strain hardening (thesis 4.2.1, eq. 4.1-4.2, fig. 4.4-4.5):
/// an elastic range of constant width 2·fy whose centre (the centre of the yield surface)
/// moves with the stress during plastic flow, so the post-yield slope is mu·E in either
/// direction. Class, schema and factory are header-only so unit tests can use them without
/// loading the plugin.

#include <chord/material.hpp>
#include <chord/params.hpp>
#include <memory>

#include "elastic_material.hpp"

namespace chord::materials {

class BilinearMaterial final : public UniaxialMaterial {
 public:
  /// E Young's modulus, fy initial yield stress (radius of the yield surface),
  /// mu = Et/E strain-hardening parameter (0 <= mu < 1), G shear modulus.
  BilinearMaterial(double E, double fy, double mu, double G)
      : E_(E), fy_(fy), mu_(mu), G_(G), committed_{0.0, 0.0, fy}, trial_(committed_) {}

  /// Eq. 4.1, exact for any strain increment: with the committed stress s0 and the
  /// committed yield-surface edges U0 = a0 + fy, L0 = a0 - fy (a0 the centre),
  ///   (4.1.a) L0 <= s0 + E de <= U0:  s = s0 + E de                      (elastic)
  ///   (4.1.b) s0 + E de > U0:         s = U0 + mu E (de - (U0 - s0)/E)   (yield upwards)
  ///   (4.1.c) s0 + E de < L0:         s = L0 + mu E (de - (L0 - s0)/E)   (yield downwards)
  /// One increment moves monotonically in strain, so it yields on one side at most: a
  /// reversal through the whole elastic range is (4.1.c) from a state on the upper edge.
  /// During plastic flow the centre follows the stress (kinematic rule, a = s -/+ fy).
  MaterialResponse trial(double strain_increment) override {
    const State& c = committed_;
    trial_ = c;
    trial_.strain = c.strain + strain_increment;
    const double predictor = c.stress + E_ * strain_increment;
    const double lower = c.upper - 2.0 * fy_;
    if (predictor > lower && predictor < c.upper) {  // strictly inside: (4.1.a), tangent E
      trial_.stress = predictor;
      return {predictor, E_};
    }
    if (predictor >= c.upper) {  // (4.1.b); on the surface the tangent is mu E (4.2)
      trial_.stress = c.upper + mu_ * E_ * (strain_increment - (c.upper - c.stress) / E_);
      trial_.upper = trial_.stress;
    } else {  // (4.1.c)
      trial_.stress = lower + mu_ * E_ * (strain_increment - (lower - c.stress) / E_);
      trial_.upper = trial_.stress + 2.0 * fy_;
    }
    return {trial_.stress, mu_ * E_};
  }
  void commit() override { committed_ = trial_; }
  void revert() override { trial_ = committed_; }
  bool save_state(StateWriter& out) const override {
    out(committed_, trial_);
    return true;
  }
  void load_state(StateReader& in) override { in(committed_, trial_); }
  double young_modulus() const override { return E_; }
  double shear_modulus() const override { return G_; }
  std::unique_ptr<UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<BilinearMaterial>(E_, fy_, mu_, G_);
  }

  double yield_stress() const override { return fy_; }
  double hardening() const { return mu_; }
  double committed_strain() const { return committed_.strain; }
  double committed_stress() const { return committed_.stress; }
  /// Centre of the elastic range (the back stress, alpha in eq. 4.1).
  double committed_centre() const { return committed_.upper - fy_; }

 private:
  struct State {
    double strain;
    double stress;
    double upper;  ///< upper edge of the elastic range, alpha + fy (stored, so a state on
                   ///< the surface compares equal to it exactly)
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.strain, self.stress, self.upper);
    }
  };
  double E_, fy_, mu_, G_;
  State committed_;
  State trial_;
};

inline ParamSchema bilinear_material_schema() {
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

inline std::unique_ptr<UniaxialMaterial> make_bilinear_material(const ParamSet& params) {
  const double E = params.real("E");
  const double mu = params.real("hardening");
  if (!(mu < 1.0)) params.fail("hardening", "must be < 1 (mu = 1 is elastic: use type elastic)");
  return std::make_unique<BilinearMaterial>(E, params.real("fy"), mu,
                                            shear_modulus_from_params(params, E));
}

}  // namespace chord::materials
