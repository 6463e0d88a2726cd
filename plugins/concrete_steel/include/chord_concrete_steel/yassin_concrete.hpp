#pragma once
/// \file yassin_concrete.hpp
/// Uniaxial concrete with the cyclic rules of Mohd Yassin (1994) over a compression envelope
/// (Kent-Scott-Park for `concrete`, Mander for `confined_concrete`) and linear tension
/// softening. Compression is negative. The rules (docs/materials.md draws them):
///
/// Focal point R: where the initial tangent s = Ec e meets the line through the crushing
/// point (eps_cu, s_cu) of slope lambda Ec:
///   eps_R = (s_cu - lambda Ec eps_cu) / (Ec (1 - lambda)),  s_R = Ec eps_R   (R in tension).
/// With eps_m the most compressive strain reached and s_m = envelope(eps_m), the reloading
/// line joins R and (eps_m, s_m), slope Er = (s_m - s_R)/(eps_m - eps_R) (so Er = lambda Ec
/// when eps_m = eps_cu); it reaches zero stress at eps_0 = eps_m - s_m/Er, the tension origin.
///
/// Compression side (e <= eps_0):
///   e < eps_m: the envelope (eps_m follows e);
///   otherwise s = s_committed + Ec de (unloading and reloading start with the initial
///   modulus), kept between the reloading line s_m + Er (e - eps_m) (below) and the
///   unloading line Er/2 (e - eps_0) (above): unloading runs down to zero stress at eps_0,
///   reloading returns to the envelope exactly at (eps_m, s_m).
/// Tension side (e > eps_0), with x = e - eps_0 and x_m the largest x reached:
///   x >= x_m: the tension envelope (linear to ft, linear softening of slope Ets to zero);
///   x < x_m:  the secant to the tension origin, s = envelope(x_m) x / x_m (a crack closes
///   at eps_0; once softened to zero the tension capacity is gone).
/// A step that crosses eps_0 from the tension side starts the compression rule at (eps_0, 0).

#include <chord/material.hpp>
#include <chord_concrete_steel/concrete_envelopes.hpp>
#include <memory>

namespace chord::concrete_steel {

class YassinConcrete final : public UniaxialMaterial {
 public:
  /// lambda: ratio of the unloading slope at eps_cu to Ec (0 < lambda < 1); ft >= 0 tensile
  /// strength, Ets > 0 tension softening slope (magnitude); G shear modulus.
  YassinConcrete(std::shared_ptr<const CompressionEnvelope> envelope, double lambda, double ft,
                 double Ets, double G);

  MaterialResponse trial(double strain_increment) override;
  void commit() override { committed_ = trial_; }
  void revert() override { trial_ = committed_; }
  bool save_state(StateWriter& out) const override {
    out(committed_, trial_);
    return true;
  }
  void load_state(StateReader& in) override { in(committed_, trial_); }
  double young_modulus() const override { return Ec_; }
  double shear_modulus() const override { return G_; }
  std::unique_ptr<UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<YassinConcrete>(envelope_, lambda_, tension_.ft, tension_.Ets, G_);
  }
  /// No yield stress: concrete is neither symmetric nor plastic (0, as for `elastic`).

  /// The focal point R (strain; its stress is Ec times it).
  double focal_strain() const { return focal_strain_; }
  const CompressionEnvelope& envelope() const { return *envelope_; }
  const TensionEnvelope& tension() const { return tension_; }
  double committed_strain() const { return committed_.strain; }
  double committed_stress() const { return committed_.stress; }
  /// Most compressive strain reached (<= 0) and largest tension strain beyond eps_0 (>= 0).
  double committed_min_strain() const { return committed_.min_strain; }
  double committed_max_crack() const { return committed_.max_crack; }

  /// The reloading line of a most compressive strain eps_m: its slope Er, the envelope
  /// stress s_m and the zero-stress strain eps_0.
  struct ReloadingLine {
    double slope;
    double envelope_stress;
    double zero_stress_strain;
  };
  ReloadingLine reloading_line(double min_strain) const;

 private:
  struct State {
    double strain = 0.0;
    double stress = 0.0;
    double min_strain = 0.0;  ///< eps_m
    double max_crack = 0.0;   ///< x_m
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.strain, self.stress, self.min_strain, self.max_crack);
    }
  };

  std::shared_ptr<const CompressionEnvelope> envelope_;  // immutable, shared by the copies
  double Ec_;
  double lambda_;
  TensionEnvelope tension_;
  double G_;
  double focal_strain_;
  State committed_;
  State trial_;
};

}  // namespace chord::concrete_steel
