#pragma once
/// \file menegotto_pinto.hpp
/// Giuffre-Menegotto-Pinto steel (Menegotto & Pinto 1973) with the isotropic hardening and
/// curvature degradation of Filippou, Popov & Bertero (1983, EERC 83/19). Each branch, from
/// the last reversal (eps_r, s_r) towards the intersection (eps_0, s_0) of its two asymptotes
/// (the elastic line of slope E through the reversal, the yield line of slope b E):
///   e* = (e - eps_r)/(eps_0 - eps_r),   s* = (s - s_r)/(s_0 - s_r),
///   s* = b e* + (1 - b) e* / (1 + e*^R)^(1/R).
/// The virgin branch: (eps_r, s_r) = (0, 0), (eps_0, s_0) = +-(fy/E, fy), R = R0.
/// At a reversal the curvature R = R0 (1 - cR1 xi/(cR2 + xi)), xi = |eps_m - eps_0|/eps_y with
/// eps_m the extreme strain reached before on the side the branch heads to (0 at first).
/// Isotropic hardening: the yield asymptote of a branch heading into compression passes
/// through -(fy + s_st), s_st = a1 fy max(0, (eps_max - eps_min)/(2 a2 eps_y) - 1), and into
/// tension through fy + s_st with a3, a4 (Filippou et al. eq. 3.4, with the maximum strain
/// taken as half the strain range eps_max - eps_min reached); a1 = a3 = 0: no isotropic shift.

#include <chord_beam/section_shape.hpp>
#include <chord/material.hpp>
#include <memory>

namespace chord::concrete_steel {

struct MenegottoPintoParameters {
  double fy = 0.0;   ///< initial yield stress
  double E = 0.0;    ///< Young's modulus
  double b = 0.0;    ///< strain-hardening ratio (slope of the yield asymptote over E)
  double R0 = 20.0;  ///< initial curvature parameter
  double cR1 = 0.925;
  double cR2 = 0.15;
  double a1 = 0.0;  ///< isotropic hardening of the compression asymptote
  double a2 = 1.0;
  double a3 = 0.0;  ///< isotropic hardening of the tension asymptote
  double a4 = 1.0;
  double G = 0.0;  ///< shear modulus
};

class MenegottoPintoSteel final : public UniaxialMaterial, public YieldingMaterial {
 public:
  explicit MenegottoPintoSteel(const MenegottoPintoParameters& p) : p_(p) {}

  MaterialResponse trial(double strain_increment) override;
  void commit() override { committed_ = trial_; }
  void revert() override { trial_ = committed_; }
  bool save_state(StateWriter& out) const override {
    out(committed_, trial_);
    return true;
  }
  void load_state(StateReader& in) override { in(committed_, trial_); }
  double young_modulus() const override { return p_.E; }
  double shear_modulus() const override { return p_.G; }
  std::unique_ptr<UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<MenegottoPintoSteel>(p_);
  }
  double yield_stress() const override { return p_.fy; }

  const MenegottoPintoParameters& parameters() const { return p_; }

  /// The committed branch (for tests and plots).
  struct Branch {
    int direction = 0;  ///< +1 towards tension, -1 towards compression, 0 virgin
    double reversal_strain = 0.0, reversal_stress = 0.0;
    double asymptote_strain = 0.0, asymptote_stress = 0.0;  ///< (eps_0, s_0)
    double R = 0.0;
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.direction, self.reversal_strain, self.reversal_stress, self.asymptote_strain,
         self.asymptote_stress, self.R);
    }
  };
  const Branch& committed_branch() const { return committed_.branch; }
  double committed_strain() const { return committed_.strain; }
  double committed_stress() const { return committed_.stress; }
  double committed_max_strain() const { return committed_.max_strain; }
  double committed_min_strain() const { return committed_.min_strain; }

 private:
  struct State {
    double strain = 0.0;
    double stress = 0.0;
    double max_strain = 0.0;  ///< largest strain at a reversal (or 0)
    double min_strain = 0.0;  ///< smallest strain at a reversal (or 0)
    Branch branch;
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.strain, self.stress, self.max_strain, self.min_strain, self.branch);
    }
  };
  /// The branch starting at the committed point in `direction` (a reversal or the virgin one).
  Branch new_branch(int direction, State& s) const;
  MaterialResponse evaluate(const Branch& branch, double strain) const;

  MenegottoPintoParameters p_;
  State committed_;
  State trial_;
};

}  // namespace chord::concrete_steel
