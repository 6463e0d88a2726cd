#pragma once
/// \file bilinear_material.hpp
/// Bilinear steel with kinematic strain hardening (thesis 4.2.1, eq. 4.1-4.2, fig. 4.4-4.5):
/// an elastic range of constant width 2·fy whose centre (the centre of the yield surface)
/// moves with the stress during plastic flow, so the post-yield slope is mu·E in either
/// direction. Class, schema and factory are header-only so unit tests can use them without
/// loading the plugin.

#include <chord/material.hpp>
#include <chord/params.hpp>
#include <chord/trial_committed.hpp>
#include <chord_beam/section_shape.hpp>
#include <chord_materials/elastic_material.hpp>
#include <cmath>
#include <memory>

namespace chord::materials {

/// The state of a BilinearMaterial.
struct BilinearState {
  double strain;
  double stress;
  double upper;  ///< upper edge of the elastic range, alpha + fy (stored, so a state on
                 ///< the surface compares equal to it exactly)
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.strain, self.stress, self.upper);
  }
};

class BilinearMaterial final : public UniaxialMaterial, public YieldingMaterial {
  using State = BilinearState;

 public:
  /// E Young's modulus, fy initial yield stress (radius of the yield surface),
  /// mu = Et/E strain-hardening parameter (0 <= mu < 1), G shear modulus.
  BilinearMaterial(double E, double fy, double mu, double G)
      : state_(State{0.0, 0.0, fy}), E_(E), fy_(fy), mu_(mu), G_(G) {}

  /// Eq. 4.1, exact for any strain increment: with the committed stress s0 and the
  /// committed yield-surface edges U0 = a0 + fy, L0 = a0 - fy (a0 the centre),
  ///   (4.1.a) L0 <= s0 + E de <= U0:  s = s0 + E de                      (elastic)
  ///   (4.1.b) s0 + E de > U0:         s = U0 + mu E (de - (U0 - s0)/E)   (yield upwards)
  ///   (4.1.c) s0 + E de < L0:         s = L0 + mu E (de - (L0 - s0)/E)   (yield downwards)
  /// One increment moves monotonically in strain, so it yields on one side at most: a
  /// reversal through the whole elastic range is (4.1.c) from a state on the upper edge.
  /// During plastic flow the centre follows the stress (kinematic rule, a = s -/+ fy).
  ///
  /// An increment whose elastic stress is within rounding of zero (`rounding`·fy) is none:
  /// the committed state, with the tangent mu E on the yield surface. A strain recomputed from
  /// the committed displacements (a step's predictor) differs from the committed one by
  /// rounding only, of either sign; on the surface, (4.1.a) would give E for half of such
  /// points at random, a tangent too stiff for the step's first solve.
  MaterialResponse trial(double strain_increment) override {
    const State& c = state_.committed;
    state_.trial = c;
    const double lower = c.upper - 2.0 * fy_;
    if (std::abs(E_ * strain_increment) <= rounding * fy_) {
      const bool on_surface = c.stress >= c.upper || c.stress <= lower;
      return {c.stress, on_surface ? mu_ * E_ : E_};
    }
    state_.trial.strain = c.strain + strain_increment;
    const double predictor = c.stress + E_ * strain_increment;
    if (predictor > lower && predictor < c.upper) {  // strictly inside: (4.1.a), tangent E
      state_.trial.stress = predictor;
      return {predictor, E_};
    }
    if (predictor >= c.upper) {  // (4.1.b); on the surface the tangent is mu E (4.2)
      state_.trial.stress = c.upper + mu_ * E_ * (strain_increment - (c.upper - c.stress) / E_);
      state_.trial.upper = state_.trial.stress;
    } else {  // (4.1.c)
      state_.trial.stress = lower + mu_ * E_ * (strain_increment - (lower - c.stress) / E_);
      state_.trial.upper = state_.trial.stress + 2.0 * fy_;
    }
    return {state_.trial.stress, mu_ * E_};
  }
  void commit() override { state_.commit(); }
  void revert() override { state_.revert(); }
  bool save_state(StateWriter& out) const override { return state_.save(out); }
  void load_state(StateReader& in) override { state_.load(in); }
  double young_modulus() const override { return E_; }
  double shear_modulus() const override { return G_; }
  std::unique_ptr<UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<BilinearMaterial>(E_, fy_, mu_, G_);
  }

  double yield_stress() const override { return fy_; }
  double hardening() const { return mu_; }
  /// Elastic stress increments up to this fraction of fy are rounding (trial()); strains
  /// recomputed from the same displacements differ by about 1e-14 of themselves.
  static constexpr double rounding = 1e-12;
  double committed_strain() const { return state_.committed.strain; }
  double committed_stress() const { return state_.committed.stress; }
  /// Centre of the elastic range (the back stress, alpha in eq. 4.1).
  double committed_centre() const { return state_.committed.upper - fy_; }

 private:
  TrialCommitted<State> state_;
  double E_, fy_, mu_, G_;
};

ParamSchema bilinear_material_schema();

std::unique_ptr<UniaxialMaterial> make_bilinear_material(const ParamSet& params);

}  // namespace chord::materials
